import { stringifyLattice, type BasisKind, type Lattice, type OutsideMode, type Vec3 } from '../core/index.js';
import type { DeformBackend } from '../three/DeformBackend.js';
import { EvaluationPointsHelper } from '../three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../three/LatticeHelper.js';
import type { ExportFormat } from './assets/exportModel.js';
import { DEFAULT_FIT, type EditorDocument, type FitSettings, type ModelRef } from './document/document.js';
import { DocumentHistory } from './document/documentHistory.js';
import { SceneLoader } from './document/sceneLoader.js';
import { StructureEdits } from './document/structureEdits.js';
import { errorText } from './errorText.js';
import { FileActions } from './files/fileActions.js';
import { JobQueue } from './jobs/jobQueue.js';
import { KeyboardShortcuts, type ShortcutTarget } from './keyboard/keyboard.js';
import { centroid, type Axis } from './latticeEdits.js';
import type { SceneModel } from './model.js';
import { Overlays } from './overlays/overlays.js';
import { PointEditor } from './pointEdit/pointEditor.js';
import { chooseBackend, type BackendName, type BackendRequest } from './scene/backendChoice.js';
import { BoundModel } from './scene/boundModel.js';
import { Selection, rowsOrPlanesThrough } from './selection.js';
import { SelectionGizmo, type GizmoMode } from './tools/gizmo.js';
import { Picking } from './tools/picking.js';
import { RestLatticeEdit } from './tools/restLatticeEdit.js';
import type { PanelHost, PanelState } from './ui/panel.js';
import { Viewport } from './viewport/viewport.js';
import { DEFAULT_VIEW, type ViewSettings } from './viewStyle/viewSettings.js';
import { ViewStyle } from './viewStyle/viewStyle.js';

export interface EditorElements {
  container: HTMLElement;
  message: HTMLElement;
  stats: HTMLElement;
}

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;
const GIZMO_VERB: Record<GizmoMode, string> = { translate: 'Move', rotate: 'Rotate', scale: 'Scale' };

/**
 * The composition root: makes the rooms (viewport, overlays, document history, point editing, structure
 * edits, view style, files, keyboard, tools), hands each the narrow interface it needs, and owns the live
 * state they share: the model, the lattice, the selection. Every edit goes: mutate the live lattice ->
 * tell the deformer which points moved -> commit a document snapshot (one history step per action).
 * It is also the panel's host (PanelHost) and what the test hook reads.
 */
export class Editor implements PanelHost, ShortcutTarget {
  /** The model's deformation backend (GPU by default where the renderer can run it; `setBackend`). */
  backend: DeformBackend;
  readonly viewport: Viewport;
  readonly overlays: Overlays;
  readonly latticeHelper = new LatticeHelper();
  readonly evalHelper: EvaluationPointsHelper;
  readonly selection = new Selection();
  readonly docs: DocumentHistory;
  readonly viewStyle: ViewStyle;
  readonly points: PointEditor;
  readonly structure: StructureEdits;
  readonly files: FileActions;
  readonly gizmo: SelectionGizmo;
  readonly picking: Picking;
  /** The model in the scene and the lattice it is bound to. */
  readonly bound: BoundModel;
  fit: FitSettings = { ...DEFAULT_FIT };
  ready = false;
  boxMode = false;
  /** "Edit rest lattice" (Set Volume): the gizmo moves the whole lattice, the model stays. */
  restEdit = false;

  /** Called after anything the panel shows may have changed. */
  onChange: () => void = () => {};
  /** Called after each committed document change (autosave hooks here). */
  onCommit: () => void = () => {};

  private readonly jobs = new JobQueue();
  private readonly loader: SceneLoader;
  private readonly restLattice: RestLatticeEdit;
  private readonly keyboard: KeyboardShortcuts;

  constructor(elements: EditorElements, backend: DeformBackend | BackendRequest = 'auto') {
    this.overlays = new Overlays({ message: elements.message, stats: elements.stats, helpParent: document.body });
    const stats = this.overlays.stats;
    this.viewport = new Viewport(elements.container, {
      beforeFrame: () => { if (this.bound.hasPending) this.bound.deformPending(); },
      rendered: (ms, now) => { stats.renderMs = ms; stats.frame(now); },
    });
    const { scene, camera, canvas } = this.viewport;
    const choice = typeof backend === 'string' ? chooseBackend(backend, this.viewport.renderer) : null;
    this.backend = choice ? choice.backend : (backend as DeformBackend);
    if (choice?.fallback) this.overlays.message.show(choice.fallback);
    stats.backend = this.backend.name;
    // the evaluation points read their positions back every update: always the CPU backend
    this.evalHelper = new EvaluationPointsHelper(16);
    this.evalHelper.visible = false;
    scene.add(this.latticeHelper, this.evalHelper);
    this.viewStyle = new ViewStyle({ lattice: this.latticeHelper, evalPoints: this.evalHelper });
    this.bound = new BoundModel({
      scene,
      restyle: () => this.applyView(),
      deformed: (lattice, r) => {
        if (r && r.changed !== 0) {
          // nothing moved shows ~0 ms; keep the last real update
          stats.lastUpdateMs = r.coreMs;
          stats.render();
        }
        this.latticeHelper.update(lattice);
        if (this.view.evalPoints) this.evalHelper.update(lattice);
        this.placeGizmo();
        this.viewport.requestRender();
      },
    });
    this.docs = new DocumentHistory({
      capture: () => this.captureDocument(),
      show: (d) => this.loader.show(d),
      busy: () => this.points.active || this.gizmo.dragging,
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      committed: () => this.committed(),
      changed: () => this.onChange(),
    });
    this.points = new PointEditor({
      lattice: () => this.lattice,
      mirrorAxis: () => this.mirrorAxis,
      moved: (indices) => { this.bound.moved(indices); this.viewport.requestRender(); },
      finish: (label) => {
        const ms = this.bound.deformPending();
        this.docs.commit(label);
        return ms;
      },
    });
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const editor = this;
    this.loader = new SceneLoader({
      bound: this.bound,
      get backend() { return editor.backend; },
      docs: this.docs,
      fit: () => this.fit,
      setFit: (f) => { this.fit = f; },
      working: (text, job) => this.overlays.working(text, job),
      progress: (t) => stats.setWorking(t),
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      clearSelection: () => this.selection.clear(),
      clampSelection: (n) => this.selection.clamp(n),
      frame: (moveCamera) => this.frame(moveCamera),
      sizesChanged: () => this.updateStats(),
      committed: () => this.committed(),
      changed: () => this.onChange(),
    });
    const replace = (lattice: Lattice, label: string) => {
      this.loader.installLattice(lattice, false);
      this.docs.commit(label);
    };
    this.restLattice = new RestLatticeEdit({
      helpers: () => [this.latticeHelper, this.evalHelper],
      lattice: () => this.lattice,
      replace,
      refused: (m) => { this.overlays.message.error(m); this.bound.deformPending(); },
      requestRender: () => this.viewport.requestRender(),
    });
    this.structure = new StructureEdits({
      lattice: () => this.lattice,
      vertexCount: () => this.model?.deformer.vertexCount ?? 0,
      restPositions: () => this.model?.deformer.restPositionsInRoot() ?? null,
      fit: () => this.fit,
      setFit: (f) => { this.fit = f; },
      replace,
      run: (job) => this.jobs.run(job),
      working: (text, job) => this.overlays.working(text, job),
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      changed: () => this.onChange(),
      frame: () => this.frame(false),
    });
    this.files = new FileActions({
      model: () => this.model,
      lattice: () => this.lattice,
      withOwnLooks: async (work) => {
        if (this.model) this.viewStyle.restoreOwnLooks(this.model);
        try { return await work(); } finally { this.applyView(); }
      },
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
    });

    // Order matters: the gizmo's and the pointer tool's pointerdown run before OrbitControls' so they can
    // switch orbiting off for presses they own.
    this.gizmo = new SelectionGizmo(camera, canvas, scene, {
      begin: () => { if (!this.restEdit) this.points.begin(this.selection.toArray()); },
      change: (m) => (this.restEdit ? this.restLattice.preview(m) : this.points.preview(m.elements)),
      end: () => (this.restEdit ? this.restLattice.end() : this.points.end(`${GIZMO_VERB[this.gizmo.mode]} points`)),
    });
    this.picking = new Picking({
      viewport: this.viewport, selection: this.selection, gizmo: this.gizmo, points: this.points, latticeHelper: this.latticeHelper,
      lattice: () => this.lattice,
      get boxMode() { return editor.boxMode; },
      set boxMode(v: boolean) { editor.boxMode = v; },
      pickingEnabled: () => !this.restEdit && this.ready,
    });
    const orbit = this.viewport.addOrbitControls();
    this.gizmo.controls.addEventListener('change', () => this.viewport.requestRender());
    this.gizmo.controls.addEventListener('dragging-changed', (e) => {
      orbit.enabled = !(e as unknown as { value: boolean }).value;
    });
    this.selection.onChange(() => {
      this.latticeHelper.setHighlight(this.selection.toArray(), this.picking.hover);
      this.placeGizmo();
      this.viewport.requestRender();
      this.onChange();
    });
    this.keyboard = new KeyboardShortcuts(window, this);
  }

  get model(): SceneModel | null { return this.bound.model; }
  /** The live lattice (throws before the first model is in). */
  get lattice(): Lattice { return this.bound.lattice; }
  get view(): ViewSettings { return this.viewStyle.settings; }
  get doc(): EditorDocument | null { return this.docs.doc; }
  get mirrorAxis(): Axis | null { return this.view.mirror ? AXIS_INDEX[this.view.mirrorAxis] : null; }

  // ---------------------------------------------------------------- document

  captureDocument(): EditorDocument {
    if (!this.model) throw new Error('no model');
    return { model: this.model.ref, lattice: stringifyLattice(this.lattice), subdivision: this.model.subdivision, fit: { ...this.fit } };
  }

  undo(): Promise<void> { return this.jobs.run(() => this.docs.step('undo')); }
  redo(): Promise<void> { return this.jobs.run(() => this.docs.step('redo')); }

  private committed(): void {
    this.onCommit();
    this.onChange();
  }

  private updateStats(): void {
    const stats = this.overlays.stats;
    stats.vertices = this.model?.deformer.vertexCount ?? 0;
    stats.meshes = this.model?.deformer.meshCount ?? 0;
    stats.controlPoints = this.bound.latticeOrNull?.count ?? 0;
    stats.render();
  }

  // ---------------------------------------------------------------- models (one job at a time)

  /** Loads the default (or a restored) document at start-up. */
  async init(restored?: { doc: EditorDocument; view?: Partial<ViewSettings> }): Promise<void> {
    await this.jobs.run(async () => {
      if (restored) {
        try {
          Object.assign(this.view, restored.view ?? {});
          this.fit = { ...restored.doc.fit };
          await this.loader.load(restored.doc.model, restored.doc.subdivision, restored.doc.lattice);
          this.docs.adopt();
        } catch (error) {
          this.overlays.message.error(`Could not restore the saved session: ${errorText(error)}`);
        }
      }
      if (!this.model) await this.loader.loadDefault();
      this.viewport.renderNow();
      this.viewport.start();
      this.ready = true;
      this.onChange();
    });
  }

  /** Back to the default model and settings; history cleared. (The caller clears saved state.) */
  reset(): Promise<void> {
    return this.jobs.run(async () => {
      Object.assign(this.view, DEFAULT_VIEW);
      this.fit = { ...DEFAULT_FIT };
      this.restEdit = false;
      await this.loader.loadDefault();
      this.docs.restart();
      this.committed();
    });
  }

  /** Switches to a built-in model (one undo step); the new model gets a fitted 4x4x4 lattice. */
  setModel(name: string, options: { detail?: number } = {}): Promise<void> {
    const ref: ModelRef = options.detail ? { kind: 'builtin', name, detail: options.detail } : { kind: 'builtin', name };
    return this.jobs.run(() => this.loader.switchModel(ref, 'Switch model'));
  }

  /** Imports a file (one undo step). Errors name the file; the current model and edits stay untouched. */
  importFile(name: string, bytes: ArrayBuffer): Promise<void> {
    return this.jobs.run(() => this.loader.switchModel({ kind: 'file', name, bytes }, 'Import model'));
  }

  setSubdivision(level: number): Promise<void> {
    return this.jobs.run(() => this.loader.setSubdivision(level));
  }

  // ---------------------------------------------------------------- view

  applyView(): void {
    this.viewStyle.apply(this.model, this.bound.latticeOrNull);
    this.viewport.requestRender();
  }

  /** Changes view settings (not undoable; autosaved). */
  setView(changes: Partial<ViewSettings>): void {
    const colorsBefore = this.view.volumeColors;
    Object.assign(this.view, changes);
    this.applyView();
    if (this.view.volumeColors !== colorsBefore && this.model) this.bound.deformAll();
    this.committed();
  }

  /** Fits the view to the lattice; `moveCamera` false keeps the camera where it is. */
  frame(moveCamera = true): void {
    const lattice = this.bound.latticeOrNull;
    if (!lattice) return;
    this.viewport.frame(lattice.points, moveCamera);
    this.gizmo.controls.setSize(0.9);
  }

  // ---------------------------------------------------------------- the panel's host

  state(): PanelState {
    return {
      model: this.model ? { ref: this.model.ref, subdivision: this.model.subdivision } : null,
      lattice: this.bound.latticeOrNull,
      selectionCentroid: this.bound.latticeOrNull ? centroid(this.lattice, this.selection.toArray()) : null,
      fit: this.fit, restEdit: this.restEdit, gizmoMode: this.gizmo.mode, boxMode: this.boxMode, view: this.view,
      undoLabel: this.docs.history.undoLabel, redoLabel: this.docs.history.redoLabel,
      backend: this.backend.name === 'gpu' ? 'gpu' : 'cpu',
    };
  }

  toggleHelp(): void { this.overlays.help.toggle(); }
  setCounts(counts: Vec3): void { this.structure.setCounts(counts); }
  setBasis(axis: Axis | 'all', basis: BasisKind): void { this.structure.setBasis(axis, basis); }
  setOutside(outside: OutsideMode): void { this.structure.setOutside(outside); }
  resetLattice(): void { this.structure.reset(); }
  refit(fit: Partial<FitSettings> = {}): void { this.structure.refit(fit); }
  loadLatticeText(fileName: string, text: string): void { this.structure.loadText(fileName, text); }
  exportAs(format: ExportFormat): Promise<void> { return this.files.exportAs(format); }
  saveLattice(): void { this.files.saveLattice(); }
  setBoxMode(on: boolean): void { this.boxMode = on; }

  /** Moves the model to the CPU or GPU deformation backend (not undoable: the shape is the same). */
  setBackend(name: BackendName): Promise<void> {
    return this.jobs.run(async () => {
      if (name === this.backend.name) return;
      const choice = chooseBackend(name, this.viewport.renderer);
      if (choice.fallback) this.overlays.message.error(choice.fallback);
      if (choice.name === this.backend.name) { this.onChange(); return; }
      await this.overlays.working(`Switching to the ${choice.name.toUpperCase()} backend…`, () => {
        this.backend = choice.backend;
        this.overlays.stats.backend = choice.name;
        this.bound.switchBackend(choice.backend);
      });
      this.overlays.message.show(`Deforming on the ${choice.name.toUpperCase()}`);
      this.onChange();
    });
  }

  startBoxSelect(): void {
    this.boxMode = true;
    this.overlays.message.show('Box select: drag a rectangle');
  }

  escape(): void {
    const help = this.overlays.help;
    if (help.visible) help.hide();
    else if (this.boxMode) this.boxMode = false;
    else this.selectNone();
  }

  toggleMirror(): void {
    this.setView({ mirror: !this.view.mirror });
    this.overlays.message.show(`Mirror ${this.view.mirror ? 'on' : 'off'}`);
  }

  setSelectionCentroid(target: Vec3): void { this.points.moveCentroidTo(this.selection.toArray(), target); }
  selectAll(): void { this.selection.set(Array.from({ length: this.lattice.count }, (_, i) => i)); }
  selectNone(): void { this.selection.clear(); }

  /** Extends the selection to the row (along `axis`) or plane (fixed `axis` coordinate) through each selected point. */
  selectRowOrPlane(kind: 'row' | 'plane', axis: Axis): void {
    const sel = this.selection.toArray();
    if (sel.length === 0) this.overlays.message.show('Select a point first');
    else this.selection.set(rowsOrPlanesThrough(this.lattice.counts, sel, kind, axis));
  }

  setGizmoMode(mode: GizmoMode): void {
    this.gizmo.setMode(mode);
    this.viewport.requestRender();
    this.onChange();
  }

  setRestEdit(on: boolean): void {
    this.restEdit = on;
    if (on) {
      this.picking.setHover(-1);
      this.selection.clear();
    }
    this.placeGizmo();
    this.latticeHelper.showGhost = on || this.view.restGhost;
    this.overlays.message.show(on ? 'Editing the rest lattice: the gizmo moves the whole lattice, the model stays' : 'Back to editing points');
    this.viewport.requestRender();
    this.onChange();
  }

  private placeGizmo(): void {
    const lattice = this.bound.latticeOrNull;
    if (!lattice) return;
    const all = this.restEdit ? Array.from({ length: lattice.count }, (_, i) => i) : this.selection.toArray();
    this.gizmo.place(centroid(lattice, all));
  }

  dispose(): void {
    this.keyboard.dispose();
    this.picking.dispose();
    this.gizmo.dispose();
    this.latticeHelper.dispose();
    this.evalHelper.dispose();
    this.overlays.dispose();
    this.bound.dispose();
    this.viewStyle.dispose();
    this.viewport.dispose();
  }
}
