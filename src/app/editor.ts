import { stringifyLattice, type BasisKind, type Lattice, type OutsideMode, type Vec3 } from '../core/index.js';
import type { DeformBackend } from '../three/DeformBackend.js';
import { EvaluationPointsHelper } from '../three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../three/LatticeHelper.js';
import { AnimationRoom } from './animation/animationRoom.js';
import type { ExportFormat } from './assets/exportModel.js';
import type { SavedExtras } from './autosave.js';
import { DEFAULT_FIT, DEFAULT_MODEL, sameModel, type EditorDocument, type FitSettings, type ModelRef } from './document/document.js';
import { DocumentHistory } from './document/documentHistory.js';
import { ImportedModels } from './document/importedModels.js';
import { SceneLoader } from './document/sceneLoader.js';
import { StructureEdits } from './document/structureEdits.js';
import { errorText } from './errorText.js';
import { FileActions } from './files/fileActions.js';
import { JobQueue } from './jobs/jobQueue.js';
import { KeyboardShortcuts, type ShortcutTarget } from './keyboard/keyboard.js';
import type { TimelineKeyAction } from './keyboard/keymap.js';
import { centroid, type Axis } from './latticeEdits.js';
import type { SceneModel } from './model.js';
import { InfluenceOverlay } from './overlays/influence.js';
import { Overlays } from './overlays/overlays.js';
import { PointEditor } from './pointEdit/pointEditor.js';
import { TransformTools, latticeQuaternion } from './pointEdit/transformTools.js';
import type { ModalKind } from './tools/modalState.js';
import type { TransformPanelHost } from './pointEdit/transformPanel.js';
import { effectiveRadius } from './pointEdit/transformSettings.js';
import type { ViewName } from './viewport/views.js';
import { chooseBackend, type BackendName, type BackendRequest } from './scene/backendChoice.js';
import { BoundModel } from './scene/boundModel.js';
import { Selection, rowsOrPlanesThrough } from './selection.js';
import { SelectionGizmo, type GizmoMode } from './tools/gizmo.js';
import { Picking } from './tools/picking.js';
import { RestLatticeEdit } from './tools/restLatticeEdit.js';
import { SurfaceRoom } from './tools/surfaceToolRoom.js';
import { volumeText } from './volume/volumeReadout.js';
import type { PanelHost, PanelState } from './ui/panel.js';
import { gridUnder, Viewport } from './viewport/viewport.js';
import { DEFAULT_VIEW, type ViewSettings } from './viewStyle/viewSettings.js';
import { ViewStyle } from './viewStyle/viewStyle.js';

export interface EditorElements {
  container: HTMLElement;
  message: HTMLElement;
  stats: HTMLElement;
}

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;
/** Points per axis "Use B-spline (local)" raises a lattice to. */
const LOCAL_MIN_COUNT = 6;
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
  /** The surface tool (D), pins, the volume readout and preserve volume. */
  readonly surface: SurfaceRoom;
  /** Modal G/R/S, proportional editing, pivot, 3D cursor, locks, numpad views, axis widget. */
  readonly transforms: TransformTools;
  /** The model in the scene and the lattice it is bound to. */
  readonly bound: BoundModel;
  /** Imported files the model list offers until removed (autosaved). */
  readonly importedModels = new ImportedModels();
  /** Hovering a point shows the vertices it moves. */
  readonly influence: InfluenceOverlay;
  /** The timeline: the animation, its playhead, the strip under the view, onion skin, animation files. */
  readonly animation: AnimationRoom;
  private allPoints: number[] = [];
  fit: FitSettings = { ...DEFAULT_FIT };
  ready = false;
  private box = false;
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
  /** Control points the running point edit wrote (preserve volume leaves them where the user put them). */
  private readonly pointEditMoved = new Set<number>();

  /** B-key box mode: the next plain drag draws a rectangle (the panel's checkbox and toolbar show it). */
  get boxMode(): boolean { return this.box; }
  set boxMode(on: boolean) {
    if (on === this.box) return;
    this.box = on;
    // the "drag a rectangle" prompt goes with the mode it describes
    if (!on && this.overlays.message.element.textContent?.startsWith('Box select')) this.overlays.message.clear();
    this.onChange();
  }

  constructor(elements: EditorElements, backend: DeformBackend | BackendRequest = 'auto') {
    this.overlays = new Overlays({ message: elements.message, stats: elements.stats, helpParent: document.body });
    const stats = this.overlays.stats;
    this.viewport = new Viewport(elements.container, {
      beforeFrame: () => {
        // playback: only the lattice changes per frame (applyPoseAt, then all points to the deformer)
        this.animation.timeline.tick(performance.now());
        stats.frameMs = this.animation.timeline.frameMs;
        if (this.bound.hasPending) this.bound.deformPending();
      },
      rendered: (ms, now) => { stats.renderMs = ms; stats.frame(now); this.transforms.rendered(); },
    });
    const { scene, camera, canvas } = this.viewport;
    const choice = typeof backend === 'string' ? chooseBackend(backend, this.viewport.renderer) : null;
    this.backend = choice ? choice.backend : (backend as DeformBackend);
    if (choice?.fallback) this.overlays.message.show(choice.fallback);
    stats.backend = this.backend.name;
    // the evaluation points read their positions back every update: always the CPU backend
    this.evalHelper = new EvaluationPointsHelper(16);
    this.evalHelper.visible = false;
    this.influence = new InfluenceOverlay({
      rest: () => this.model?.deformer.restPositionsInRoot() ?? null,
      deformed: () => this.model?.deformer.deformedPositionsInRoot() ?? null,
    });
    scene.add(this.latticeHelper, this.evalHelper, this.influence);
    this.viewStyle = new ViewStyle({ lattice: this.latticeHelper, evalPoints: this.evalHelper });
    this.bound = new BoundModel({
      scene,
      restyle: (model) => { this.surface?.modelInstalled(model); this.applyView(); },
      deformed: (lattice, r) => {
        if (r && r.changed !== 0) {
          // nothing moved shows ~0 ms; keep the last real update
          stats.lastUpdateMs = r.coreMs;
          stats.render();
        }
        this.latticeHelper.update(lattice);
        if (this.view.evalPoints) this.evalHelper.update(lattice);
        // the dots follow the model; mid-drag they would lag a frame behind, so they wait for the release
        const hover = (this.picking as Picking | undefined)?.hover ?? -1; // undefined during construction
        if (this.influence.visible || hover >= 0) this.influence.show(lattice, this.points.active ? -1 : hover);
        this.placeGizmo();
        this.surface?.deformed();
        this.viewport.requestRender();
      },
    });
    this.docs = new DocumentHistory({
      capture: () => this.captureDocument(),
      show: async (d) => {
        await this.loader.show(d);
        this.surface.showPins(d.pins);
        this.transforms.adoptLocks(d.locks);
        this.animation.timeline.adoptText(d.animation);
      },
      busy: () => this.points.active || this.gizmo.dragging || this.surface.tool.dragging || this.transforms.modal.active,
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      committed: () => this.committed(),
      changed: () => this.onChange(),
    });
    this.points = new PointEditor({
      lattice: () => this.lattice,
      mirrorAxis: () => this.mirrorAxis,
      locks: () => this.transforms.locks,
      moved: (indices) => {
        this.bound.moved(indices);
        for (const i of indices) this.pointEditMoved.add(i);
        this.surface.afterPointEdit(indices, false);
        this.viewport.requestRender();
      },
      finish: (label) => {
        this.surface.afterPointEdit([...this.pointEditMoved], true);
        this.pointEditMoved.clear();
        this.animation.timeline.edited(); // on a key: that key; between keys: auto-key or "not keyed"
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
      this.animation.timeline.structureEdited(lattice); // keys resampled / reshaped, or the edit keyed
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

    this.animation = new AnimationRoom({
      scene,
      model: () => this.model,
      lattice: () => this.bound.latticeOrNull,
      posedAll: () => {
        const n = this.lattice.count;
        if (this.allPoints.length !== n) this.allPoints = Array.from({ length: n }, (_, i) => i);
        this.bound.moved(this.allPoints);
        this.viewport.requestRender();
      },
      commit: (label) => this.docs.commit(label),
      installLattice: (lattice) => this.loader.installLattice(lattice, true),
      run: (job) => this.jobs.run(job),
      withOwnLooks: async (work) => {
        if (this.model) this.viewStyle.restoreOwnLooks(this.model);
        try { return await work(); } finally { this.applyView(); }
      },
      requestRender: () => this.viewport.requestRender(),
      ready: () => this.ready && !!this.model,
      busy: () => this.points.active || this.gizmo.dragging,
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
    });

    // Order matters: the gizmo's and the pointer tool's pointerdown run before OrbitControls' so they can
    // switch orbiting off for presses they own.
    this.gizmo = new SelectionGizmo(camera, canvas, scene, {
      begin: () => { if (!this.restEdit) this.points.begin(this.selection.toArray(), { weights: this.transforms.dragWeights(this.selection.toArray()) }); },
      change: (m) => (this.restEdit ? this.restLattice.preview(m)
        : this.points.preview(m.elements, this.transforms.pivot()?.individual ? this.transforms.pivot()!.point : null)),
      end: () => (this.restEdit ? this.restLattice.end() : this.points.end(`${GIZMO_VERB[this.gizmo.mode]} points`)),
    });
    this.picking = new Picking({
      viewport: this.viewport, selection: this.selection, gizmo: this.gizmo, points: this.points,
      latticeHelper: {
        setHighlight: (sel, hover) => {
          this.latticeHelper.setHighlight(sel, hover);
          this.influence.show(this.bound.latticeOrNull, hover ?? -1);
        },
      },
      lattice: () => this.lattice,
      dragWeights: (sel) => this.transforms.dragWeights(sel),
      get boxMode() { return editor.boxMode; },
      set boxMode(v: boolean) { editor.boxMode = v; },
      pickingEnabled: () => !this.restEdit && this.ready && !this.surface.surfaceMode,
    });
    this.surface = new SurfaceRoom({
      scene, canvas, camera,
      get controls() { return editor.viewport.controls; },
      ready: () => this.ready && !this.restEdit,
      model: () => this.model,
      lattice: () => this.bound.latticeOrNull,
      gizmoWantsPointer: () => this.gizmo.dragging || this.gizmo.hovering,
      editing: () => this.points.active || this.gizmo.dragging || this.surface.tool.dragging,
      moved: (indices) => this.bound.moved(Array.from(indices)),
      flush: () => { this.bound.deformPending(); },
      commit: (label) => { this.bound.deformPending(); this.docs.commit(label); },
      showVolume: (n) => { stats.volume = volumeText(n); stats.render(); },
      requestRender: () => this.viewport.requestRender(),
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      changed: () => this.onChange(),
    });
    const orbit = this.viewport.addOrbitControls();
    // the camera is autosaved too (restored on reload)
    orbit.addEventListener('end', () => this.onCommit());
    // the pointer left the canvas (onto the panel, out of the window): nothing is hovered any more
    canvas.addEventListener('pointerleave', () => { if (!this.points.active) this.picking.setHover(-1); });
    // before the shortcuts: a running modal transform owns the keys
    this.transforms = new TransformTools({
      viewport: this.viewport, points: this.points,
      lattice: () => this.bound.latticeOrNull, selection: () => this.selection.toArray(),
      screenPoints: () => this.picking.screenPoints(), surface: () => this.model?.root ?? null,
      busy: () => this.points.active || this.gizmo.dragging,
      showLocks: (locks) => { this.latticeHelper.setLocks(locks); this.viewport.requestRender(); },
      commit: (label) => this.docs.commit(label),
      status: (t) => this.overlays.message.show(t),
      gizmoVisible: (on) => { this.gizmo.controls.getHelper().visible = on; },
      changed: () => { this.placeGizmo(); this.onChange(); },
    }, canvas.parentElement ?? document.body);
    this.viewport.onCameraSwitch = (camera) => { this.gizmo.controls.camera = camera; };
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
    // the animation belongs to the lattice of one model: another model starts without one
    const shown = this.docs.doc;
    if (shown && !sameModel(shown.model, this.model.ref)) this.animation.timeline.clear();
    else this.animation.timeline.follow(this.lattice);
    const animation = this.animation.timeline.documentText();
    const pins = this.surface.pins.count > 0 ? { pins: this.surface.pins.toArray() } : {};
    const locks = this.transforms.locksText();
    return {
      model: this.model.ref, lattice: stringifyLattice(this.lattice), subdivision: this.model.subdivision, fit: { ...this.fit },
      ...pins, ...(locks ? { locks } : {}), ...(animation !== undefined ? { animation } : {}),
    };
  }

  /** Space, ←/→, K/I, Alt+K/Delete (the timeline's keys). */
  timelineKey(action: TimelineKeyAction): void { this.animation.key(action); }

  undo(): Promise<void> { return this.jobs.run(() => this.docs.step('undo')); }
  redo(): Promise<void> { return this.jobs.run(() => this.docs.step('redo')); }

  private committed(): void {
    this.surface.keepVolume();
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
  async init(restored?: { doc: EditorDocument; view?: Partial<ViewSettings> } & SavedExtras): Promise<void> {
    await this.jobs.run(async () => {
      if (restored) {
        this.importedModels.replaceAll(restored.imported ?? []);
        try {
          this.animation.timeline.adoptText(restored.doc.animation);
          Object.assign(this.view, restored.view ?? {});
          this.fit = { ...restored.doc.fit };
          await this.loader.load(restored.doc.model, restored.doc.subdivision, restored.doc.lattice);
          this.surface.showPins(restored.doc.pins);
          this.transforms.adoptLocks(restored.doc.locks);
          this.docs.adopt();
          if (restored.camera) this.viewport.setCameraState(restored.camera);
        } catch (error) {
          this.overlays.message.error(`Could not restore the saved session: ${errorText(error)}`);
        }
        if (restored.history && this.doc) {
          try {
            this.docs.restorePersisted(restored.history);
          } catch (error) {
            console.warn('latticework: the saved undo history could not be read; starting without it', error);
          }
        }
      }
      if (!this.model) await this.loader.loadDefault();
      this.viewport.renderNow();
      this.transforms.rendered(); // the axis widget follows the first frame too
      this.viewport.start();
      this.ready = true;
      this.onChange();
    });
  }

  /** Back to the default model, fit and view: one undo step ("New"), so Ctrl+Z brings the work back. */
  newDocument(): Promise<void> {
    return this.jobs.run(async () => {
      Object.assign(this.view, DEFAULT_VIEW);
      this.fit = { ...DEFAULT_FIT };
      if (this.restEdit) this.setRestEdit(false);
      this.applyView();
      this.surface.showPins([]);
      this.animation.timeline.clear();
      await this.loader.switchModel(DEFAULT_MODEL, 'New');
      this.overlays.message.show('New: the default teapot (Ctrl+Z brings your work back)');
    });
  }

  /** Whether there is work a "New" would replace: undoable steps, or another model than the default. */
  hasEdits(): boolean {
    const ref = this.model?.ref;
    return this.docs.history.canUndo || (!!ref && !sameModel(ref, DEFAULT_MODEL));
  }

  /** What the autosave stores beside the document: history (as diffs), camera, imported-model list. */
  persisted(): SavedExtras {
    return {
      history: this.docs.persisted(),
      camera: this.viewport.cameraState(),
      imported: this.importedModels.all,
    };
  }

  /** Switches to a built-in model (one undo step); the new model gets a fitted 4x4x4 lattice. */
  setModel(name: string, options: { detail?: number } = {}): Promise<void> {
    const ref: ModelRef = options.detail ? { kind: 'builtin', name, detail: options.detail } : { kind: 'builtin', name };
    return this.jobs.run(() => this.loader.switchModel(ref, 'Switch model'));
  }

  /** Imports a file (one undo step). Errors name the file; the current model and edits stay untouched. */
  importFile(name: string, bytes: ArrayBuffer): Promise<void> {
    return this.jobs.run(async () => {
      await this.loader.switchModel({ kind: 'file', name, bytes }, 'Import model');
      const ref = this.model?.ref;
      if (ref?.kind === 'file' && ref.bytes === bytes) {
        this.importedModels.add(name, bytes);
        this.committed();
      }
    });
  }

  /** Shows a model-list entry (a built-in or a kept import) as one undo step; nothing when it is on screen. */
  pickModel(entry: string): void {
    const ref = this.model?.ref;
    if (ref && ref.name === entry) return;
    const file = this.importedModels.get(entry);
    if (file) void this.jobs.run(() => this.loader.switchModel({ kind: 'file', name: file.name, bytes: file.bytes }, 'Switch model'));
    else void this.setModel(entry);
  }

  /** Takes an imported file off the model list; if it is on screen, the default model replaces it (undoable). */
  removeImportedModel(entry: string): void {
    if (!this.importedModels.remove(entry)) return;
    if (this.model?.ref.kind === 'file' && this.model.ref.name === entry) {
      void this.jobs.run(() => this.loader.switchModel(DEFAULT_MODEL, 'Remove model'));
    }
    this.overlays.message.show(`Removed ${entry} from the model list`);
    this.committed();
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
    this.placeGrid();
    if (moveCamera) this.onCommit(); // the camera is autosaved
    this.gizmo.controls.setSize(0.9);
  }

  /** The floor grid under the model's lowest point (a lattice over part of a model must not cut it). */
  private placeGrid(): void {
    const p = this.model?.deformer.deformedPositionsInRoot();
    if (p && p.length >= 3) this.viewport.placeGrid(gridUnder(p));
  }

  // ---------------------------------------------------------------- the panel's host

  state(): PanelState {
    const ref = this.model?.ref;
    return {
      model: ref && this.model ? { entry: ref.name, imported: ref.kind === 'file', subdivision: this.model.subdivision } : null,
      importedModels: this.importedModels.names,
      lattice: this.bound.latticeOrNull,
      selectionCentroid: this.bound.latticeOrNull ? centroid(this.lattice, this.selection.toArray()) : null,
      fit: this.fit, restEdit: this.restEdit, boxMode: this.boxMode, view: this.view,
      backend: this.backend.name === 'gpu' ? 'gpu' : 'cpu',
    };
  }

  toggleHelp(): void { this.overlays.help.toggle(); }
  setCounts(counts: Vec3): void { this.structure.setCounts(counts); }
  setBasis(axis: Axis | 'all', basis: BasisKind): void { this.structure.setBasis(axis, basis); }
  setOutside(outside: OutsideMode): void { this.structure.setOutside(outside); }

  /** Local control a user can see: B-spline on every axis and at least 6 points per axis (4 B-spline points reach almost everywhere). */
  useLocalBasis(): void {
    this.structure.setBasis('all', 'bspline');
    const c = this.lattice.counts;
    if (c.some((n) => n < LOCAL_MIN_COUNT)) this.structure.setCounts(c.map((n) => Math.max(n, LOCAL_MIN_COUNT)) as Vec3);
  }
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
    this.overlays.message.show('Box select: drag a rectangle (Escape leaves)');
  }

  escape(): void {
    const help = this.overlays.help;
    if (this.surface.tool.cancel()) return;
    if (help.visible) help.hide();
    else if (this.boxMode) this.boxMode = false;
    else this.selectNone();
  }

  toggleSurfaceTool(): void { this.surface.toggle(); }
  pinHovered(): void { this.surface.tool.pinHovered(); }

  toggleMirror(): void {
    this.setView({ mirror: !this.view.mirror });
    this.overlays.message.show(`Mirror ${this.view.mirror ? 'on' : 'off'}`);
  }

  transformPanel(): TransformPanelHost {
    const t = this.transforms;
    return {
      settings: t.settings,
      radius: () => (this.bound.latticeOrNull ? effectiveRadius(t.settings, this.lattice.frame) : 1),
      settingsChanged: () => { this.placeGizmo(); this.viewport.requestRender(); this.onChange(); },
      isLocked: (axis) => t.isLocked(axis),
      setLock: (axis, on) => t.setLock(axis, on),
      hasSelection: () => this.selection.size > 0,
    };
  }

  startModal(kind: ModalKind): void { if (!this.restEdit && this.ready) this.transforms.startModal(kind); }
  toggleProportional(): void { this.transforms.toggleProportional(); }
  toggleLock(axis: Axis): void { this.transforms.setLock(axis); }
  viewFrom(view: ViewName): void { this.transforms.viewFrom(view); }
  toggleOrthographic(): void { this.transforms.toggleOrthographic(); }
  frameSelected(): void { this.transforms.frameSelected(); }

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
    const local = this.transforms.settings.orientation === 'local';
    this.gizmo.setSpace(local ? 'local' : 'world');
    const pivot = this.restEdit || all.length === 0 ? centroid(lattice, all) : this.transforms.pivot()?.point ?? null;
    this.gizmo.place(pivot, local ? latticeQuaternion(lattice) : undefined);
  }

  dispose(): void {
    this.keyboard.dispose();
    this.surface.dispose();
    this.transforms.dispose();
    this.animation.dispose();
    this.picking.dispose();
    this.gizmo.dispose();
    this.latticeHelper.dispose();
    this.evalHelper.dispose();
    this.influence.dispose();
    this.overlays.dispose();
    this.bound.dispose();
    this.viewStyle.dispose();
    this.viewport.dispose();
  }
}
