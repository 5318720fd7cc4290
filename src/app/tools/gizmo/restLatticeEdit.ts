import type * as THREE from 'three';
import type { Lattice } from '../../../core/index.js';
import { errorText } from '../../shared/errorText.js';
import { transformWholeLattice } from '../../shared/latticeEdits.js';

/** What the rest-lattice gizmo drag needs from the editor. */
export interface RestLatticeHost {
  /** The objects drawn in lattice space (lattice and evaluation-point helpers): they follow the drag. */
  helpers(): readonly THREE.Object3D[];
  lattice(): Lattice;
  /** Rebinds the model to `lattice` and records `label` as one undo step; may throw (a degenerate frame). */
  replace(lattice: Lattice, label: string): void;
  refused(message: string): void;
  requestRender(): void;
}

/**
 * "Edit rest lattice" (3ds Max Set Volume): the gizmo moves the whole lattice while the model stays.
 * During the drag only the helpers move (their matrix); on release the lattice, frame and points, is
 * transformed and the model rebound to it.
 */
export class RestLatticeEdit {
  private readonly host: RestLatticeHost;

  constructor(host: RestLatticeHost) {
    this.host = host;
  }

  preview(matrix: THREE.Matrix4): void {
    for (const o of this.host.helpers()) {
      o.matrixAutoUpdate = false;
      o.matrix.copy(matrix);
      o.matrixWorldNeedsUpdate = true;
    }
    this.host.requestRender();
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
      this.host.refused(`Rest lattice edit refused: ${errorText(error)}`);
    }
  }
}
