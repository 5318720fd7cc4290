import type * as THREE from 'three';

/** The parts of three's TransformControls the trim reaches into: its gizmo and the per-mode groups. */
export interface TransformControlsParts {
  _gizmo: THREE.Object3D & {
    gizmo: Record<string, THREE.Object3D>;
    picker: Record<string, THREE.Object3D>;
    helper: Record<string, THREE.Object3D>;
  };
}

/**
 * Keeps TransformControls' scene graph down to the current mode's groups (handles, pick shapes, drag
 * lines): the other two modes' are invisible anyway, but three.js would still update their ~60 matrices
 * every frame. TransformControlsGizmo reaches its groups through its own per-mode maps, not its
 * children, so taking them out of the graph changes nothing it does. (During a drag the whole gizmo is
 * out of the frame: SelectionGizmo.)
 */
export class GizmoTrim {
  private readonly parts: TransformControlsParts;
  private mode = '';

  constructor(controls: TransformControlsParts, mode: string) {
    this.parts = controls;
    this.showMode(mode);
  }

  /** Hangs only `mode`'s groups under the gizmo, in three's order (handles, pick shapes, lines). */
  showMode(mode: string): void {
    if (mode === this.mode) return;
    const g = this.parts._gizmo;
    const groups = [g.gizmo[mode], g.picker[mode], g.helper[mode]].filter((o): o is THREE.Object3D => o !== undefined);
    if (groups.length === 0) return;
    this.mode = mode;
    g.clear();
    g.add(...groups);
  }

  /** Handles of `mode`'s gizmo group in the scene now (0 when the mode is not shown). */
  handleCount(mode: string): number {
    const group = this.parts._gizmo.gizmo[mode];
    return group?.parent ? group.children.length : 0;
  }
}
