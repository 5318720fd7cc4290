import type * as THREE from 'three';
import { stringifyLattice, type Lattice } from '../../core/index.js';
import type { DeformBackend } from '../../three/DeformBackend.js';
import type { DeformResult } from '../../three/ObjectDeformer.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import { disposeSceneModel, type SceneModel } from '../model/sceneModel.js';
import { applySubdivision, disposePrepared, swapInSubdivision, type PreparedSubdivision } from '../scene/loadModel.js';
import { settleOffThread } from '../jobs/settleOffThread.js';
import { PendingChanges } from '../pointEdit/pendingChanges.js';
import { PREPARE_IN_WORKER_VERTICES, prepareInWorker } from './prepare/prepareInWorker.js';
import { applyWeights, bindWithWeights } from '../weights/bindWeighted.js';
import { LatticeSet } from './latticeSet.js';
import { documentObjects, type EditorDocument } from '../document/document.js';
import { StackBackend } from './latticeStack.js';
import type { BindHints } from '../../three/DeformBackend.js';


/**
 * The model in the scene, the lattice it is bound to, and the one-way edit path between them: edits say
 * which control points moved (`moved`), and the deformer is told exactly those (`deformPending`, once a
 * frame or when an edit completes) instead of diffing the lattice. A new lattice structure or model
 * rebinds and evaluates in full. It emits `modelInstalled` when a model or lattice came in (listeners
 * style it before its first deform) and `deformed` after each run of the deformer, and takes
 * `latticeMoved` from any room that moved control points.
 */
export class BoundModel {
  /** Where model roots go. */
  private readonly scene: THREE.Object3D;
  private readonly events: EditorEventHub;
  private readonly pending = new PendingChanges();
  private scenemodel: SceneModel | null = null;
  private current: Lattice | null = null;
  /** The scene's lattices (the active one is `lattice`) and the objects' stacks. */
  readonly lattices = new LatticeSet(() => this.current);
  /** lattices.signature at the last bind: a different one binds again (restack). */
  private boundSignature = '';
  /** Another lattice than the active one was posed (the timeline): the next deformPending evaluates in full. */
  private othersMoved = false;
  /** Before a bind: the backend the model must move to for that lattice (null: a fresh fit, a box), or null (BackendSwitch.backendFor). */
  backendFor: ((lattice: Lattice | null) => DeformBackend | null) | null = null;

  constructor(scene: THREE.Object3D, events: EditorEventHub) {
    this.scene = scene;
    this.events = events;
    events.on('latticeMoved', (indices) => this.moved(indices));
  }

  get model(): SceneModel | null {
    return this.scenemodel;
  }

  /** The live lattice; null before the first model is in. */
  get latticeOrNull(): Lattice | null {
    return this.current;
  }

  get lattice(): Lattice {
    if (!this.current) throw new Error('the lattice is used before a model is loaded');
    return this.current;
  }

  /** Puts `model` (bound to `lattice`) in the scene in place of the current one, which is disposed. */
  install(model: SceneModel, lattice: Lattice): void {
    if (this.scenemodel) disposeSceneModel(this.scenemodel);
    this.scenemodel = model;
    this.scene.add(model.root);
    this.current = lattice;
    // prepared bound to the active lattice alone: objects with other stacks bind again with theirs
    const hints = this.stackHints(model);
    if (hints) bindWithWeights(model.deformer, model.weights, lattice, hints);
    this.boundSignature = this.signature();
    this.events.emit('modelInstalled');
    this.deformAll();
  }

  /** Takes document `d`'s lattices and stacks (after the scene shows `d`) and binds again where they changed. */
  adoptLattices(d: EditorDocument): void {
    this.lattices.adopt(d, documentObjects(d));
    this.restack();
  }

  /** Binds again when the lattices or stacks changed since the last bind (a document shown, a stack edit). */
  restack(): void {
    if (this.current && this.scenemodel && this.lattices.signature(this.scenemodel.objects.map((o) => o.id)) !== this.boundSignature) this.rebind(this.current);
  }

  /** Whether some object is bound to something other than the active lattice alone (the CPU deforms then). */
  get stacked(): boolean {
    return !!this.scenemodel && !this.lattices.single(this.scenemodel.objects.map((o) => o.id));
  }

  /** The signature the deformer is bound to now: none while stacks wait for a backend that reads them (the next restack tries again). */
  private signature(): string {
    const model = this.scenemodel;
    if (model && this.stacked && !model.stacked) return '';
    return this.lattices.signature(model?.objects.map((o) => o.id) ?? []);
  }

  /** Each mesh's stack as bind hints (over `base`), on a backend that reads them; undefined in the one-lattice case. */
  private stackHints(model: SceneModel, base?: readonly (BindHints | undefined)[]): readonly (BindHints | undefined)[] | undefined {
    const stacks = model.deformer.backend instanceof StackBackend ? this.lattices.hints(model, base) : undefined;
    model.stacked = stacks !== undefined;
    return stacks ?? base;
  }

  /** Binds the model to `lattice` (another structure, or a new deformer after subdivision) and evaluates. */
  rebind(lattice: Lattice): void {
    this.current = lattice;
    const model = this.scenemodel;
    // a lattice the backend refuses (a shape the GPU does not take yet) moves the model to one that takes it
    const moveTo = model ? this.backendFor?.(lattice) : null;
    if (model && moveTo) applySubdivision(model, model.subdivision, moveTo);
    if (model) bindWithWeights(model.deformer, model.weights, lattice, this.stackHints(model));
    this.boundSignature = this.signature();
    this.events.emit('modelInstalled');
    this.deformAll();
  }

  /** The model's weights changed (a stroke, undo, strength): binds them in and evaluates, same lattice. */
  rebindWeights(): void {
    const model = this.scenemodel;
    if (!model || !this.current) return;
    applyWeights(model.deformer, model.weights);
    this.deformAll();
  }

  /**
   * Puts a prepared subdivision of the model in. The bind worker's part (the GPU backend's local
   * coordinates) runs first while the scene keeps the old geometry and its bound deformer; then, in one
   * task, the new geometry and deformer go in, are bound, styled and evaluated, so anything that reads
   * the model in between (hover, export) sees one consistent model. The GPU backend's CPU shape follows
   * on workers (a read before that evaluates it on the page).
   */
  async installSubdivision(prepared: PreparedSubdivision, pause: () => Promise<void>): Promise<void> {
    const model = this.scenemodel;
    if (!model || !this.current) { if (model) disposePrepared(model, prepared); return; }
    let hints;
    try {
      if (prepared.deformer.vertexCount >= PREPARE_IN_WORKER_VERTICES && typeof Worker !== 'undefined') {
        // against the live lattice's exact JSON round trip; point edits meanwhile do not change local coordinates
        ({ hints } = await prepareInWorker(prepared.deformer, stringifyLattice(this.current), undefined, () => new Error('cancelled')));
        await pause();
      }
    } catch (error) {
      disposePrepared(model, prepared);
      throw error;
    }
    swapInSubdivision(model, prepared);
    bindWithWeights(model.deformer, model.weights, this.lattice, this.stackHints(model, hints));
    this.boundSignature = this.signature();
    this.events.emit('modelInstalled');
    this.deformAll();
    // started in this task, so a reader that can wait (the volume readout) sees it running
    const settled = settleOffThread(model.deformer);
    await pause();
    await settled;
  }

  /**
   * Puts the model on another deformation backend: a fresh deformer over its rest geometry (the CPU backend
   * leaves the deformed shape in the attributes, so the old geometry cannot serve as rest), bound to the live
   * lattice and evaluated.
   */
  switchBackend(backend: DeformBackend): void {
    const model = this.scenemodel;
    if (!model || !this.current) return;
    applySubdivision(model, model.subdivision, backend);
    this.rebind(this.current);
  }

  /** These control points moved: the deformer is told on the next `deformPending`. */
  moved(indices: readonly number[]): void {
    this.pending.add(indices);
  }

  /**
   * The timeline's time `t` for the lattices other than the active one: each with keys takes its pose there;
   * the objects bound to them follow on the next `deformPending` (in full: which meshes hold which lattice is
   * the stack's business). Returns whether any was posed.
   */
  poseOthersAt(t: number): boolean {
    const posed = this.lattices.poseOthersAt(t);
    if (posed) this.othersMoved = true;
    return posed;
  }

  get hasPending(): boolean {
    return this.pending.size > 0 || this.othersMoved;
  }

  /** Tells the deformer the points that moved since it was last told; returns the core ms. */
  deformPending(): number {
    if (this.othersMoved) return this.deformAll();
    return this.report(this.scenemodel?.deformer.update(this.lattice, this.pending.take()));
  }

  /** Full evaluation: after a rebind or a volume-colour switch. */
  deformAll(): number {
    this.othersMoved = false;
    this.pending.reset(this.lattice.count);
    return this.report(this.scenemodel?.deformer.deform(this.lattice, true));
  }

  dispose(): void {
    if (this.scenemodel) disposeSceneModel(this.scenemodel);
    this.scenemodel = null;
  }

  private report(result: DeformResult | undefined): number {
    this.events.emit('deformed', { lattice: this.lattice, result });
    return result?.coreMs ?? 0;
  }
}
