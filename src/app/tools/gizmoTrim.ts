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
 * Keeps TransformControls' scene graph down to what can be seen or picked now, so that three.js does not
 * update the matrices of (nor cull, nor draw) objects it never shows:
 * - only the current mode's groups (handles, pick shapes, drag lines) hang under the gizmo; the other two
 *   modes' are invisible anyway, but three.js would still update their ~60 matrices every frame;
 * - while a handle is dragged, the mode's other handles, its pick shapes and the start/end/delta markers
 *   are taken out, and put back in their order when the drag ends. The user sees the handle being dragged
 *   and its constraint axis line (Blender hides the whole gizmo while transforming). During a drag
 *   TransformControls picks nothing: it intersects its own plane only.
 * TransformControlsGizmo reaches its groups through its own per-mode maps, not its children, so taking
 * them out of the graph changes nothing it does.
 */
export class GizmoTrim {
  private readonly parts: TransformControlsParts;
  private mode = '';
  /** Each group trimmed for a drag, with its full child list in order. */
  private readonly trimmed: { group: THREE.Object3D; children: THREE.Object3D[] }[] = [];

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

  /** The drag of `axis` ('X', 'XY', 'XYZ', 'E', …) in `mode` began. */
  begin(mode: string, axis: string | null): void {
    this.end();
    const { gizmo, picker, helper } = this.parts._gizmo;
    if (axis === null) return;
    // the handles TransformControls highlights for this axis: its own, and for a plane or the centre its axes
    const keep = (name: string) => name === axis || (axis.length > 1 && name.length === 1 && axis.includes(name));
    if (gizmo[mode]) this.trim(gizmo[mode], (o) => keep(o.name));
    if (picker[mode]) this.trim(picker[mode], () => false);
    // of the drag lines, the constraint axes (and rotate's axis) stay; the start/end markers and the
    // delta line go, like the other handles
    if (helper[mode]) this.trim(helper[mode], (o) => o.name === 'AXIS' || (o.name.length === 1 && axis.includes(o.name)));
  }

  /** The drag ended: every handle back, in its original order. */
  end(): void {
    for (const { group, children } of this.trimmed) {
      group.clear();
      group.add(...children);
    }
    this.trimmed.length = 0;
  }

  /** Handles of `mode`'s visible gizmo group in the scene now (0 when the mode is not shown). */
  handleCount(mode: string): number {
    const group = this.parts._gizmo.gizmo[mode];
    return group?.parent ? group.children.length : 0;
  }

  private trim(group: THREE.Object3D, keep: (o: THREE.Object3D) => boolean): void {
    const children = [...group.children];
    const out = children.filter((o) => !keep(o));
    if (out.length === 0) return;
    this.trimmed.push({ group, children });
    group.remove(...out);
  }
}
