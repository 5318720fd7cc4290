import type { Lattice } from '../core/index.js';
import type { DeformBackend } from '../three/DeformBackend.js';
import { AnimationRoom } from './animation/animationRoom.js';
import { DEFAULT_FIT, type EditorDocument, type FitSettings } from './document/document.js';
import type { DocumentHistory } from './document/documentHistory.js';
import { ImportedModels } from './document/importedModels.js';
import { createEditorEvents } from './events/editorEvents.js';
import { FileActions } from './files/fileActions.js';
import { JobQueue } from './jobs/jobQueue.js';
import { editorShortcuts } from './keyboard/editorShortcuts.js';
import { KeyboardShortcuts } from './keyboard/keyboard.js';
import type { SceneModel } from './model/sceneModel.js';
import type { InfluenceOverlay } from './overlays/influence.js';
import { LatticeOverlays } from './overlays/latticeOverlays.js';
import { Overlays } from './overlays/overlays.js';
import { createPaintRoom } from './paintWiring.js';
import { showSizes } from './overlays/showSizes.js';
import { PointEditor } from './pointEdit/pointEditor.js';
import type { BackendRequest } from './scene/backendChoice.js';
import { BackendSwitch } from './scene/backendSwitch.js';
import { BoundModel } from './scene/boundModel.js';
import { captureDocument } from './session/captureDocument.js';
import { createDocumentRooms } from './session/documentRooms.js';
import type { SceneLoader } from './session/sceneLoader.js';
import type { Session } from './session/session.js';
import type { StructureEdits } from './session/structureEdits.js';
import type { LatticeStackEdits } from './session/latticeStackEdits.js';
import { Selection } from './shared/selection.js';
import type { SelectionGizmo } from './tools/gizmo/gizmo.js';
import { coupleGizmo } from './tools/gizmo/gizmoEdits.js';
import { GizmoRoom } from './tools/gizmo/gizmoRoom.js';
import { Picking } from './tools/pointer/picking.js';
import type { PaintRoom } from './tools/paint/paintRoom.js';
import { SurfaceRoom } from './tools/surface/surfaceToolRoom.js';
import { TransformTools } from './tools/transform/transformTools.js';
import { volumeText } from './volume/volumeReadout.js';
import { Framing } from './viewport/framing.js';
import { Viewport } from './viewport/viewport.js';
import type { ViewSettings } from './viewStyle/viewSettings.js';
import { ViewStyle } from './viewStyle/viewStyle.js';
import { ViewSwitch } from './viewStyle/viewSwitch.js';

export interface EditorElements {
  container: HTMLElement;
  message: HTMLElement;
  stats: HTMLElement;
}

/**
 * The composition root: makes the rooms, hands each the event hub and a narrow host of capabilities
 * (what it may read or do), and owns the live state they share: the model, the lattice, the selection.
 * Rooms announce on the hub (`events`: changed, committed, status, latticeMoved, deformed, ...) and
 * listen to it, so nothing here depends on construction order. Every edit goes: mutate the live lattice
 * -> `latticeMoved` (the bound model tells the deformer) -> commit a document snapshot (one history step
 * per action). The panel's host is built from the rooms (panelHost.ts); main.ts and the test hook read them.
 */
export class Editor {
  readonly events = createEditorEvents();
  readonly viewport: Viewport;
  readonly overlays: Overlays;
  /** The lattice, the evaluation points and the influence dots, drawn over the model. */
  readonly helpers: LatticeOverlays;
  readonly selection = new Selection();
  /** Imported files the model list offers until removed (autosaved). */
  readonly importedModels = new ImportedModels();
  /** The model in the scene and the lattice it is bound to. */
  readonly bound: BoundModel;
  readonly backends: BackendSwitch;
  readonly viewStyle: ViewSwitch;
  readonly framing: Framing;
  readonly docs: DocumentHistory;
  readonly structure: StructureEdits;
  readonly stacks: LatticeStackEdits; // several lattices, the objects' modifier stacks
  /** Start-up, restore, New, the model list, subdivision, the autosave's extras. */
  readonly session: Session;
  readonly points: PointEditor;
  readonly files: FileActions;
  /** The timeline: the animation, its playhead, the strip under the view, onion skin, animation files. */
  readonly animation: AnimationRoom;
  /** The selection gizmo and "Edit rest lattice". */
  readonly gizmos: GizmoRoom;
  readonly picking: Picking;
  /** The surface tool (D), pins, the volume readout and preserve volume. */
  readonly surface: SurfaceRoom;
  readonly paint: PaintRoom; // weight painting: the brush, the heat map, the weights' undo steps
  /** Modal G/R/S, proportional editing, pivot, 3D cursor, locks, numpad views, axis widget. */
  readonly transforms: TransformTools;
  fit: FitSettings = { ...DEFAULT_FIT };
  ready = false;

  private readonly jobs = new JobQueue();
  private readonly loader: SceneLoader;
  private readonly keyboard: KeyboardShortcuts;

  constructor(elements: EditorElements, backend: DeformBackend | BackendRequest = 'auto') {
    const events = this.events;
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const editor = this;
    this.overlays = new Overlays({ message: elements.message, stats: elements.stats, helpParent: document.body }, events);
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
    events.on('renderRequested', () => this.viewport.requestRender());
    events.on('committed', () => events.emit('changed'));
    const { scene, camera, canvas } = this.viewport;
    const run = <T>(job: () => Promise<T> | T): Promise<T> => this.jobs.run(job);
    const working = <T>(text: string, job: () => Promise<T> | T): Promise<T> => this.overlays.working(text, job);
    const lattice = () => this.bound.latticeOrNull, model = () => this.model;
    this.bound = new BoundModel(scene, events);
    this.backends = new BackendSwitch({ renderer: this.viewport.renderer, bound: this.bound, stats, run, working }, events, backend);
    this.helpers = new LatticeOverlays(scene, {
      model, evalPoints: () => this.view.evalPoints, hover: () => this.picking.hover, editing: () => this.points.active, others: () => this.bound.lattices.others(),
    }, stats, events);
    const { lattice: latticeHelper, evalPoints } = this.helpers;
    const style = new ViewStyle({ lattice: latticeHelper, evalPoints });
    this.viewStyle = new ViewSwitch(style, { model, lattice, deformAll: () => this.bound.deformAll() }, events);
    this.framing = new Framing(this.viewport, { lattice, modelBounds: () => this.model?.deformer.deformedBoundsInRoot() ?? null }, events);
    const rooms = createDocumentRooms({
      bound: this.bound, get backend() { return editor.backend; }, jobs: this.jobs, importedModels: this.importedModels,
      viewport: this.viewport, selection: this.selection, get timeline() { return editor.animation.timeline; },
      fit: () => this.fit, setFit: (f) => { this.fit = f; }, view: () => this.view,
      capture: () => captureDocument({
        model: this.model, lattice: () => this.lattice, fit: this.fit, shown: this.docs.doc, timeline: this.animation.timeline,
        pins: this.surface.pins, locksText: () => this.transforms.locksText(), weights: this.paint.snapshot(), lattices: this.bound.lattices,
      }),
      busy: () => this.points.active || this.gizmo.dragging || this.surface.tool.dragging || this.transforms.modal.active || this.paint.stroking,
      adoptExtras: (d) => { this.surface.showPins(d.pins); this.transforms.adoptLocks(d.locks); this.paint.adopt(d.weights); this.bound.adoptLattices(d); },
      resetForNew: () => {
        if (this.gizmos.rest.active) this.gizmos.rest.setActive(false);
        this.viewStyle.apply(); this.surface.showPins([]); this.animation.timeline.clear();
      },
      started: () => {
        this.viewport.renderNow(); performance.mark('lw:first-frame'); // the first frame: bench:start reads the mark
        this.transforms.rendered(); // the axis widget follows the first frame too
        this.viewport.start();
        this.ready = true; events.emit('changed');
      },
      working, progress: (t) => stats.setWorking(t), frame: (moveCamera) => this.framing.frame(moveCamera),
    }, events);
    events.on('sizesChanged', () => showSizes(stats, this.model, this.bound.latticeOrNull));
    ({ docs: this.docs, loader: this.loader, structure: this.structure, session: this.session, stacks: this.stacks } = rooms);
    const commit = (label: string) => this.docs.commit(label);
    this.points = new PointEditor({
      lattice: () => this.lattice, mirrorAxis: () => this.viewStyle.mirrorAxis, locks: () => this.transforms.locks,
      moved: (indices) => { events.emit('latticeMoved', indices); this.surface.pointEditStep(indices); events.emit('renderRequested'); },
      finish: (label, changed) => {
        this.surface.pointEditDone();
        if (changed) events.emit('pointsEdited'); // on a key: that key; between keys: auto-key or "not keyed"
        const ms = this.bound.deformPending();
        commit(label);
        return ms;
      },
    });
    const withOwnLooks = <T>(work: () => Promise<T>): Promise<T> => this.viewStyle.withOwnLooks(work);
    this.files = new FileActions({ model, lattice: () => this.lattice, withOwnLooks, ownLook: (m) => ({ ...style.ownLook(m) }), selectedObjects: () => this.session.objects.selected }, events);
    this.animation = new AnimationRoom({
      scene, model, lattice, commit, run, withOwnLooks,
      installLattice: (l) => this.loader.installLattice(l, true), lattices: this.bound,
      ready: () => this.ready && !!this.model, busy: () => this.points.active || this.gizmo.dragging,
    }, events);
    // Order matters: the gizmo's, the pointer tool's and the surface tool's pointerdown run before
    // OrbitControls' so they can switch orbiting off for presses they own.
    this.gizmos = new GizmoRoom({
      camera, canvas, scene, points: this.points, selection: () => this.selection.toArray(), latticeOrNull: lattice,
      transforms: () => this.transforms, helpers: () => [latticeHelper, evalPoints], lattice: () => this.lattice,
      replace: rooms.replace, refused: () => { this.bound.deformPending(); },
      leavePoints: () => { this.picking.setHover(-1); this.selection.clear(); },
      showGhost: (on) => { latticeHelper.showGhost = on || this.view.restGhost; },
    }, events);
    this.picking = new Picking({
      viewport: this.viewport, selection: this.selection, gizmo: this.gizmo, points: this.points,
      latticeHelper: { setHighlight: (sel, hover) => this.helpers.setHighlight(lattice(), sel, hover ?? -1) },
      lattice: () => this.lattice,
      dragWeights: (sel) => this.transforms.dragWeights(sel),
      clearPrompt: (prefix) => { if (this.overlays.message.element.textContent?.startsWith(prefix)) this.overlays.message.clear(); },
      pickingEnabled: () => !this.gizmos.rest.active && this.ready && !this.surface.surfaceMode && !this.paint.paintMode,
    }, events);
    this.surface = new SurfaceRoom({
      scene, canvas, camera, model, lattice,
      get controls() { return editor.viewport.controls; },
      ready: () => this.ready && !this.gizmos.rest.active,
      gizmoWantsPointer: () => this.gizmo.dragging || this.gizmo.hovering,
      editing: () => this.points.active || this.gizmo.dragging || this.surface.tool.dragging,
      flush: () => { this.bound.deformPending(); },
      commit: (label) => { this.bound.deformPending(); commit(label); },
      showVolume: (n) => { stats.volume = volumeText(n); stats.render(); },
    }, events);
    this.paint = createPaintRoom(this); // before the orbit controls and the shortcuts: the brush owns its presses and F
    const orbit = this.viewport.addOrbitControls();
    orbit.addEventListener('end', () => events.emit('settingsChanged')); // the camera is autosaved too
    // before the shortcuts: a running modal transform owns the keys
    this.transforms = new TransformTools({
      viewport: this.viewport, points: this.points, lattice, selection: () => this.selection.toArray(),
      screenPoints: () => this.picking.screenPoints(), surface: () => this.model?.root ?? null,
      busy: () => this.points.active || this.gizmo.dragging,
      showLocks: (locks) => { latticeHelper.setLocks(locks); this.viewport.requestRender(); },
      commit, gizmoVisible: (on) => { this.gizmo.controls.getHelper().visible = on; },
    }, events, canvas.parentElement ?? document.body);
    coupleGizmo(this.gizmo, this.viewport, orbit);
    this.selection.onChange(() => events.emit('selectionChanged', this.selection.toArray()));
    events.on('selectionChanged', (sel) => {
      latticeHelper.setHighlight(sel, this.picking.hover);
      events.emit('renderRequested');
      events.emit('changed');
    });
    this.keyboard = new KeyboardShortcuts(window, editorShortcuts({
      undo: () => void this.undo(), redo: () => void this.redo(), toggleHelp: () => this.overlays.help.toggle(),
      selectAll: () => this.picking.selectAll(), selectNone: () => this.picking.selectNone(),
      setGizmoMode: (mode) => this.gizmos.setMode(mode), frame: () => this.framing.frame(),
      get boxMode() { return editor.picking.boxMode; }, set boxMode(on: boolean) { editor.picking.boxMode = on; },
      mirror: () => this.view.mirror, setMirror: (on) => this.viewStyle.set({ mirror: on }),
      canStartModal: () => !this.gizmos.rest.active && this.ready,
      help: this.overlays.help, message: this.overlays.message,
      surface: this.surface, transforms: this.transforms, animation: this.animation,
    }));
  }

  /** The model's deformation backend (GPU by default where the renderer can run it). */
  get backend(): DeformBackend { return this.backends.backend; }
  get model(): SceneModel | null { return this.bound.model; }
  /** The live lattice (throws before the first model is in). */
  get lattice(): Lattice { return this.bound.lattice; }
  get view(): ViewSettings { return this.viewStyle.settings; }
  get doc(): EditorDocument | null { return this.docs.doc; }
  get gizmo(): SelectionGizmo { return this.gizmos.gizmo; }
  get influence(): InfluenceOverlay { return this.helpers.influence; }
  get boxMode(): boolean { return this.picking.boxMode; }

  undo(): Promise<void> { return this.jobs.run(() => this.docs.step('undo')); }
  redo(): Promise<void> { return this.jobs.run(() => this.docs.step('redo')); }

  dispose(): void {
    this.keyboard.dispose();
    this.surface.dispose(); this.paint.dispose();
    this.transforms.dispose(); this.animation.dispose();
    this.picking.dispose(); this.gizmos.dispose();
    this.helpers.dispose();
    this.overlays.dispose();
    this.bound.dispose();
    this.viewStyle.dispose();
    this.viewport.dispose();
  }
}
