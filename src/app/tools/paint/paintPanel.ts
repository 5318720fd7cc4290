import type GUI from 'lil-gui';
import { BRUSH_CURVES, BRUSH_MODES, type BrushCurve, type BrushMode } from './brush.js';
import type { PaintPanelHost } from './paintRoom.js';

/**
 * The panel's "Weight paint" folder: paint mode on/off, the brush (mode, radius, strength, the weight
 * `set` paints, falloff curve) and the model's weight strength and invert (undo steps). Returns its refresh.
 */
export function addPaintFolder(gui: GUI, host: PaintPanelHost): () => void {
  const p = { paint: host.paintMode, ...host.brush, modelStrength: host.strength, invert: host.invert };
  const f = gui.addFolder('Weight paint');
  f.domElement.id = 'paint-folder';
  const tip = <C extends { domElement: HTMLElement }>(c: C, text: string) => { c.domElement.title = text; return c; };
  tip(f.add(p, 'paint').name('weight paint').onChange((v: boolean) => host.setPaintMode(v)),
    'Paint per-vertex weights on the model (heat map: red 1 moves fully, blue 0 stays); Ctrl inverts add/subtract, F resizes the brush');
  f.add(p, 'mode', [...BRUSH_MODES]).name('brush').onChange((v: BrushMode) => host.setBrush({ mode: v }));
  tip(f.add(p, 'radius', 2, 500, 1).name('radius (px)').onFinishChange((v: number) => host.setBrush({ radius: v })), 'F: resize with the mouse');
  tip(f.add(p, 'strength', 0, 1, 0.01).name('brush strength').onFinishChange((v: number) => host.setBrush({ strength: v })),
    'The most one stroke changes a weight (add, subtract, set), or the blend per dab (smooth, blur)');
  const weight = tip(f.add(p, 'weight', 0, 1, 0.01).name('set to').onFinishChange((v: number) => host.setBrush({ weight: v })), 'The weight the set brush paints towards');
  f.add(p, 'curve', [...BRUSH_CURVES]).name('falloff').onChange((v: BrushCurve) => host.setBrush({ curve: v }));
  tip(f.add(p, 'modelStrength', 0, 1, 0.01).name('weight strength').onFinishChange((v: number) => host.setStrength(v)),
    "Scales every weight (Blender's Lattice modifier strength): 0 leaves the model as it is");
  tip(f.add(p, 'invert').name('invert weights').onChange((v: boolean) => host.setInvert(v)), 'Use 1 − weight (the painted-out parts move, the rest stays)');
  return () => {
    Object.assign(p, { paint: host.paintMode, ...host.brush, modelStrength: host.strength, invert: host.invert });
    weight.show(host.brush.mode === 'set');
  };
}
