import type * as THREE from 'three';
import type { WeightsDoc } from '../../document/weightsDoc.js';
import type { EditorEventHub } from '../../events/editorEvents.js';
import type { SceneModel } from '../../model/sceneModel.js';
import type { ModelTriangles } from '../../volume/modelTriangles.js';
import { ModelWeights } from '../../weights/modelWeights.js';
import { WeightAttributes } from '../../weights/weightAttribute.js';
import type { SurfacePicker } from '../surface/surfacePick.js';
import type { ViewportToolHost } from '../viewportToolHost.js';
import { DEFAULT_BRUSH, Stroke, vertexNeighbours, type BrushSettings, type DabHits, type Neighbours } from './brush.js';
import { PaintTool } from './paintTool.js';

/** What the weight-paint room needs from the editor. */
export interface PaintRoomHost extends ViewportToolHost {
  /** The surface tool's BVH over the deformed mesh (built on first use) and the model's triangles. */
  picker(): SurfacePicker | null;
  triangles(): ModelTriangles | null;
  /** Paint mode and the surface tool exclude each other. */
  leaveSurfaceTool(): void;
  surfaceMode(): boolean;
  showHeat(on: boolean): void;
  /** The weights changed: bind them in and evaluate. */
  rebindWeights(): void;
  commit(label: string): void;
}

/** The panel's view of the weight paint tool (its own "Weight paint" folder). */
export interface PaintPanelHost {
  readonly paintMode: boolean;
  readonly brush: Readonly<BrushSettings>;
  readonly strength: number;
  readonly invert: boolean;
  setPaintMode(on: boolean): void;
  setBrush(changes: Partial<BrushSettings>): void;
  setStrength(strength: number): void;
  setInvert(on: boolean): void;
}

/**
 * Weight painting: the mode (heat map on, the surface tool off), the brush and its strokes, the
 * weights' display attribute, and the weights' own undo steps (one per stroke, strength, invert). The
 * model's weights live on the SceneModel (the deformer binds with them); a stroke writes them in place,
 * uploads only the runs it touched, and binds them in when it ends (one full evaluation per stroke).
 */
export class PaintRoom implements PaintPanelHost {
  readonly brush: BrushSettings = { ...DEFAULT_BRUSH };
  readonly tool: PaintTool;
  /** Main-thread ms of the last dab (pick, query, brush, upload marks): the bench and the stats read it. */
  lastDabMs = 0;
  /** Main-thread ms of the last stroke's end (binding the weights in, evaluating, the undo step). */
  lastStrokeEndMs = 0;
  private mode = false;
  private stroke: Stroke | null = null;
  private attrs: WeightAttributes | null = null;
  private shownFor: { deformer: SceneModel['deformer']; weights: ModelWeights } | null = null;
  private neighbours: { of: ModelTriangles; n: Neighbours } | null = null;
  private hits: DabHits = { count: 0, vertex: new Int32Array(1024), t: new Float32Array(1024) };

  constructor(private readonly host: PaintRoomHost, private readonly events: EditorEventHub, ringParent: HTMLElement) {
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const room = this;
    this.tool = new PaintTool({
      canvas: host.canvas, camera: host.camera, get controls() { return host.controls; }, brush: this.brush,
      active: () => room.mode && host.ready() && !!host.model(),
      gizmoWantsPointer: () => host.gizmoWantsPointer(),
      picker: () => host.picker(),
      begin: () => room.begin(), dab: (c, r, inv) => room.dab(c, r, inv), end: () => room.end(),
      resized: () => events.emit('changed'),
    }, ringParent);
    events.on('modelInstalled', () => this.modelInstalled());
    events.on('changed', () => { if (this.mode && host.surfaceMode()) this.setPaintMode(false); });
  }

  get paintMode(): boolean { return this.mode; }
  get strength(): number { return this.host.model()?.weights?.strength ?? 1; }
  get invert(): boolean { return this.host.model()?.weights?.invert ?? false; }
  /** Mid-stroke (undo waits). */
  get stroking(): boolean { return this.tool.stroking; }

  setPaintMode(on: boolean): void {
    if (on === this.mode) return;
    if (on && !this.host.model()) return;
    this.mode = on;
    if (on) {
      this.host.leaveSurfaceTool();
      this.ensureWeights();
      this.host.picker(); // the BVH now, not at the first stroke
    }
    this.host.showHeat(on);
    this.tool.refresh();
    this.events.emit('status', on
      ? 'Weight paint: drag on the model · Ctrl inverts add/subtract · F resizes the brush · red 1 (moves fully), blue 0 (stays)'
      : 'Weight paint off');
    this.events.emit('changed');
  }

  toggle(): void { this.setPaintMode(!this.mode); }

  setBrush(changes: Partial<BrushSettings>): void {
    Object.assign(this.brush, changes);
    this.tool.refresh();
    this.events.emit('changed');
  }

  setStrength(strength: number): void {
    if (!Number.isFinite(strength)) return;
    const w = this.ensureWeights();
    if (!w || w.strength === strength) return;
    w.strength = strength;
    this.host.rebindWeights();
    this.host.commit('Weight strength');
  }

  setInvert(on: boolean): void {
    const w = this.ensureWeights();
    if (!w || w.invert === on) return;
    w.invert = on;
    this.host.rebindWeights();
    this.host.commit(on ? 'Invert weights' : 'Weights not inverted');
  }

  /** The document's view of the model's weights (undefined: it has none). */
  snapshot(): WeightsDoc | undefined {
    return this.host.model()?.weights?.snapshot();
  }

  /** Shows a document's weights (undo, redo, restore); weights for another vertex count are left out. */
  adopt(doc: WeightsDoc | undefined): void {
    const model = this.host.model();
    if (!model || (doc && doc.count !== model.deformer.vertexCount)) return;
    if (!doc && !model.weights) return;
    const w = this.ensureWeights()!;
    if (!w.adopt(doc)) return;
    this.attrs?.touchedAll();
    this.attrs?.flush();
    this.host.rebindWeights();
    this.events.emit('renderRequested');
    this.events.emit('changed');
  }

  /** The model's weights, made (every vertex 1) when it has none, with their display attribute. */
  private ensureWeights(): ModelWeights | null {
    const model = this.host.model();
    if (!model) return null;
    model.weights ??= ModelWeights.ones(model.deformer.vertexCount);
    this.show(model);
    return model.weights;
  }

  /** A model came in, or the same one on a new deformer (subdivision, backend): weights and attribute follow. */
  private modelInstalled(): void {
    this.tool.refresh();
    const model = this.host.model();
    if (!model) { this.setPaintMode(false); return; }
    if (model.weights && model.weights.count !== model.deformer.vertexCount) {
      // subdivision changed the vertices: undo brings the old level and its weights back
      model.weights = undefined;
      this.events.emit('warning', 'Weights cleared: the subdivision level changed the vertices (undo brings them back)');
    }
    if (model.weights) this.show(model);
    else if (this.mode) this.ensureWeights(); // the heat map needs the attribute (a model without weights: all 1)
    else this.shownFor = null;
  }

  private show(model: SceneModel): void {
    const w = model.weights!;
    if (this.shownFor?.deformer === model.deformer && this.shownFor.weights === w) return;
    this.attrs = new WeightAttributes(model.root, w.values);
    this.shownFor = { deformer: model.deformer, weights: w };
    this.events.emit('renderRequested');
  }

  private begin(): boolean {
    const w = this.host.model()?.weights;
    if (!w || !this.attrs) return false;
    this.stroke = new Stroke(w.values);
    return true;
  }

  /** One dab: the vertices within `radius` of `center` on the deformed surface, painted and marked for upload. */
  dab(center: THREE.Vector3, radius: number, inverted: boolean): void {
    const t0 = performance.now();
    const model = this.host.model(), stroke = this.stroke, attrs = this.attrs, picker = this.host.picker();
    if (!model?.weights || !stroke || !attrs || !picker || !(radius > 0)) return;
    const weights = model.weights;
    this.hits.count = 0;
    picker.verticesNear(center, radius, (v, d) => {
      const hits = this.hits.count === this.hits.vertex.length ? this.grow() : this.hits;
      hits.vertex[hits.count] = v;
      hits.t[hits.count++] = d / radius;
    });
    stroke.dab(this.hits, this.brush, inverted, this.brush.mode === 'smooth' ? this.neighboursNow() : null, (v) => {
      weights.touched(v);
      attrs.touched(v);
    });
    attrs.flush();
    this.lastDabMs = performance.now() - t0;
    this.events.emit('renderRequested');
  }

  private grow(): DabHits {
    const n = 2 * this.hits.vertex.length;
    const vertex = new Int32Array(n), t = new Float32Array(n);
    vertex.set(this.hits.vertex);
    t.set(this.hits.t);
    this.hits = { count: this.hits.count, vertex, t };
    return this.hits;
  }

  private neighboursNow(): Neighbours | null {
    const tri = this.host.triangles();
    if (!tri) return null;
    if (this.neighbours?.of !== tri) this.neighbours = { of: tri, n: vertexNeighbours(tri.index, tri.vertexCount) };
    return this.neighbours.n;
  }

  private end(): void {
    const stroke = this.stroke;
    this.stroke = null;
    if (!stroke || stroke.written.length === 0) return;
    const t0 = performance.now();
    this.host.rebindWeights();
    this.host.commit('Paint weights');
    this.lastStrokeEndMs = performance.now() - t0;
  }

  dispose(): void {
    this.tool.dispose();
  }
}
