import { type BasisKind, type Lattice, type OutsideMode, type Vec3 } from '../core/index.js';
import type { DeformBackend } from '../three/DeformBackend.js';
import { EvaluationPointsHelper } from '../three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../three/LatticeHelper.js';
import { AnimationRoom } from './animation/animationRoom.js';
import type { ExportFormat } from './export/exportModel.js';
import type { SavedExtras } from './autosave/autosave.js';
import type { ToolSettings } from './tools/toolSettings.js';
import { DEFAULT_FIT, type EditorDocument, type FitSettings } from './document/document.js';
import type { DocumentHistory } from './document/documentHistory.js';
import { ImportedModels } from './document/importedModels.js';
import { useLocalBasis } from './session/localBasis.js';
import type { SceneLoader } from './session/sceneLoader.js';
import type { Session, RestoredSession } from './session/session.js';
import { createDocumentRooms } from './session/documentRooms.js';
import { captureDocument } from './session/captureDocument.js';
import type { StructureEdits } from './session/structureEdits.js';
import { FileActions } from './files/fileActions.js';
import { JobQueue } from './jobs/jobQueue.js';
import { editorShortcuts } from './keyboard/editorShortcuts.js';
import { KeyboardShortcuts } from './keyboard/keyboard.js';
import { centroid, type Axis } from './shared/latticeEdits.js';
import type { SceneModel } from './model/sceneModel.js';
import { InfluenceOverlay } from './overlays/influence.js';
import { Overlays } from './overlays/overlays.js';
import { showSizes } from './overlays/showSizes.js';
import { PointEditor } from './pointEdit/pointEditor.js';
import { TransformTools } from './tools/transform/transformTools.js';
import { transformPanelHost } from './tools/transform/transformPanelHost.js';
import { placeGizmo } from './tools/gizmo/placeGizmo.js';
import type { TransformPanelHost } from './tools/transform/transformPanel.js';
import type { BackendName, BackendRequest } from './scene/backendChoice.js';
import { BackendSwitch } from './scene/backendSwitch.js';
import { BoundModel } from './scene/boundModel.js';
import { Selection, rowsOrPlanesThrough } from './shared/selection.js';
import { SelectionGizmo, type GizmoMode } from './tools/gizmo/gizmo.js';
import { coupleGizmo, gizmoEdits } from './tools/gizmo/gizmoEdits.js';
import { Picking } from './tools/pointer/picking.js';
import { RestLatticeEdit } from './tools/gizmo/restLatticeEdit.js';
import { SurfaceRoom } from './tools/surface/surfaceToolRoom.js';
import { volumeText } from './volume/volumeReadout.js';
import type { PanelHost, PanelState } from './ui/panel.js';
import { gridUnder, Viewport } from './viewport/viewport.js';
import type { ViewSettings } from './viewStyle/viewSettings.js';
import { ViewStyle } from './viewStyle/viewStyle.js';

export interface EditorElements {
  container: HTMLElement;
  message: HTMLElement;
  stats: HTMLElement;
}

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;

/**
 * The composition root: makes the rooms (viewport, overlays, document history, point editing, structure
 * edits, view style, files, keyboard, tools), hands each the narrow interface it needs, and owns the live
 * state they share: the model, the lattice, the selection. Every edit goes: mutate the live lattice ->
 * tell the deformer which points moved -> commit a document snapshot (one history step per action).
 * It is also the panel's host (PanelHost) and what the test hook reads; the keyboard gets a ShortcutTarget
 * from editorShortcuts(). Room wiring that is more than a line lives beside its room (createDocumentRooms,
 * BackendSwitch, gizmoEdits, ...), each handed a narrow host, never the Editor.
 */
export class Editor implements PanelHost {
  /** The model's deformation backend (GPU by default where the renderer can run it; `setBackend`). */
  get backend(): DeformBackend { return this.backends.backend; }
  private readonly backends: BackendSwitch;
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
  /** Start-up, restore, New, the model list, subdivision, the autosave's extras. */
  private readonly session: Session;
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
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const editor = this;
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
    this.backends = new BackendSwitch({
      renderer: this.viewport.renderer, get bound() { return editor.bound; }, stats,
      run: (job) => this.jobs.run(job), working: (text, job) => this.overlays.working(text, job),
      status: (t) => this.overlays.message.show(t), error: (t) => this.overlays.message.error(t), changed: () => this.onChange(),
    }, backend);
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
    const rooms = createDocumentRooms({
      bound: this.bound, get backend() { return editor.backend; }, jobs: this.jobs, importedModels: this.importedModels,
      viewport: this.viewport, selection: this.selection, get timeline() { return editor.animation.timeline; },
      fit: () => this.fit, setFit: (f) => { this.fit = f; }, view: () => this.view,
      capture: () => captureDocument({
        model: this.model, lattice: () => this.lattice, fit: this.fit, shown: this.docs.doc, timeline: this.animation.timeline,
        pins: this.surface.pins, locksText: () => this.transforms.locksText(),
      }),
      busy: () => this.points.active || this.gizmo.dragging || this.surface.tool.dragging || this.transforms.modal.active,
      adoptExtras: (d) => { this.surface.showPins(d.pins); this.transforms.adoptLocks(d.locks); },
      resetForNew: () => {
        if (this.restEdit) this.setRestEdit(false);
        this.applyView();
        this.surface.showPins([]);
        this.animation.timeline.clear();
      },
      started: () => {
        this.viewport.renderNow();
        this.transforms.rendered(); // the axis widget follows the first frame too
        this.viewport.start();
        this.ready = true;
        this.onChange();
      },
      working: (text, job) => this.overlays.working(text, job),
      progress: (t) => stats.setWorking(t),
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
      frame: (moveCamera) => this.frame(moveCamera),
      sizesChanged: () => showSizes(stats, this.model, this.bound.latticeOrNull),
      committed: () => this.committed(),
      changed: () => this.onChange(),
    });
    ({ docs: this.docs, loader: this.loader, structure: this.structure, session: this.session } = rooms);
    const replace = rooms.replace;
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
    this.restLattice = new RestLatticeEdit({
      helpers: () => [this.latticeHelper, this.evalHelper],
      lattice: () => this.lattice,
      replace,
      refused: (m) => { this.overlays.message.error(m); this.bound.deformPending(); },
      requestRender: () => this.viewport.requestRender(),
    });
    this.files = new FileActions({
      model: () => this.model,
      lattice: () => this.lattice,
      withOwnLooks: (work) => this.withOwnLooks(work),
      ownLook: (m) => ({ ...this.viewStyle.ownLook(m) }),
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
      withOwnLooks: (work) => this.withOwnLooks(work),
      requestRender: () => this.viewport.requestRender(),
      ready: () => this.ready && !!this.model,
      busy: () => this.points.active || this.gizmo.dragging,
      status: (t) => this.overlays.message.show(t),
      error: (t) => this.overlays.message.error(t),
    });

    // Order matters: the gizmo's and the pointer tool's pointerdown run before OrbitControls' so they can
    // switch orbiting off for presses they own.
    this.gizmo = new SelectionGizmo(camera, canvas, scene, gizmoEdits({
      restEdit: () => this.restEdit, selection: () => this.selection.toArray(), mode: () => this.gizmo.mode,
      points: this.points, restLattice: this.restLattice, transforms: () => this.transforms,
    }));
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
      settingsChanged: () => this.onCommit(), // the tool settings are autosaved
    }, canvas.parentElement ?? document.body);
    coupleGizmo(this.gizmo, this.viewport, orbit);
    this.selection.onChange(() => {
      this.latticeHelper.setHighlight(this.selection.toArray(), this.picking.hover);
      this.placeGizmo();
      this.viewport.requestRender();
      this.onChange();
    });
    this.keyboard = new KeyboardShortcuts(window, editorShortcuts({
      undo: () => void this.undo(), redo: () => void this.redo(), toggleHelp: () => this.toggleHelp(),
      selectAll: () => this.selectAll(), selectNone: () => this.selectNone(),
      setGizmoMode: (mode) => this.setGizmoMode(mode), frame: () => this.frame(),
      get boxMode() { return editor.boxMode; }, set boxMode(on: boolean) { editor.boxMode = on; },
      mirror: () => this.view.mirror, setMirror: (on) => this.setView({ mirror: on }),
      canStartModal: () => !this.restEdit && this.ready,
      help: this.overlays.help, message: this.overlays.message,
      surface: this.surface, transforms: this.transforms, animation: this.animation,
    }));
  }

  get model(): SceneModel | null { return this.bound.model; }
  /** The live lattice (throws before the first model is in). */
  get lattice(): Lattice { return this.bound.lattice; }
  get view(): ViewSettings { return this.viewStyle.settings; }
  get doc(): EditorDocument | null { return this.docs.doc; }
  get mirrorAxis(): Axis | null { return this.view.mirror ? AXIS_INDEX[this.view.mirrorAxis] : null; }

  // ---------------------------------------------------------------- document

  undo(): Promise<void> { return this.jobs.run(() => this.docs.step('undo')); }
  redo(): Promise<void> { return this.jobs.run(() => this.docs.step('redo')); }

  private committed(): void {
    this.surface.keepVolume();
    this.onCommit();
    this.onChange();
  }

  // ---------------------------------------------------------------- models (one job at a time)

  init(restored?: RestoredSession): Promise<void> { return this.session.init(restored); }
  newDocument(): Promise<void> { return this.session.newDocument(); }
  hasEdits(): boolean { return this.session.hasEdits(); }
  persisted(): SavedExtras { return this.session.persisted(); }
  setModel(name: string, options: { detail?: number } = {}): Promise<void> { return this.session.setModel(name, options); }
  importFile(name: string, bytes: ArrayBuffer): Promise<void> { return this.session.importFile(name, bytes); }
  pickModel(entry: string): void { this.session.pickModel(entry); }
  removeImportedModel(entry: string): void { this.session.removeImportedModel(entry); }
  setSubdivision(level: number): Promise<void> { return this.session.setSubdivision(level); }

  // ---------------------------------------------------------------- view

  /** Runs `work` (an export) with each material's own look, then puts the view style back. */
  private async withOwnLooks<T>(work: () => Promise<T>): Promise<T> {
    if (this.model) this.viewStyle.restoreOwnLooks(this.model);
    try { return await work(); } finally { this.applyView(); }
  }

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
    const bounds = this.model?.deformer.deformedBoundsInRoot();
    if (bounds && bounds[0]! <= bounds[3]!) this.viewport.placeGrid(gridUnder(bounds));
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

  useLocalBasis(): void { useLocalBasis(this.structure, () => this.lattice.counts); }
  resetLattice(): void { this.structure.reset(); }
  refit(fit: Partial<FitSettings> = {}): void { this.structure.refit(fit); }
  loadLatticeText(fileName: string, text: string): void { this.structure.loadText(fileName, text); }
  exportAs(format: ExportFormat): Promise<void> { return this.files.exportAs(format); }
  saveLattice(): void { this.files.saveLattice(); }
  setBoxMode(on: boolean): void { this.boxMode = on; }

  /** Moves the model to the CPU or GPU deformation backend (not undoable: the shape is the same). */
  setBackend(name: BackendName): Promise<void> { return this.backends.switchTo(name); }

  transformPanel(): TransformPanelHost {
    return transformPanelHost(this.transforms, () => this.bound.latticeOrNull, () => this.selection.size > 0,
      () => { this.placeGizmo(); this.viewport.requestRender(); this.onChange(); this.onCommit(); });
  }

  /** The tool settings the autosave keeps (transform settings, 3D cursor, gizmo mode). */
  toolSettings(): ToolSettings {
    return { transform: this.transforms.settings, cursor: this.transforms.cursor.position, gizmoMode: this.gizmo.mode };
  }

  /** Restored tool settings (a reload): the panel and the toolbar show them on the next refresh. */
  adoptToolSettings(tools: ToolSettings): void {
    this.gizmo.setMode(tools.gizmoMode);
    this.transforms.adoptSettings(tools.transform, tools.cursor);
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
    this.onCommit(); // a tool setting: autosaved, not an undo step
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
    if (lattice) placeGizmo(this.gizmo, lattice, this.selection.toArray(), this.restEdit, this.transforms);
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
