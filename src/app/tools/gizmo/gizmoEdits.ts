import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { PointEditor } from '../../pointEdit/pointEditor.js';
import type { TransformTools } from '../transform/transformTools.js';
import type { Viewport } from '../../viewport/viewport.js';
import type { GizmoCallbacks, GizmoMode, SelectionGizmo } from './gizmo.js';
import type { RestLatticeEdit } from './restLatticeEdit.js';

const GIZMO_VERB: Record<GizmoMode, string> = { translate: 'Move', rotate: 'Rotate', scale: 'Scale' };

export interface GizmoEditsHost {
  /** "Edit rest lattice": the gizmo moves the whole lattice (RestLatticeEdit), else the selected points. */
  restEdit(): boolean;
  selection(): number[];
  mode(): GizmoMode;
  readonly points: Pick<PointEditor, 'begin' | 'preview' | 'end'>;
  readonly restLattice: Pick<RestLatticeEdit, 'preview' | 'end'>;
  /** Called lazily: the transform kit is made after the gizmo. */
  transforms(): Pick<TransformTools, 'dragWeights' | 'pivot'>;
}

/** A gizmo drag as a point edit (proportional weights, individual pivots) or a rest-lattice edit; one undo step. */
export function gizmoEdits(h: GizmoEditsHost): GizmoCallbacks {
  return {
    begin: () => { if (!h.restEdit()) h.points.begin(h.selection(), { weights: h.transforms().dragWeights(h.selection()) }); },
    change: (m) => (h.restEdit() ? h.restLattice.preview(m)
      : h.points.preview(m.elements, h.transforms().pivot()?.individual ? h.transforms().pivot()!.point : null)),
    end: () => (h.restEdit() ? h.restLattice.end() : h.points.end(`${GIZMO_VERB[h.mode()]} points`)),
  };
}

/** The gizmo follows camera switches, asks for a frame when it moves, and holds the orbit still while dragged. */
export function coupleGizmo(gizmo: Pick<SelectionGizmo, 'controls'>, viewport: Pick<Viewport, 'onCameraSwitch' | 'requestRender'>, orbit: OrbitControls): void {
  viewport.onCameraSwitch = (camera) => { gizmo.controls.camera = camera; };
  gizmo.controls.addEventListener('change', () => viewport.requestRender());
  gizmo.controls.addEventListener('dragging-changed', (e) => {
    orbit.enabled = !(e as unknown as { value: boolean }).value;
  });
}
