import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import {
  fitLattice, parseLattice, stringifyLattice,
  type BasisKind, type Lattice, type OutsideMode, type Vec3,
} from '../core/index.js';
import { CpuDeformBackend, type DeformBackend } from '../three/DeformBackend.js';
import { EvaluationPointsHelper } from '../three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../three/LatticeHelper.js';
import { latticeStructureKey } from '../three/latticeKey.js';
import { exportModel, type ExportFormat } from './assets/exportModel.js';
import {
  centroid, changeBasis, changeOutside, changeResolution, copyPoints, gatherPoints,
  resetLattice, transformPoints, transformWholeLattice, type Axis,
} from './commands.js';
import {
  DEFAULT_COUNTS, DEFAULT_FIT, DEFAULT_MODEL, documentDiff, modelLabel, sameModel,
  type EditorDocument, type FitSettings, type ModelRef,
} from './document.js';
import { History } from './history.js';
import { showSubdivisionProgress } from './assets/subdivision/progressPanel.js';
import { SubdivisionCancelled, subdivideSourcesInWorker } from './assets/subdivision/subdivideInWorker.js';
import {
  applySubdivision, createSceneModel, disposeSceneModel, loadModelContent, type SceneModel,
} from './model.js';
import { Selection, planeIndices, rowIndices } from './selection.js';
import { SelectionGizmo, type GizmoMode } from './tools/gizmo.js';
import { PointerTool } from './tools/pointerTool.js';
import { projectPoints } from './tools/project.js';
import { HelpOverlay } from './ui/help.js';
import { MessageLine } from './ui/message.js';
import { StatsOverlay } from './ui/stats.js';

export interface ViewSettings {
  wireframe: boolean;
  /** Model opacity; below 1 the model is see-through (x-ray) so points inside stay visible. */
  opacity: number;
  volumeColors: boolean;
  evalPoints: boolean;
  evalSpans: number;
  restGhost: boolean;
  latticeLines: boolean;
  pointSize: number;
  mirror: boolean;
  mirrorAxis: 'x' | 'y' | 'z';
}

export const DEFAULT_VIEW: ViewSettings = {
  wireframe: false, opacity: 1, volumeColors: false, evalPoints: false, evalSpans: 16,
  restGhost: false, latticeLines: true, pointSize: 11, mirror: false, mirrorAxis: 'x',
};

/** log2(det J) that maps to full blue/orange: 0.5 means full colour at ~0.71x / ~1.41x volume. */
export const VOLUME_COLOR_RANGE = 0.5;

/** Above this many vertices, rebinding shows "working" text and yields a frame first. */
export const BIG_MESH_VERTICES = 200_000;

/** Width of the right-hand panel the view is offset for (so the panel never covers the model). */
export const PANEL_WIDTH = 260;

export interface EditorElements {
  container: HTMLElement;
  message: HTMLElement;
  stats: HTMLElement;
}

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;

/** The material settings the view overrides, as the model brought them. */
interface MaterialLook { opacity: number; transparent: boolean; depthWrite: boolean; wireframe: boolean }

/** Control points per axis the editor offers (the core and the CLI allow 64). */
const EDITOR_MAX_COUNT = 16;

function nextFrame(): Promise<void> {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}

function errorText(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

function download(blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  a.style.display = 'none';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * The editor: composes the scene, the document (model ref + lattice + subdivision + fit), undo history,
 * selection, tools and overlays. Every edit goes: mutate the live lattice -> deform -> commit a document
 * snapshot (one history step per completed action).
 */
export class Editor {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  readonly controls: OrbitControls;
  readonly gizmo: SelectionGizmo;
  readonly pointer: PointerTool;
  readonly latticeHelper = new LatticeHelper();
  readonly evalHelper: EvaluationPointsHelper;
  readonly selection = new Selection();
  readonly history = new History<EditorDocument>();
  readonly message: MessageLine;
  readonly stats: StatsOverlay;
  readonly help: HelpOverlay;
  readonly backend: DeformBackend;
  readonly view: ViewSettings = { ...DEFAULT_VIEW };
  fit: FitSettings = { ...DEFAULT_FIT };

  model: SceneModel | null = null;
  lattice!: Lattice;
  doc: EditorDocument | null = null;
  ready = false;
  boxMode = false;
  /** "Edit rest lattice" (Set Volume): the gizmo moves the whole lattice, the model stays. */
  restEdit = false;

  /** Called after anything the panel shows may have changed. */
  onChange: () => void = () => {};
  /** Called after each committed document change (autosave hooks here). */
  onCommit: () => void = () => {};

  private readonly elements: EditorElements;
  private readonly volumeMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.6, metalness: 0, side: THREE.DoubleSide });
  /** Each model material's own look, recorded before the view first changes it. */
  private readonly materialLooks = new WeakMap<THREE.Material, MaterialLook>();
  private queue: Promise<unknown> = Promise.resolve();
  private dirty = true;
  private needsDeform = false;
  private hover = -1;
  private editIndices: number[] = [];
  private editStart: Float64Array = new Float64Array(0);
  private screenCache: Float32Array | null = null;
  private screenKey = '';
  private readonly disposers: (() => void)[] = [];
  private running = false;
  private pointerEditing = false;

  constructor(elements: EditorElements, backend: DeformBackend = new CpuDeformBackend()) {
    this.elements = elements;
    this.backend = backend;
    this.message = new MessageLine(elements.message);
    this.stats = new StatsOverlay(elements.stats);
    this.help = new HelpOverlay(document.body);
    this.evalHelper = new EvaluationPointsHelper(16, backend);
    this.evalHelper.visible = false;

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    const canvas = this.renderer.domElement;
    canvas.id = 'viewport';
    canvas.tabIndex = 0;
    elements.container.appendChild(canvas);

    this.scene.background = new THREE.Color(0x3a3f47);
    const hemi = new THREE.HemisphereLight(0xf2f5ff, 0x3b3530, 1.6);
    const key = new THREE.DirectionalLight(0xffffff, 2.2);
    key.position.set(3, 5, 4);
    const rim = new THREE.DirectionalLight(0xbfd4ff, 0.6);
    rim.position.set(-4, 2, -3);
    this.scene.add(hemi, key, rim);
    const grid = new THREE.GridHelper(10, 20, 0x555b66, 0x474c55);
    grid.name = 'grid';
    this.scene.add(grid);
    this.scene.add(this.latticeHelper, this.evalHelper);

    this.camera.position.set(3.5, 2.5, 4.5);

    // Order matters: the gizmo's and the pointer tool's pointerdown run before OrbitControls' so they can
    // switch orbiting off for presses they own.
    this.gizmo = new SelectionGizmo(this.camera, canvas, this.scene, {
      begin: () => this.gizmoBegin(),
      change: (m) => this.gizmoChange(m),
      end: () => this.gizmoEnd(),
    });
    this.pointer = new PointerTool(this.pointerHost());
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    this.gizmo.controls.addEventListener('change', () => this.requestRender());
    this.gizmo.controls.addEventListener('dragging-changed', (e) => {
      this.controls.enabled = !(e as unknown as { value: boolean }).value;
    });

    this.selection.onChange(() => {
      this.latticeHelper.setHighlight(this.selection.toArray(), this.hover);
      this.placeGizmo();
      this.requestRender();
      this.onChange();
    });

    const onResize = () => this.resize();
    window.addEventListener('resize', onResize);
    this.disposers.push(() => window.removeEventListener('resize', onResize));
    const onKey = (e: KeyboardEvent) => this.onKey(e);
    // capture phase: lil-gui stops keydown propagation inside the panel, and shortcuts should still work
    // after clicking a panel button (text fields are filtered out in onKey)
    window.addEventListener('keydown', onKey, true);
    this.disposers.push(() => window.removeEventListener('keydown', onKey, true));
    this.resize();
  }

  // ---------------------------------------------------------------- frame loop

  start(): void {
    if (this.running) return;
    this.running = true;
    const loop = (now: number) => {
      if (!this.running) return;
      if (this.needsDeform) this.deformNow();
      if (this.dirty) {
        this.dirty = false;
        const t0 = performance.now();
        this.renderer.render(this.scene, this.camera);
        this.stats.renderMs = performance.now() - t0;
        this.stats.frame(now);
      }
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  requestRender(): void {
    this.dirty = true;
    this.screenKey = '';
  }

  /** Renders synchronously (used before flagging ready). */
  renderNow(): void {
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
  }

  resize(): void {
    const w = Math.max(1, window.innerWidth);
    const h = Math.max(1, window.innerHeight);
    this.renderer.setSize(w, h);
    const offset = w > 2.2 * PANEL_WIDTH ? PANEL_WIDTH : 0;
    this.camera.aspect = (w + offset) / h;
    // render the left part of a wider virtual view: the model centres in the space left of the panel
    if (offset) this.camera.setViewOffset(w + offset, h, offset, 0, w, h);
    else this.camera.clearViewOffset();
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  // ---------------------------------------------------------------- serialized async work

  /** Runs async work one job at a time (model loads, undo across models). */
  run<T>(job: () => Promise<T>): Promise<T> {
    const p = this.queue.then(job, job);
    this.queue = p.catch(() => undefined);
    return p;
  }

  private async working<T>(text: string, job: () => Promise<T> | T): Promise<T> {
    this.stats.setWorking(text);
    this.message.show(text, 'working');
    await nextFrame(); // let the browser paint the feedback before blocking work
    try {
      return await job();
    } finally {
      this.stats.setWorking('');
      if (this.elements.message.classList.contains('working')) this.message.clear();
    }
  }

  // ---------------------------------------------------------------- document

  captureDocument(): EditorDocument {
    if (!this.model) throw new Error('no model');
    return {
      model: this.model.ref, lattice: stringifyLattice(this.lattice), subdivision: this.model.subdivision, fit: { ...this.fit },
    };
  }

  private static sameDocument(a: EditorDocument, b: EditorDocument): boolean {
    return a.lattice === b.lattice && a.subdivision === b.subdivision && sameModel(a.model, b.model)
      && a.fit.oriented === b.fit.oriented && a.fit.padding === b.fit.padding;
  }

  /** Records the current state as one undo step named `label`. */
  commit(label: string): void {
    const after = this.captureDocument();
    if (this.doc) this.history.record(label, this.doc, after, Editor.sameDocument);
    this.doc = after;
    this.onCommit();
    this.onChange();
  }

  undo(): Promise<void> {
    return this.run(async () => {
      if (this.editing) return;
      const step = this.history.undo();
      if (!step) return;
      try {
        await this.applyDocument(step.before);
        this.message.show(`Undo: ${step.label}`);
      } catch (error) {
        this.history.redo(); // put the step back: the scene still shows the old state
        this.message.error(`Undo failed: ${errorText(error)}`);
        this.onChange();
      }
    });
  }

  redo(): Promise<void> {
    return this.run(async () => {
      if (this.editing) return;
      const step = this.history.redo();
      if (!step) return;
      try {
        await this.applyDocument(step.after);
        this.message.show(`Redo: ${step.label}`);
      } catch (error) {
        this.history.undo(); // put the step back: the scene still shows the old state
        this.message.error(`Redo failed: ${errorText(error)}`);
        this.onChange();
      }
    });
  }

  /** Makes the scene show document `d` (rebuilding only what differs), without recording history. */
  async applyDocument(d: EditorDocument): Promise<void> {
    const diff = documentDiff(this.doc, d);
    this.fit = { ...d.fit };
    if (!this.model || !this.doc || !sameModel(this.model.ref, d.model)) {
      const prepared = await this.prepareModel(d.model, d.subdivision, d.lattice);
      this.installModel(prepared.model, prepared.lattice, true);
    } else if (diff.model) {
      await this.working('Subdividing…', () => {
        applySubdivision(this.model!, d.subdivision, this.backend);
        this.installLattice(parseLattice(d.lattice), true);
      });
    } else if (diff.lattice) {
      const next = parseLattice(d.lattice);
      if (latticeStructureKey(next) === latticeStructureKey(this.lattice)) {
        copyPoints(this.lattice, next);
        this.deformNow();
      } else {
        this.installLattice(next, false);
      }
    }
    this.doc = d;
    this.updateStats();
    this.onCommit();
    this.onChange();
  }

  private updateStats(): void {
    this.stats.vertices = this.model?.deformer.vertexCount ?? 0;
    this.stats.meshes = this.model?.deformer.meshCount ?? 0;
    this.stats.controlPoints = this.lattice?.count ?? 0;
    this.stats.render();
  }

  // ---------------------------------------------------------------- models

  /** Loads a model and its lattice without touching the current scene (so a failure leaves it as it was). */
  private async prepareModel(ref: ModelRef, subdivision: number, latticeText: string | null): Promise<{ model: SceneModel; lattice: Lattice }> {
    return this.working(`Loading ${ref.name}…`, async () => {
      const content = await loadModelContent(ref, (f) => this.stats.setWorking(`Loading ${ref.name}… ${Math.round(f * 100)}%`));
      if (subdivision > 0) {
        this.stats.setWorking('Subdividing…');
        await nextFrame();
      }
      const model = createSceneModel(ref, content, subdivision, this.backend);
      try {
        if (model.deformer.vertexCount === 0) throw new Error(`${ref.name}: the model has no vertices`);
        const lattice = latticeText !== null
          ? parseLattice(latticeText)
          : fitLattice(model.deformer.restPositionsInRoot(), {
            counts: [...DEFAULT_COUNTS], padding: this.fit.padding, oriented: this.fit.oriented,
          });
        this.stats.setWorking(`Binding ${model.deformer.vertexCount.toLocaleString('en-US')} vertices…`);
        await nextFrame();
        model.deformer.bind(lattice);
        return { model, lattice };
      } catch (error) {
        disposeSceneModel(model);
        throw error;
      }
    });
  }

  private installModel(model: SceneModel, lattice: Lattice, frame: boolean): void {
    const old = this.model;
    if (old) disposeSceneModel(old);
    this.model = model;
    this.scene.add(model.root);
    this.lattice = lattice;
    this.selection.clear();
    this.applyView();
    this.deformNow(true);
    this.updateStats();
    if (frame) this.frameLattice();
  }

  /** Switches the lattice for one of another structure: rebinds the model and redraws. */
  private installLattice(lattice: Lattice, full: boolean): void {
    const sameCounts = this.lattice && this.lattice.counts.every((c, a) => c === lattice.counts[a]);
    this.lattice = lattice;
    this.model?.deformer.bind(lattice);
    // indices name other points after a count change: drop the selection rather than jump around
    if (sameCounts) this.selection.clamp(lattice.count);
    else this.selection.clear();
    this.applyView();
    this.deformNow(true);
    if (full) this.frameLattice(false);
    this.updateStats();
  }

  /** Loads the default (or a restored) document at start-up. */
  async init(restored?: { doc: EditorDocument; view?: Partial<ViewSettings> }): Promise<void> {
    await this.run(async () => {
      if (restored) {
        try {
          Object.assign(this.view, restored.view ?? {});
          this.fit = { ...restored.doc.fit };
          const prepared = await this.prepareModel(restored.doc.model, restored.doc.subdivision, restored.doc.lattice);
          this.installModel(prepared.model, prepared.lattice, true);
          this.doc = this.captureDocument();
        } catch (error) {
          this.message.error(`Could not restore the saved session: ${errorText(error)}`);
        }
      }
      if (!this.model) {
        const prepared = await this.prepareModel(DEFAULT_MODEL, 0, null);
        this.installModel(prepared.model, prepared.lattice, true);
        this.doc = this.captureDocument();
      }
      this.renderNow();
      this.start();
      this.ready = true;
      this.onChange();
    });
  }

  /** Switches to a built-in model (one undo step); the new model gets a fitted 4x4x4 lattice. */
  setModel(name: string, options: { detail?: number } = {}): Promise<void> {
    const ref: ModelRef = options.detail ? { kind: 'builtin', name, detail: options.detail } : { kind: 'builtin', name };
    return this.switchModel(ref, 'Switch model');
  }

  /** Imports a file (one undo step). Errors name the file; the current model and edits stay untouched. */
  importFile(name: string, bytes: ArrayBuffer): Promise<void> {
    return this.switchModel({ kind: 'file', name, bytes }, 'Import model');
  }

  private switchModel(ref: ModelRef, label: string): Promise<void> {
    return this.run(async () => {
      try {
        const prepared = await this.prepareModel(ref, 0, null);
        this.installModel(prepared.model, prepared.lattice, true);
        this.commit(label);
        this.message.show(`${label}: ${ref.name} (${prepared.model.deformer.vertexCount.toLocaleString('en-US')} vertices)`);
      } catch (error) {
        this.message.error(errorText(error).startsWith(ref.name) ? errorText(error) : `${ref.name}: ${errorText(error)}`);
      }
    });
  }

  setSubdivision(level: number): Promise<void> {
    return this.run(async () => {
      const model = this.model;
      if (!model || model.subdivision === level) return;
      // the Loop subdivision runs in a worker with progress and Cancel; only installing it blocks (briefly)
      const progress = showSubdivisionProgress(level);
      try {
        const ready = await subdivideSourcesInWorker(model.sources, level, { onProgress: progress.update, signal: progress.signal });
        progress.close();
        await this.working(`Subdividing (level ${level})…`, () => {
          applySubdivision(model, level, this.backend, ready);
          model.deformer.bind(this.lattice);
          this.applyView();
          this.deformNow(true);
          this.updateStats();
        });
        this.commit('Subdivision');
      } catch (error) {
        if (error instanceof SubdivisionCancelled) this.message.show('Subdivision cancelled: the model is as it was');
        else this.message.error(`Subdivision failed: ${errorText(error)}`);
        this.onChange();
      } finally {
        progress.close();
      }
    });
  }

  // ---------------------------------------------------------------- deformation

  /** Brings the model and helpers up to date with the live lattice; returns the core ms. */
  deformNow(full = false): number {
    this.needsDeform = false;
    let ms = 0;
    if (this.model) {
      const r = this.model.deformer.deform(this.lattice, full);
      ms = r.coreMs;
      if (r.changed !== 0) {
        // a no-op sync (nothing moved) would show ~0 ms; keep the last real update
        this.stats.lastUpdateMs = r.coreMs;
        this.stats.render();
      }
    }
    this.latticeHelper.update(this.lattice);
    if (this.view.evalPoints) this.evalHelper.update(this.lattice);
    this.placeGizmo();
    this.requestRender();
    return ms;
  }

  // ---------------------------------------------------------------- view

  applyView(): void {
    const v = this.view;
    const model = this.model;
    if (model) {
      model.deformer.setVolumeColors(v.volumeColors, VOLUME_COLOR_RANGE);
      // the view's opacity and wireframe are applied on top of the material's own settings, which are
      // remembered the first time and put back for exports (see exportAs)
      const touch = (m: THREE.Material) => {
        const mat = m as THREE.MeshStandardMaterial;
        const own = this.ownLook(mat);
        if ('wireframe' in mat) mat.wireframe = own.wireframe || v.wireframe;
        const transparent = own.transparent || v.opacity < 1;
        if (mat.transparent !== transparent) mat.needsUpdate = true;
        mat.opacity = own.opacity * v.opacity;
        mat.transparent = transparent;
        mat.depthWrite = v.opacity < 1 ? false : own.depthWrite;
      };
      touch(this.volumeMaterial);
      for (const [mesh, original] of model.materials) {
        for (const m of Array.isArray(original) ? original : [original]) touch(m);
        mesh.material = v.volumeColors ? this.volumeMaterial : original;
      }
    }
    this.latticeHelper.showGhost = v.restGhost;
    this.latticeHelper.lines.visible = v.latticeLines;
    this.latticeHelper.pointSize = v.pointSize;
    if (this.evalHelper.spans[0] !== v.evalSpans) this.evalHelper.spans = v.evalSpans;
    this.evalHelper.visible = v.evalPoints;
    if (v.evalPoints && this.lattice) this.evalHelper.update(this.lattice);
    this.requestRender();
  }

  /** A material's own opacity/transparency/wireframe, as it came with the model. */
  private ownLook(mat: THREE.Material & { wireframe?: boolean }): MaterialLook {
    let look = this.materialLooks.get(mat);
    if (!look) {
      look = { opacity: mat.opacity, transparent: mat.transparent, depthWrite: mat.depthWrite, wireframe: mat.wireframe ?? false };
      this.materialLooks.set(mat, look);
    }
    return look;
  }

  /** Puts every model material back to its own look (for exports; applyView re-applies the view). */
  private restoreOwnLooks(): void {
    const model = this.model;
    if (!model) return;
    for (const [mesh, original] of model.materials) {
      for (const m of Array.isArray(original) ? original : [original]) {
        const mat = m as THREE.MeshStandardMaterial;
        const own = this.ownLook(mat);
        mat.opacity = own.opacity; mat.transparent = own.transparent; mat.depthWrite = own.depthWrite;
        if ('wireframe' in mat) mat.wireframe = own.wireframe;
      }
      mesh.material = original;
    }
  }

  /** Changes view settings (not undoable; autosaved). */
  setView(changes: Partial<ViewSettings>): void {
    const colorsBefore = this.view.volumeColors;
    Object.assign(this.view, changes);
    this.applyView();
    if (this.view.volumeColors !== colorsBefore && this.model) this.deformNow(true);
    this.onCommit();
    this.onChange();
  }

  frameLattice(moveCamera = true): void {
    if (!this.lattice) return;
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    for (let i = 0; i < this.lattice.count; i++) box.expandByPoint(v.fromArray(this.lattice.points, 3 * i));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-6);
    if (moveCamera) {
      const dist = r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.05;
      const dir = new THREE.Vector3(0.62, 0.45, 0.85).normalize();
      this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
      this.controls.target.copy(sphere.center);
    }
    this.camera.near = r / 100;
    this.camera.far = r * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    const grid = this.scene.getObjectByName('grid');
    if (grid) {
      grid.position.set(sphere.center.x, box.min.y, sphere.center.z);
      grid.scale.setScalar(r / 2);
    }
    this.gizmo.controls.setSize(0.9);
    this.requestRender();
  }

  // ---------------------------------------------------------------- selection & picking

  get mirrorAxis(): Axis | null {
    return this.view.mirror ? AXIS_INDEX[this.view.mirrorAxis] : null;
  }

  /** Control points projected into canvas CSS px (cached until the camera or lattice changes). */
  screenPoints(): Float32Array {
    const canvas = this.renderer.domElement;
    const w = canvas.clientWidth || window.innerWidth;
    const h = canvas.clientHeight || window.innerHeight;
    const key = `${this.lattice.version}|${w}|${h}|${this.camera.matrixWorld.elements.join(',')}|${this.camera.projectionMatrix.elements[0]}`;
    if (this.screenCache && key === this.screenKey) return this.screenCache;
    this.screenCache = projectPoints(this.lattice.points, this.camera, w, h, this.screenCache ?? undefined);
    this.screenKey = key;
    return this.screenCache;
  }

  private setHover(i: number): void {
    if (i === this.hover) return;
    this.hover = i;
    this.latticeHelper.setHighlight(this.selection.toArray(), i);
    this.renderer.domElement.style.cursor = i >= 0 ? 'pointer' : '';
    this.requestRender();
  }

  selectAll(): void {
    this.selection.set(Array.from({ length: this.lattice.count }, (_, i) => i));
  }

  selectNone(): void {
    this.selection.clear();
  }

  /** Extends the selection to the row (along `axis`) or plane (fixed `axis` coordinate) through each selected point. */
  selectRowOrPlane(kind: 'row' | 'plane', axis: Axis): void {
    const sel = this.selection.toArray();
    if (sel.length === 0) {
      this.message.show('Select a point first');
      return;
    }
    const out = new Set<number>();
    for (const i of sel) for (const j of (kind === 'row' ? rowIndices : planeIndices)(this.lattice.counts, i, axis)) out.add(j);
    this.selection.set(out);
  }

  private placeGizmo(): void {
    if (!this.lattice) return;
    if (this.restEdit) {
      const all = Array.from({ length: this.lattice.count }, (_, i) => i);
      this.gizmo.place(centroid(this.lattice, all));
    } else {
      this.gizmo.place(centroid(this.lattice, this.selection.toArray()));
    }
  }

  setGizmoMode(mode: GizmoMode): void {
    this.gizmo.setMode(mode);
    this.requestRender();
    this.onChange();
  }

  setRestEdit(on: boolean): void {
    this.restEdit = on;
    if (on) {
      this.setHover(-1);
      this.selection.clear();
    }
    this.placeGizmo();
    this.latticeHelper.showGhost = on || this.view.restGhost;
    this.message.show(on ? 'Editing the rest lattice: the gizmo moves the whole lattice, the model stays' : 'Back to editing points');
    this.requestRender();
    this.onChange();
  }

  // ---------------------------------------------------------------- point edits

  /** True between the start and end of a point drag (pointer or gizmo): undo waits for the release. */
  private get editing(): boolean {
    return this.pointerEditing || this.gizmo.dragging;
  }

  private beginPointEdit(): void {
    this.editIndices = this.selection.toArray();
    this.editStart = gatherPoints(this.lattice, this.editIndices);
  }

  private previewPointEdit(matrix: ArrayLike<number>): void {
    transformPoints(this.lattice, this.editIndices, this.editStart, matrix, this.mirrorAxis);
    this.needsDeform = true;
    this.requestRender();
  }

  private endPointEdit(label: string): void {
    this.deformNow();
    this.commit(label);
  }

  private gizmoBegin(): void {
    if (this.restEdit) return;
    this.beginPointEdit();
  }

  private gizmoChange(m: THREE.Matrix4): void {
    if (this.restEdit) {
      for (const o of [this.latticeHelper, this.evalHelper]) {
        o.matrixAutoUpdate = false;
        o.matrix.copy(m);
        o.matrixWorldNeedsUpdate = true;
      }
      this.requestRender();
      return;
    }
    this.previewPointEdit(m.elements);
  }

  private gizmoEnd(): void {
    if (this.restEdit) {
      const m = this.latticeHelper.matrix.clone();
      for (const o of [this.latticeHelper, this.evalHelper]) {
        o.matrix.identity();
        o.matrixAutoUpdate = true;
      }
      try {
        this.installLattice(transformWholeLattice(this.lattice, m.elements), false);
        this.commit('Edit rest lattice');
      } catch (error) {
        this.message.error(`Rest lattice edit refused: ${errorText(error)}`);
        this.deformNow();
      }
      return;
    }
    this.endPointEdit(`${this.gizmo.mode === 'translate' ? 'Move' : this.gizmo.mode === 'rotate' ? 'Rotate' : 'Scale'} points`);
  }

  /** Moves the given points by `delta` as one undo step (same path as a drag); returns the core ms. */
  moveControlPoints(indices: readonly number[], delta: Vec3, label = 'Move points'): number {
    this.editIndices = [...indices];
    this.editStart = gatherPoints(this.lattice, this.editIndices);
    const m = new THREE.Matrix4().makeTranslation(delta[0], delta[1], delta[2]);
    transformPoints(this.lattice, this.editIndices, this.editStart, m.elements, this.mirrorAxis);
    const ms = this.deformNow();
    this.commit(label);
    return ms;
  }

  /** Numeric entry: moves the selection so its centroid lands at `target`. */
  setSelectionCentroid(target: Vec3): void {
    const sel = this.selection.toArray();
    const c = centroid(this.lattice, sel);
    if (!c) return;
    const d: Vec3 = [target[0] - c[0], target[1] - c[1], target[2] - c[2]];
    if (d.every((x) => x === 0)) return;
    this.moveControlPoints(sel, d, 'Move selection (numeric)');
  }

  // ---------------------------------------------------------------- lattice structure edits

  /**
   * Replaces the lattice by `make()` (evaluated when the job runs, against the lattice of that moment),
   * rebinds and commits one undo step. Big meshes get "working" feedback and a painted frame first.
   */
  private replaceLattice(label: string, make: () => Lattice, after?: () => void): Promise<void> {
    return this.run(async () => {
      const vertices = this.model?.deformer.vertexCount ?? 0;
      const apply = () => {
        this.installLattice(make(), false);
        this.commit(label);
        after?.();
      };
      try {
        if (vertices > BIG_MESH_VERTICES) await this.working(`${label}: rebinding ${vertices.toLocaleString('en-US')} vertices…`, apply);
        else apply();
      } catch (error) {
        this.message.error(`${label} failed: ${errorText(error)}`);
        this.onChange();
      }
    });
  }

  setCounts(counts: Vec3): void {
    const c = this.lattice.counts;
    if (c[0] === counts[0] && c[1] === counts[1] && c[2] === counts[2]) return;
    void this.replaceLattice('Resolution', () => changeResolution(this.lattice, counts));
  }

  setBasis(axis: Axis | 'all', basis: BasisKind): void {
    void this.replaceLattice('Basis', () => changeBasis(this.lattice, basis, axis));
  }

  setOutside(outside: OutsideMode): void {
    if (this.lattice.outside === outside) return;
    void this.replaceLattice('Outside mode', () => changeOutside(this.lattice, outside));
  }

  resetLattice(): void {
    void this.replaceLattice('Reset lattice', () => resetLattice(this.lattice));
  }

  /** New rest lattice fitted to the (rest) model; keeps counts, bases and outside mode; deformation cleared. */
  refit(fit: Partial<FitSettings> = {}): void {
    if (!this.model) return;
    const model = this.model;
    this.fit = { ...this.fit, ...fit };
    void this.replaceLattice('Re-fit', () => fitLattice(model.deformer.restPositionsInRoot(), {
      counts: [...this.lattice.counts], basis: [...this.lattice.basis], outside: this.lattice.outside,
      padding: this.fit.padding, oriented: this.fit.oriented,
    }));
  }

  // ---------------------------------------------------------------- files

  async exportAs(format: ExportFormat): Promise<void> {
    const model = this.model;
    if (!model) return;
    try {
      this.restoreOwnLooks();
      const blob = await model.deformer.withOwnColors(() => exportModel(model.root, format));
      download(blob, `${modelLabel(model.ref)}-deformed.${format}`);
      this.message.show(`Exported ${modelLabel(model.ref)}-deformed.${format}`);
    } catch (error) {
      this.message.error(`Export ${format.toUpperCase()} failed: ${errorText(error)}`);
    } finally {
      this.applyView();
    }
  }

  saveLattice(): void {
    download(new Blob([stringifyLattice(this.lattice)], { type: 'application/json' }), 'lattice.json');
    this.message.show('Saved lattice.json');
  }

  /** Loads a lattice file; errors name the file and leave the current lattice untouched. */
  loadLatticeText(fileName: string, text: string): void {
    let next: Lattice;
    try {
      next = parseLattice(text, fileName);
      // the file format allows 64 per axis (the CLI takes them); the editor's panel, picking and
      // undo snapshots are sized for 16
      const big = next.counts.findIndex((n) => n > EDITOR_MAX_COUNT);
      if (big >= 0) {
        throw new Error(`${fileName}: counts[${big}] is ${next.counts[big]}; the editor edits up to ${EDITOR_MAX_COUNT} control points per axis (ffd deform takes up to 64)`);
      }
    } catch (error) {
      const m = errorText(error);
      this.message.error(m.includes(fileName) ? m : `${fileName}: ${m}`);
      return;
    }
    void this.replaceLattice('Load lattice', () => next, () => {
      this.frameLattice(false);
      this.message.show(`Loaded lattice from ${fileName}`);
    });
  }

  /** Back to the default model and settings; history cleared. (The caller clears saved state.) */
  reset(): Promise<void> {
    return this.run(async () => {
      Object.assign(this.view, DEFAULT_VIEW);
      this.fit = { ...DEFAULT_FIT };
      this.restEdit = false;
      const prepared = await this.prepareModel(DEFAULT_MODEL, 0, null);
      this.installModel(prepared.model, prepared.lattice, true);
      this.history.clear();
      this.doc = this.captureDocument();
      this.onCommit();
      this.onChange();
    });
  }

  // ---------------------------------------------------------------- keyboard

  private onKey(e: KeyboardEvent): void {
    const t = e.target as HTMLElement | null;
    const textField = !!t && (t.tagName === 'TEXTAREA' || t.isContentEditable
      || (t.tagName === 'INPUT' && !['checkbox', 'button', 'range'].includes((t as HTMLInputElement).type)));
    if (textField) return; // typing a number in the panel: keys belong to the field (its own undo too)
    const key = e.key;
    const ctrl = e.ctrlKey || e.metaKey;
    // a focused dropdown uses letters to pick options: only the Ctrl shortcuts and Escape reach the editor
    if (t?.tagName === 'SELECT' && !ctrl && key !== 'Escape') return;
    if (ctrl && (key === 'z' || key === 'Z')) {
      e.preventDefault();
      void (e.shiftKey ? this.redo() : this.undo());
      return;
    }
    if (ctrl && (key === 'y' || key === 'Y')) {
      e.preventDefault();
      void this.redo();
      return;
    }
    if (ctrl) return;
    if (key === '?') { this.help.toggle(); return; }
    if (key === 'Escape') {
      if (this.help.visible) this.help.hide();
      else if (this.boxMode) this.boxMode = false;
      else this.selectNone();
      return;
    }
    // physical letter keys (Alt+A types 'å' on a Mac; layouts differ), like Blender's keymap
    const k = e.code.startsWith('Key') ? e.code.slice(3).toLowerCase() : key.toLowerCase();
    if (e.altKey && k === 'a') { e.preventDefault(); this.selectNone(); return; }
    if (e.altKey) return;
    switch (k) {
      case 'a': this.selectAll(); break;
      case 'g': case 'w': this.setGizmoMode('translate'); break;
      case 'r': case 'e': this.setGizmoMode('rotate'); break;
      case 's': this.setGizmoMode('scale'); break;
      case 'b': this.boxMode = true; this.message.show('Box select: drag a rectangle'); break;
      case 'm': this.setView({ mirror: !this.view.mirror }); this.message.show(`Mirror ${this.view.mirror ? 'on' : 'off'}`); break;
      case 'f': this.frameLattice(); break;
      default: return;
    }
  }

  // ---------------------------------------------------------------- pointer host

  private pointerHost() {
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const editor = this;
    return {
      get canvas() { return editor.renderer.domElement; },
      get camera() { return editor.camera; },
      get controls() { return editor.controls; },
      screenPoints: () => editor.screenPoints(),
      pointWorld: (i: number) => new THREE.Vector3().fromArray(editor.lattice.points, 3 * i),
      gizmoWantsPointer: () => editor.gizmo.dragging || editor.gizmo.hovering,
      get boxMode() { return editor.boxMode; },
      set boxMode(v: boolean) { editor.boxMode = v; },
      pickingEnabled: () => !editor.restEdit && editor.ready,
      isSelected: (i: number) => editor.selection.has(i),
      select: (indices: number[], additive: boolean) => (additive ? editor.selection.add(indices) : editor.selection.set(indices)),
      toggle: (i: number) => editor.selection.toggle(i),
      clearSelection: () => editor.selection.clear(),
      setHover: (i: number) => editor.setHover(i),
      dragBegin: () => {
        editor.pointerEditing = true;
        editor.beginPointEdit();
      },
      dragMove: (d: THREE.Vector3) => editor.previewPointEdit(new THREE.Matrix4().makeTranslation(d.x, d.y, d.z).elements),
      dragEnd: () => {
        editor.pointerEditing = false;
        editor.endPointEdit('Move points');
      },
    };
  }

  dispose(): void {
    this.running = false;
    for (const d of this.disposers) d();
    this.pointer.dispose();
    this.gizmo.dispose();
    this.controls.dispose();
    this.latticeHelper.dispose();
    this.evalHelper.dispose();
    this.help.dispose();
    this.message.dispose();
    if (this.model) disposeSceneModel(this.model);
    this.volumeMaterial.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }
}
