import type * as THREE from 'three';
import type { Lattice } from '../../../core/index.js';
import type { EditorEventHub } from '../../events/editorEvents.js';
import { errorText } from '../../shared/errorText.js';
import { transformWholeLattice } from '../../shared/latticeEdits.js';

/** What the rest-lattice gizmo drag needs from the editor. */
export interface RestLatticeHost {
  /** The objects drawn in lattice space (lattice and evaluation-point helpers): they follow the drag. */
  helpers(): readonly THREE.Object3D[];
  lattice(): Lattice;
  /** Rebinds the model to `lattice` and records `label` as one undo step; may throw (a degenerate frame). */
  replace(lattice: Lattice, label: string): void;
  /** The edit was refused: the model goes back under the lattice as it is. */
  refused(): void;
  /** Entering the mode: no point hovered or selected any more. */
  leavePoints(): void;
  /** Shows the rest ghost while the mode is on (and when the view asks for it). */
  showGhost(on: boolean): void;
}

/**
 * "Edit rest lattice" (3ds Max Set Volume): the gizmo moves the whole lattice while the model stays.
 * During the drag only the helpers move (their matrix); on release the lattice, frame and points, is
 * transformed and the model rebound to it.
 */
export class RestLatticeEdit {
  private readonly host: RestLatticeHost;
  private readonly events: EditorEventHub;
  private on = false;

  constructor(host: RestLatticeHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
  }

  /** The mode is on: the gizmo moves the whole lattice, points cannot be picked. */
  get active(): boolean { return this.on; }

  setActive(on: boolean): void {
    this.on = on;
    if (on) this.host.leavePoints();
    this.host.showGhost(on);
    this.events.emit('status', on ? 'Editing the rest lattice: the gizmo moves the whole lattice, the model stays' : 'Back to editing points');
    this.events.emit('renderRequested');
    this.events.emit('changed');
  }

  preview(matrix: THREE.Matrix4): void {
    for (const o of this.host.helpers()) {
      o.matrixAutoUpdate = false;
      o.matrix.copy(matrix);
      o.matrixWorldNeedsUpdate = true;
    }
    this.events.emit('renderRequested');
  }

  end(): void {
    const helpers = this.host.helpers();
    if (helpers.length === 0) return;
    const m = helpers[0]!.matrix.clone();
    for (const o of helpers) {
      o.matrix.identity();
      o.matrixAutoUpdate = true;
    }
    try {
      this.host.replace(transformWholeLattice(this.host.lattice(), m.elements), 'Edit rest lattice');
    } catch (error) {
      this.events.emit('error', `Rest lattice edit refused: ${errorText(error)}`);
      this.host.refused();
    }
  }
}
