import GUI, { type Controller } from 'lil-gui';
import {
  BASIS_KINDS, LATTICE_SHAPE_KINDS, OUTSIDE_FALLOFF_CURVES, OUTSIDE_MODES, type BasisKind, type Lattice, type LatticeShapeKind, type OutsideFalloff, type OutsideFalloffCurve, type OutsideMode, type Vec3,
} from '../../core/index.js';
import { BUILTIN_MODELS } from '../assets/builtinModels.js';
import type { FitSettings } from '../document/document.js';
import { EXPORT_FORMATS, type ExportFormat } from '../export/formats.js';
import { KEY_LABELS } from '../keyboard/keyLabels.js';
import type { Axis } from '../shared/latticeEdits.js';
import { addSurfaceFolder } from '../tools/surface/surfaceToolPanel.js';
import type { SurfacePanelHost } from '../tools/surface/surfaceToolRoom.js';
import { addPaintFolder } from '../tools/paint/paintPanel.js';
import type { PaintPanelHost } from '../tools/paint/paintRoom.js';
import { addTransformFolder, type TransformPanelHost } from '../tools/transform/transformPanel.js';
import { BACKEND_NAMES, type BackendName } from '../scene/backendChoice.js';
import type { ViewSettings } from '../viewStyle/viewSettings.js';
import { Outliner, type OutlinerHost, type OutlinerItem } from './outliner.js';
import { LatticeList, type LatticeItem, type LatticeListHost } from './latticeList.js';
import { panelScrollCue } from './scrollCue.js';
import { rowPlaneLabels, TIPS } from './tips.js';
import { withComponent } from './vectorFields.js';

/** Page-level actions (file pickers) the page wires in. */
export interface PanelActions {
  openImport(): void;
}

/** Everything the panel shows. */
export interface PanelState {
  /** What the model dropdown shows: the on-screen model's entry (a built-in name or an imported file name). */
  model: { entry: string; imported: boolean; subdivision: number } | null;
  /** Imported files kept in the model list (until removed), in import order. */
  importedModels: readonly string[];
  /** The scene's objects, for the outliner. */
  objects: readonly OutlinerItem[];
  /** The scene's lattices, the active one marked. */
  lattices: readonly LatticeItem[];
  /** Whether an import or a model picked from the list goes into the scene beside the others. */
  addToScene: boolean;
  lattice: Lattice | null;
  /** Centroid of the selected points, null with none selected. */
  selectionCentroid: Vec3 | null;
  fit: Readonly<FitSettings>;
  restEdit: boolean;
  boxMode: boolean;
  view: Readonly<ViewSettings>;
  /** The deformation backend in use. */
  backend: BackendName;
}

/** What the panel's controls do: the editor hands this in (the panel never sees the editor). */
export interface PanelHost extends OutlinerHost, LatticeListHost {
  state(): PanelState;
  setAddToScene(on: boolean): void;
  /** Exports the objects selected in the outliner, each deformed, as `format`. */
  exportSelected(format: ExportFormat): void;
  /** Shows a model-list entry: a built-in name or an imported file's name. */
  pickModel(entry: string): void;
  /** Takes an imported file off the model list. */
  removeImportedModel(entry: string): void;
  setSubdivision(level: number): void;
  setCounts(counts: Vec3): void;
  /** Re-fits the lattice around the model as a box, cylinder or sphere (one undo step). */
  setShape(kind: LatticeShapeKind): void;
  setBasis(axis: Axis | 'all', basis: BasisKind): void;
  /** B-spline on every axis with enough points for local control to show. */
  useLocalBasis(): void;
  setOutside(outside: OutsideMode): void;
  /** The falloff outside mode's distance (world units) or curve: one undo step each. */
  setFalloff(changes: Partial<OutsideFalloff>): void;
  /** The distance slider is moving: the falloff shell shows at `distance` (no edit yet). */
  previewFalloff(distance: number): void;
  resetLattice(): void;
  refit(fit?: Partial<FitSettings>): void;
  setRestEdit(on: boolean): void;
  setSelectionCentroid(target: Vec3): void;
  setBoxMode(on: boolean): void;
  selectRowOrPlane(kind: 'row' | 'plane', axis: Axis): void;
  setView(changes: Partial<ViewSettings>): void;
  frame(): void;
  toggleHelp(): void;
  /** The surface tool's folder. */
  readonly surface: SurfacePanelHost;
  /** The weight paint tool's folder. */
  readonly paint: PaintPanelHost;
  /** The Transform folder's host (proportional editing, pivot, locks). */
  transformPanel?(): TransformPanelHost;
  setBackend(name: BackendName): void;
}

/** A shown coordinate: 3 decimals, and never "-0.000" (a tiny negative rounds to plain 0). */
export function displayCoordinate(v: number): number {
  const r = Math.round(v * 1000) / 1000;
  return r === 0 ? 0 : r;
}

const AXIS_LETTERS = ['i', 'j', 'k'] as const;

/**
 * The lil-gui settings panel beside the canvas: folders Model, Lattice, Selection, View (the frequent
 * actions are on the toolbar). Labels are plain words and stable (browser tests click them by text);
 * lattice axes are always i/j/k, world axes x/y/z. `refresh()` pulls every value back from the host.
 */
export class Panel {
  readonly gui: GUI;
  private readonly host: PanelHost;
  private refreshTransform: () => void = () => {};
  private readonly params = {
    model: 'teapot', subdivision: 0, addToScene: false, objectFormat: 'glb' as ExportFormat,
    shape: 'box' as LatticeShapeKind, nx: 4, ny: 4, nz: 4,
    basisX: 'bernstein' as BasisKind, basisY: 'bernstein' as BasisKind, basisZ: 'bernstein' as BasisKind,
    outside: 'keep' as OutsideMode, falloffDistance: 0.1, falloffCurve: 'smooth' as OutsideFalloffCurve, oriented: false, padding: 0.05, restEdit: false,
    x: 0, y: 0, z: 0, mirror: false, mirrorAxis: 'x' as 'x' | 'y' | 'z', boxMode: false,
    wireframe: false, opacity: 1, volumeColors: false, evalPoints: false, evalSpans: 16, restGhost: false,
    latticeLines: true, pointSize: 11, backend: 'gpu' as BackendName,
  };
  private readonly coords: Controller[] = [];
  /** Select row i, j, k then plane i, j, k: named for the lattice's shape. */
  private readonly rowCtls: Controller[] = [];
  private rowShape = 'box';
  private mirrorCtl!: Controller;
  private mirrorAxisCtl!: Controller;
  private readonly removeCtl: Controller;
  private modelCtl: Controller;
  private modelListKey = '';
  private readonly cue: { update(): void } | null;
  private readonly refreshSurface: () => void;
  private readonly refreshPaint: () => void;
  private readonly falloffCtl: Controller;
  private readonly curveCtl: Controller;
  private readonly outliner: Outliner;
  private readonly latticeList: LatticeList;

  private readonly onModelPick = (v: string) => this.host.pickModel(v);

  /** `scroll` (with its `cue`) is the panel's own scrolling column; without one lil-gui places itself. */
  constructor(host: PanelHost, actions: PanelActions, place?: { scroll: HTMLElement; cue: HTMLElement }) {
    this.host = host;
    const p = this.params;
    const gui = new GUI({ title: 'Settings', width: 262, ...(place ? { container: place.scroll } : {}) });
    gui.domElement.id = 'panel';
    this.gui = gui;
    const tip = (c: Controller, text: string) => { c.domElement.title = text; return c; };

    // Model
    const fm = gui.addFolder('Model');
    this.modelCtl = tip(fm.add(p, 'model', [...BUILTIN_MODELS]).name('model').onChange(this.onModelPick), TIPS.model);
    tip(fm.add(p, 'addToScene').name('add to scene').onChange((v: boolean) => host.setAddToScene(v)), TIPS.addToScene);
    tip(fm.add({ imp: () => actions.openImport() }, 'imp').name('Import…'), TIPS.import);
    this.removeCtl = tip(fm.add({ rm: () => host.removeImportedModel(p.model) }, 'rm').name('Remove from list'), TIPS.remove);
    tip(fm.add(p, 'subdivision', 0, 3, 1).name('subdivision').onFinishChange((v: number) => host.setSubdivision(v)), TIPS.subdivision);

    // Objects: the scene's outliner
    const fo = gui.addFolder('Objects');
    this.outliner = new Outliner(host);
    fo.$children.appendChild(this.outliner.element);
    note(fo, TIPS.objectsNote);
    tip(fo.add(p, 'objectFormat', [...EXPORT_FORMATS]).name('object format'), TIPS.objectFormat);
    tip(fo.add({ exp: () => host.exportSelected(p.objectFormat) }, 'exp').name('Export selected'), TIPS.exportSelected);

    // Lattices: the scene's lattices (the active one is what the Lattice folder and the tools edit)
    const fls = gui.addFolder('Lattices');
    this.latticeList = new LatticeList(host);
    fls.$children.appendChild(this.latticeList.element);

    // Lattice
    const fl = gui.addFolder('Lattice');
    const counts = () => host.setCounts([p.nx, p.ny, p.nz]);
    tip(fl.add(p, 'shape', [...LATTICE_SHAPE_KINDS]).name('shape').onChange((v: LatticeShapeKind) => host.setShape(v)), TIPS.shape);
    tip(fl.add(p, 'nx', 2, 16, 1).name('nx').onFinishChange(counts), TIPS.count('i', 'x'));
    tip(fl.add(p, 'ny', 2, 16, 1).name('ny').onFinishChange(counts), TIPS.count('j', 'y'));
    tip(fl.add(p, 'nz', 2, 16, 1).name('nz').onFinishChange(counts), TIPS.count('k', 'z'));
    note(fl, TIPS.basesNote);
    tip(fl.add({ local: () => host.useLocalBasis() }, 'local').name('Use B-spline (local)'), TIPS.useBspline);
    const bases = [...BASIS_KINDS];
    tip(fl.add(p, 'basisX', bases).name('basis i').onChange((v: BasisKind) => host.setBasis(0, v)), TIPS.basis);
    tip(fl.add(p, 'basisY', bases).name('basis j').onChange((v: BasisKind) => host.setBasis(1, v)), TIPS.basis);
    tip(fl.add(p, 'basisZ', bases).name('basis k').onChange((v: BasisKind) => host.setBasis(2, v)), TIPS.basis);
    tip(fl.add(p, 'outside', [...OUTSIDE_MODES]).name('outside').onChange((v: OutsideMode) => host.setOutside(v)), TIPS.outside);
    this.falloffCtl = tip(fl.add(p, 'falloffDistance', 0.001, 1, 0.001).name('falloff distance')
      .onChange((v: number) => host.previewFalloff(v)).onFinishChange((v: number) => host.setFalloff({ distance: v })), TIPS.falloffDistance);
    this.curveCtl = tip(fl.add(p, 'falloffCurve', [...OUTSIDE_FALLOFF_CURVES]).name('falloff curve')
      .onChange((v: OutsideFalloffCurve) => host.setFalloff({ curve: v })), TIPS.falloffCurve);
    tip(fl.add({ reset: () => host.resetLattice() }, 'reset').name('Reset'), TIPS.reset);
    tip(fl.add({ refit: () => host.refit() }, 'refit').name('Re-fit'), TIPS.refit);
    tip(fl.add(p, 'oriented').name('oriented fit').onChange((v: boolean) => host.refit({ oriented: v })), TIPS.oriented);
    tip(fl.add(p, 'padding', 0, 0.5, 0.01).name('padding').onFinishChange((v: number) => host.refit({ padding: v })), TIPS.padding);
    tip(fl.add(p, 'restEdit').name('edit rest lattice').onChange((v: boolean) => host.setRestEdit(v)), TIPS.restEdit);

    // Selection
    const fs = gui.addFolder('Selection');
    (['x', 'y', 'z'] as const).forEach((axis, a) => {
      this.coords.push(tip(fs.add(p, axis).name(`centre ${axis}`).decimals(3).onFinishChange((v: number) => {
        const stored = host.state().selectionCentroid;
        if (stored) host.setSelectionCentroid(withComponent(stored, a as 0 | 1 | 2, v));
      }), TIPS.centre));
    });
    tip(fs.add(p, 'boxMode').name(KEY_LABELS.boxMode.label).onChange((v: boolean) => host.setBoxMode(v)), TIPS.boxMode);
    const rp = (kind: 'row' | 'plane', axis: Axis) => () => host.selectRowOrPlane(kind, axis);
    AXIS_LETTERS.forEach((l, a) => this.rowCtls.push(tip(fs.add({ f: rp('row', a as Axis) }, 'f').name(`Select row along ${l}`), TIPS.row(l))));
    AXIS_LETTERS.forEach((l, a) => this.rowCtls.push(tip(fs.add({ f: rp('plane', a as Axis) }, 'f').name(`Select plane ${l}`), TIPS.plane(l))));
    this.mirrorCtl = tip(fs.add(p, 'mirror').name(KEY_LABELS.mirror.label).onChange((v: boolean) => host.setView({ mirror: v })), TIPS.mirror);
    this.mirrorAxisCtl = tip(fs.add(p, 'mirrorAxis', ['x', 'y', 'z']).name('mirror axis').onChange((v: 'x' | 'y' | 'z') => host.setView({ mirrorAxis: v })), TIPS.mirrorAxis);

    // the labels that name a key come from the keymap (keyboard/keyLabels.ts), which the tool folders do not import
    this.refreshSurface = addSurfaceFolder(gui, host.surface, { surfaceTool: KEY_LABELS.surfaceTool.label });
    this.refreshPaint = addPaintFolder(gui, host.paint);

    const tp = host.transformPanel?.();
    if (tp) {
      const { proportional, lockX, lockY, lockZ } = KEY_LABELS;
      this.refreshTransform = addTransformFolder(gui, tp,
        { proportional: proportional.label, lockX: lockX.label, lockY: lockY.label, lockZ: lockZ.label });
    }

    // View
    const fv = gui.addFolder('View');
    fv.add(p, 'wireframe').name('wireframe').onChange((v: boolean) => host.setView({ wireframe: v }));
    fv.add(p, 'opacity', 0.1, 1, 0.05).name('opacity').onChange((v: number) => host.setView({ opacity: v }));
    tip(fv.add({ xray: () => host.setView({ opacity: host.state().view.opacity < 1 ? 1 : 0.35 }) }, 'xray').name('x-ray'), TIPS.xray);
    tip(fv.add(p, 'volumeColors').name('volume colours').onChange((v: boolean) => host.setView({ volumeColors: v })), TIPS.volumeColors);
    tip(fv.add(p, 'evalPoints').name('evaluation points').onChange((v: boolean) => host.setView({ evalPoints: v })), TIPS.evalPoints);
    tip(fv.add(p, 'evalSpans', 1, 32, 1).name('eval spans').onFinishChange((v: number) => host.setView({ evalSpans: v })), TIPS.evalSpans);
    fv.add(p, 'latticeLines').name('lattice lines').onChange((v: boolean) => host.setView({ latticeLines: v }));
    tip(fv.add(p, 'restGhost').name('rest lattice').onChange((v: boolean) => host.setView({ restGhost: v })), TIPS.restGhost);
    fv.add(p, 'pointSize', 4, 24, 1).name('point size').onChange((v: number) => host.setView({ pointSize: v }));
    fv.add(p, 'backend', [...BACKEND_NAMES]).name('backend').onChange((v: BackendName) => host.setBackend(v));
    tip(fv.add({ frame: () => host.frame() }, 'frame').name(KEY_LABELS.frame.label), TIPS.frame);
    fv.add({ help: () => host.toggleHelp() }, 'help').name(KEY_LABELS.help.label);

    fv.close();
    this.cue = place ? panelScrollCue(place.scroll, place.cue) : null;
    gui.onOpenClose(() => this.cue?.update());
    this.refresh();
  }

  /** Pulls every shown value from the host's state. */
  refresh(): void {
    const e = this.host.state();
    const p = this.params;
    const entries = [...BUILTIN_MODELS, ...e.importedModels];
    if (e.model && !entries.includes(e.model.entry)) entries.push(e.model.entry);
    const key = entries.join('\n');
    if (key !== this.modelListKey) {
      this.modelListKey = key;
      const parent = this.modelCtl.parent;
      const title = this.modelCtl.domElement.title;
      const before = this.modelCtl.domElement.nextSibling;
      // lil-gui's options() builds a new controller at the folder's end: put it back where it was
      this.modelCtl = this.modelCtl.options(entries).name('model').onChange(this.onModelPick);
      this.modelCtl.domElement.title = title;
      parent.$children.insertBefore(this.modelCtl.domElement, before);
    }
    this.outliner.refresh(e.objects);
    this.latticeList.refresh(e.lattices);
    p.addToScene = e.addToScene;
    if (e.model) {
      p.model = e.model.entry;
      p.subdivision = e.model.subdivision;
    }
    this.removeCtl.disable(!e.model?.imported);
    this.falloffCtl.show(e.lattice?.outside === 'falloff');
    this.curveCtl.show(e.lattice?.outside === 'falloff');
    if (e.lattice) {
      [p.nx, p.ny, p.nz] = e.lattice.counts;
      p.shape = e.lattice.shape.kind;
      if (p.shape !== this.rowShape) {
        this.rowShape = p.shape;
        const { row, plane } = rowPlaneLabels(p.shape);
        [...row, ...plane].forEach(([name, title], n) => { this.rowCtls[n]!.name(name).domElement.title = title; });
        // on rings the mirror plane is fixed (θ ↦ −θ, shapedMirror.ts): no axis to choose
        this.mirrorCtl.domElement.title = p.shape === 'box' ? TIPS.mirror : TIPS.mirrorShaped;
        this.mirrorAxisCtl.disable(p.shape !== 'box').domElement.title = p.shape === 'box' ? TIPS.mirrorAxis : TIPS.mirrorShaped;
      }
      [p.basisX, p.basisY, p.basisZ] = e.lattice.basis;
      p.outside = e.lattice.outside;
      // the slider spans the lattice's size: up to its longest edge, in steps of 1/1000 of it
      const edge = Math.max(...e.lattice.frame.axes.map((a) => Math.hypot(a[0], a[1], a[2])));
      this.falloffCtl.min(edge / 1000).max(edge).step(edge / 1000);
      if (e.lattice.falloff) { p.falloffDistance = e.lattice.falloff.distance; p.falloffCurve = e.lattice.falloff.curve; }
    }
    const c = e.selectionCentroid;
    if (c) [p.x, p.y, p.z] = c.map(displayCoordinate) as Vec3;
    p.oriented = e.fit.oriented;
    p.padding = e.fit.padding;
    p.restEdit = e.restEdit;
    p.boxMode = e.boxMode;
    Object.assign(p, {
      mirror: e.view.mirror, mirrorAxis: e.view.mirrorAxis, wireframe: e.view.wireframe, opacity: e.view.opacity,
      volumeColors: e.view.volumeColors, evalPoints: e.view.evalPoints, evalSpans: e.view.evalSpans,
      restGhost: e.view.restGhost, latticeLines: e.view.latticeLines, pointSize: e.view.pointSize,
      backend: e.backend,
    });
    this.refreshSurface();
    this.refreshPaint();
    this.refreshTransform();
    for (const ctl of this.gui.controllersRecursive()) ctl.updateDisplay();
    for (const ctl of this.coords) {
      ctl.disable(!c);
      // nothing selected: an empty field, not the last selection's stale number
      const input = (ctl as unknown as { $input?: HTMLInputElement }).$input;
      if (input && !c) {
        input.value = '';
        input.placeholder = 'no selection';
      }
    }
    this.cue?.update();
  }

  dispose(): void {
    this.gui.destroy();
  }
}

/** One line of explanation inside a folder (text only). */
function note(folder: GUI, text: string): void {
  const div = document.createElement('div');
  div.className = 'lw-note';
  div.textContent = text;
  folder.$children.appendChild(div);
}
