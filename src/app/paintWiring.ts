import type { Editor } from './editor.js';
import { PaintRoom } from './tools/paint/paintRoom.js';

/** The weight-paint room, wired to the editor's rooms (built before the orbit controls and the shortcuts). */
export function createPaintRoom(editor: Editor): PaintRoom {
  const { viewport, surface, events } = editor;
  const commit = (label: string) => { editor.bound.deformPending(); editor.docs.commit(label); };
  return new PaintRoom({
    canvas: viewport.canvas, camera: viewport.camera,
    get controls() { return viewport.controls; },
    ready: () => editor.ready && !editor.gizmos.rest.active,
    model: () => editor.model,
    picker: () => surface.pickerNow(),
    triangles: () => surface.triangles,
    gizmoWantsPointer: () => editor.gizmo.dragging || editor.gizmo.hovering,
    leaveSurfaceTool: () => surface.setSurfaceMode(false),
    surfaceMode: () => surface.surfaceMode,
    showHeat: (on) => editor.viewStyle.setHeat(on),
    rebindWeights: () => editor.bound.rebindWeights(),
    commit,
  }, events, viewport.canvas.parentElement ?? document.body);
}
