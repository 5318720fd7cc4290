import type * as THREE from 'three';
import type { Lattice } from '../../../core/index.js';
import type { EditorEventHub } from '../../events/editorEvents.js';
import type { PointEditor } from '../../pointEdit/pointEditor.js';
import type { TransformTools } from '../transform/transformTools.js';
import { SelectionGizmo, type GizmoMode } from './gizmo.js';
import { gizmoEdits } from './gizmoEdits.js';
import { placeGizmo } from './placeGizmo.js';
import { RestLatticeEdit, type RestLatticeHost } from './restLatticeEdit.js';

/** What the gizmo room reads and drives. */
export interface GizmoRoomHost extends RestLatticeHost {
  readonly camera: THREE.Camera;
  readonly canvas: HTMLElement;
  readonly scene: THREE.Scene;
  readonly points: Pick<PointEditor, 'begin' | 'preview' | 'end'>;
  selection(): number[];
  /** The live lattice, or null before the first model. */
  latticeOrNull(): Lattice | null;
  /** Called lazily: the transform kit is made after the gizmo. */
  transforms(): Pick<TransformTools, 'dragWeights' | 'pivot' | 'settings'>;
}

/**
 * The selection gizmo and "Edit rest lattice" (its drags move the selected points, or the whole lattice
 * in that mode): it stays on the pivot after every change and every deform, and its mode is a tool
 * setting (autosaved, not an undo step). Create it before the orbit controls.
 */
export class GizmoRoom {
  readonly gizmo: SelectionGizmo;
  readonly rest: RestLatticeEdit;

  constructor(private readonly host: GizmoRoomHost, private readonly events: EditorEventHub) {
    this.rest = new RestLatticeEdit(host, events);
    this.gizmo = new SelectionGizmo(host.camera, host.canvas, host.scene, gizmoEdits({
      restEdit: () => this.rest.active, selection: () => host.selection(), mode: () => this.gizmo.mode,
      points: host.points, restLattice: this.rest, transforms: () => host.transforms(),
    }));
    events.on('changed', () => this.place());
    events.on('deformed', () => this.place());
  }

  setMode(mode: GizmoMode): void {
    this.gizmo.setMode(mode);
    this.events.emit('renderRequested');
    this.events.emit('changed');
    this.events.emit('settingsChanged'); // a tool setting: autosaved, not an undo step
  }

  /** Puts the gizmo on the pivot of the selection (the lattice's centre in rest-edit mode). */
  place(): void {
    const lattice = this.host.latticeOrNull();
    if (lattice) placeGizmo(this.gizmo, lattice, this.host.selection(), this.rest.active, this.host.transforms());
  }

  dispose(): void {
    this.gizmo.dispose();
  }
}
