import GUI, { type Controller } from 'lil-gui';
import { BASIS_KINDS, type BasisKind, type Lattice, type OutsideMode, type Vec3 } from '../../core/index.js';
import { BUILTIN_MODELS } from '../assets/builtinModels.js';
import type { ExportFormat } from '../assets/exportModel.js';
import { modelLabel, type FitSettings, type ModelRef } from '../document/document.js';
import type { Axis } from '../latticeEdits.js';
import { BACKEND_NAMES, type BackendName } from '../scene/backendChoice.js';
import type { GizmoMode } from '../tools/gizmo.js';
import type { ViewSettings } from '../viewStyle/viewSettings.js';

/** Page-level actions (file pickers, starting over) the page wires in. */
export interface PanelActions {
  openImport(): void;
  openLoadLattice(): void;
  newDocument(): void;
}

/** Everything the panel shows. */
export interface PanelState {
  model: { ref: ModelRef; subdivision: number } | null;
  lattice: Lattice | null;
  /** Centroid of the selected points, null with none selected. */
  selectionCentroid: Vec3 | null;
  fit: Readonly<FitSettings>;
  restEdit: boolean;
  gizmoMode: GizmoMode;
  boxMode: boolean;
  view: Readonly<ViewSettings>;
  undoLabel: string | undefined;
  redoLabel: string | undefined;
  /** The deformation backend in use. */
  backend: BackendName;
}

/** What the panel's controls do: the editor hands this in (the panel never sees the editor). */
export interface PanelHost {
  state(): PanelState;
  undo(): void;
  redo(): void;
  toggleHelp(): void;
  setModel(name: string): void;
  setSubdivision(level: number): void;
  setCounts(counts: Vec3): void;
  setBasis(axis: Axis | 'all', basis: BasisKind): void;
  setOutside(outside: OutsideMode): void;
  resetLattice(): void;
  refit(fit?: Partial<FitSettings>): void;
  setRestEdit(on: boolean): void;
  setGizmoMode(mode: GizmoMode): void;
  setSelectionCentroid(target: Vec3): void;
  selectAll(): void;
  selectNone(): void;
  setBoxMode(on: boolean): void;
  selectRowOrPlane(kind: 'row' | 'plane', axis: Axis): void;
  setView(changes: Partial<ViewSettings>): void;
  frame(): void;
  exportAs(format: ExportFormat): Promise<void>;
  saveLattice(): void;
  setBackend(name: BackendName): void;
}

/**
 * The lil-gui panel: folders Model, Lattice, Selection, View, File. Labels are plain words and stable
 * (browser tests click them by text). `refresh()` pulls every value back from the host's state.
 */
export class Panel {
  readonly gui: GUI;
  private readonly host: PanelHost;
  private readonly params = {
    model: 'teapot', subdivision: 0,
    nx: 4, ny: 4, nz: 4,
    basisX: 'bernstein' as BasisKind, basisY: 'bernstein' as BasisKind, basisZ: 'bernstein' as BasisKind,
    outside: 'keep' as OutsideMode, oriented: false, padding: 0.05, restEdit: false,
    gizmo: 'translate' as GizmoMode, x: 0, y: 0, z: 0, mirror: false, mirrorAxis: 'x' as 'x' | 'y' | 'z', boxMode: false,
    wireframe: false, opacity: 1, volumeColors: false, evalPoints: false, evalSpans: 16, restGhost: false,
    latticeLines: true, pointSize: 11, backend: 'gpu' as BackendName,
  };
  private readonly coords: Controller[] = [];
  private readonly undoCtl: Controller;
  private readonly redoCtl: Controller;
  private modelCtl: Controller;

  private readonly onModelPick = (v: string) => {
    if ((BUILTIN_MODELS as readonly string[]).includes(v)) this.host.setModel(v);
  };

  constructor(host: PanelHost, actions: PanelActions) {
    this.host = host;
    const p = this.params;
    const gui = new GUI({ title: 'latticework', width: 250 });
    gui.domElement.id = 'panel';
    this.gui = gui;
    const fire = (fn: () => unknown) => () => void fn();

    const top = {
      Undo: () => host.undo(),
      Redo: () => host.redo(),
      help: () => host.toggleHelp(),
    };
    this.undoCtl = gui.add(top, 'Undo').name('Undo');
    this.redoCtl = gui.add(top, 'Redo').name('Redo');

    // Model
    const fm = gui.addFolder('Model');
    this.modelCtl = fm.add(p, 'model', [...BUILTIN_MODELS]).name('model').onChange(this.onModelPick);
    fm.add({ imp: () => actions.openImport() }, 'imp').name('Import…');
    fm.add(p, 'subdivision', 0, 3, 1).name('subdivision').onFinishChange((v: number) => host.setSubdivision(v));

    // Lattice
    const fl = gui.addFolder('Lattice');
    const counts = () => host.setCounts([p.nx, p.ny, p.nz]);
    fl.add(p, 'nx', 2, 16, 1).name('nx').onFinishChange(counts);
    fl.add(p, 'ny', 2, 16, 1).name('ny').onFinishChange(counts);
    fl.add(p, 'nz', 2, 16, 1).name('nz').onFinishChange(counts);
    const bases = [...BASIS_KINDS];
    fl.add(p, 'basisX', bases).name('basis x').onChange((v: BasisKind) => host.setBasis(0, v));
    fl.add(p, 'basisY', bases).name('basis y').onChange((v: BasisKind) => host.setBasis(1, v));
    fl.add(p, 'basisZ', bases).name('basis z').onChange((v: BasisKind) => host.setBasis(2, v));
    fl.add(p, 'outside', ['keep', 'extend']).name('outside').onChange((v: OutsideMode) => host.setOutside(v));
    fl.add({ reset: () => host.resetLattice() }, 'reset').name('Reset');
    fl.add({ refit: () => host.refit() }, 'refit').name('Re-fit');
    fl.add(p, 'oriented').name('oriented fit').onChange((v: boolean) => host.refit({ oriented: v }));
    fl.add(p, 'padding', 0, 0.5, 0.01).name('padding').onFinishChange((v: number) => host.refit({ padding: v }));
    fl.add(p, 'restEdit').name('edit rest lattice').onChange((v: boolean) => host.setRestEdit(v));

    // Selection
    const fs = gui.addFolder('Selection');
    fs.add(p, 'gizmo', ['translate', 'rotate', 'scale']).name('gizmo').onChange((v: GizmoMode) => host.setGizmoMode(v));
    for (const axis of ['x', 'y', 'z'] as const) {
      this.coords.push(fs.add(p, axis).name(axis).decimals(3).onFinishChange(() => host.setSelectionCentroid([p.x, p.y, p.z])));
    }
    fs.add({ all: () => host.selectAll() }, 'all').name('Select all');
    fs.add({ none: () => host.selectNone() }, 'none').name('Select none');
    fs.add(p, 'boxMode').name('box select').onChange((v: boolean) => host.setBoxMode(v));
    const rp = (kind: 'row' | 'plane', axis: Axis) => () => host.selectRowOrPlane(kind, axis);
    fs.add({ f: rp('row', 0) }, 'f').name('Select row x');
    fs.add({ f: rp('row', 1) }, 'f').name('Select row y');
    fs.add({ f: rp('row', 2) }, 'f').name('Select row z');
    fs.add({ f: rp('plane', 0) }, 'f').name('Select plane i');
    fs.add({ f: rp('plane', 1) }, 'f').name('Select plane j');
    fs.add({ f: rp('plane', 2) }, 'f').name('Select plane k');
    fs.add(p, 'mirror').name('mirror').onChange((v: boolean) => host.setView({ mirror: v }));
    fs.add(p, 'mirrorAxis', ['x', 'y', 'z']).name('mirror axis').onChange((v: 'x' | 'y' | 'z') => host.setView({ mirrorAxis: v }));

    // View
    const fv = gui.addFolder('View');
    fv.add(p, 'wireframe').name('wireframe').onChange((v: boolean) => host.setView({ wireframe: v }));
    fv.add(p, 'opacity', 0.1, 1, 0.05).name('opacity').onChange((v: number) => host.setView({ opacity: v }));
    fv.add({ xray: () => host.setView({ opacity: host.state().view.opacity < 1 ? 1 : 0.35 }) }, 'xray').name('x-ray');
    fv.add(p, 'volumeColors').name('volume colours').onChange((v: boolean) => host.setView({ volumeColors: v }));
    fv.add(p, 'evalPoints').name('evaluation points').onChange((v: boolean) => host.setView({ evalPoints: v }));
    fv.add(p, 'evalSpans', 1, 32, 1).name('eval spans').onFinishChange((v: number) => host.setView({ evalSpans: v }));
    fv.add(p, 'latticeLines').name('lattice lines').onChange((v: boolean) => host.setView({ latticeLines: v }));
    fv.add(p, 'restGhost').name('rest lattice').onChange((v: boolean) => host.setView({ restGhost: v }));
    fv.add(p, 'pointSize', 4, 24, 1).name('point size').onChange((v: number) => host.setView({ pointSize: v }));
    fv.add(p, 'backend', [...BACKEND_NAMES]).name('backend').onChange((v: BackendName) => host.setBackend(v));
    fv.add({ frame: () => host.frame() }, 'frame').name('Frame model');
    fv.add(top, 'help').name('Shortcuts (?)');

    // File
    const ff = gui.addFolder('File');
    const exp = (f: ExportFormat) => fire(() => host.exportAs(f));
    ff.add({ f: exp('obj') }, 'f').name('Export OBJ');
    ff.add({ f: exp('stl') }, 'f').name('Export STL');
    ff.add({ f: exp('ply') }, 'f').name('Export PLY');
    ff.add({ f: exp('glb') }, 'f').name('Export GLB');
    ff.add({ f: () => host.saveLattice() }, 'f').name('Save lattice');
    ff.add({ f: () => actions.openLoadLattice() }, 'f').name('Load lattice…');
    ff.add({ f: () => actions.newDocument() }, 'f').name('New');

    fv.close();
    this.refresh();
  }

  /** Pulls every shown value from the host's state. */
  refresh(): void {
    const e = this.host.state();
    const p = this.params;
    if (e.model) {
      const label = e.model.ref.kind === 'builtin' ? e.model.ref.name : modelLabel(e.model.ref);
      if (e.model.ref.kind === 'file' && !(this.modelCtl as unknown as { _values: string[] })._values.includes(label)) {
        const parent = this.modelCtl.parent;
        this.modelCtl = this.modelCtl.options([...BUILTIN_MODELS, label]).name('model').onChange(this.onModelPick);
        parent.$children.insertBefore(this.modelCtl.domElement, parent.$children.firstChild);
      }
      p.model = label;
      p.subdivision = e.model.subdivision;
    }
    if (e.lattice) {
      [p.nx, p.ny, p.nz] = e.lattice.counts;
      [p.basisX, p.basisY, p.basisZ] = e.lattice.basis;
      p.outside = e.lattice.outside;
      const c = e.selectionCentroid;
      if (c) [p.x, p.y, p.z] = c;
      for (const ctl of this.coords) ctl.disable(!c);
    }
    p.oriented = e.fit.oriented;
    p.padding = e.fit.padding;
    p.restEdit = e.restEdit;
    p.gizmo = e.gizmoMode;
    p.boxMode = e.boxMode;
    Object.assign(p, {
      mirror: e.view.mirror, mirrorAxis: e.view.mirrorAxis, wireframe: e.view.wireframe, opacity: e.view.opacity,
      volumeColors: e.view.volumeColors, evalPoints: e.view.evalPoints, evalSpans: e.view.evalSpans,
      restGhost: e.view.restGhost, latticeLines: e.view.latticeLines, pointSize: e.view.pointSize,
      backend: e.backend,
    });
    this.undoCtl.disable(e.undoLabel === undefined);
    this.redoCtl.disable(e.redoLabel === undefined);
    this.undoCtl.domElement.title = e.undoLabel ? `Undo ${e.undoLabel}` : 'Nothing to undo';
    this.redoCtl.domElement.title = e.redoLabel ? `Redo ${e.redoLabel}` : 'Nothing to redo';
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
  }

  dispose(): void {
    this.gui.destroy();
  }
}
