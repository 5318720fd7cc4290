import type { DeformTarget } from './deformTarget.js';
import { FfdError } from './errors.js';
import { BernsteinDrag } from './evaluate/bernsteinDrag.js';
import { bindPoints, reweightPoints, type BoundPoints } from './evaluate/boundPoints.js';
import { evaluateAll } from './evaluate/fullEvaluation.js';
import { updateSupport } from './evaluate/localSupport.js';
import type { BindWeights } from './evaluate/pointScale.js';
import { PointRows } from './evaluate/pointRows.js';
import type { Lattice } from './lattice.js';
import { PointBuckets } from './pointBuckets.js';
import { shapeKey } from './shapeKey.js';
import { createTensorContractor } from './wasm/kernels.js';

/**
 * Tag on target arrays naming the binding that last wrote them: a target shared by two bindings
 * then fails `sameTarget` and is evaluated in full instead of patched from another binding's state.
 */
const LAST_WRITER = Symbol('latticework.lastWriter');
type Tagged = { [LAST_WRITER]?: FfdBinding };

/** Above this share of changed control points a full evaluation is cheaper than the incremental path. */
const INCREMENTAL_LIMIT = 0.125;

/**
 * A point set bound to one lattice shape (frame, counts, bases, outside mode): local coordinates are
 * computed once, then `evaluate`/`update`/`sync` write deformed positions, normals and det J into
 * caller-owned buffers with no allocation per call.
 *
 * This class is the front: it checks arguments, tracks what was last written into which target and
 * picks a strategy (src/core/evaluate/): a full evaluation; on local-support bases, recomputing only
 * the points in the moved points' support (exactly, from the current lattice); on Bernstein axes
 * (global support), adding Σ w·Δd, with the Jacobian kept per point so normals stay exact.
 * `dispose()` frees the kernels' memory.
 */
export class FfdBinding {
  readonly count: number;
  private points: BoundPoints;
  private readonly key: string;
  /** Displacements last written into `lastTarget`, and the lattice's current ones. */
  private readonly applied: Float64Array;
  private readonly current: Float64Array;
  /** One byte per control point, all zero between calls: drops repeated indices from `update`'s list. */
  private readonly listed: Uint8Array;
  private lastTarget: DeformTarget | undefined;
  private lastHadNormals = false;
  private lastHadDet = false;
  /** Made when first needed: buckets on local-support axes, kept Jacobians, the drag path. */
  private buckets: PointBuckets | undefined;
  /** World Jacobian per point (9 rows of `count`: J's columns) for the global incremental path with normals/det J. */
  private jacobians: Float32Array | undefined;
  private drag: BernsteinDrag | undefined;
  /** The tensor kernels (wasm, or the plain-JS twin) holding the points as rows. */
  private rows: PointRows;
  private disposed = false;

  private constructor(lattice: Lattice, positions: ArrayLike<number>, normals: ArrayLike<number> | undefined, weights: BindWeights | undefined) {
    this.points = bindPoints(lattice, positions, normals, weights);
    this.count = this.points.count;
    this.key = shapeKey(lattice);
    this.applied = new Float64Array(3 * lattice.count);
    this.current = new Float64Array(3 * lattice.count);
    this.listed = new Uint8Array(lattice.count);
    this.rows = new PointRows(createTensorContractor());
  }

  /**
   * Binds world-space positions (xyz interleaved) and optional rest normals to the lattice's shape.
   * `weights` (Blender's vertex group and strength): X' = X + c·D(X) with c = w'·s, w' = w or 1 − w;
   * a point with c ≤ 0 keeps its input bits; normals and det J use I + c·∂D/∂X (w locally constant).
   */
  static bind(lattice: Lattice, positions: ArrayLike<number>, normals?: ArrayLike<number>, weights?: BindWeights): FfdBinding {
    return new FfdBinding(lattice, positions, normals, weights);
  }

  /** True if this binding can evaluate that lattice (same frame, counts, bases, outside mode). */
  fits(lattice: Lattice): boolean {
    return shapeKey(lattice) === this.key;
  }

  /** Local coordinates (s,t,u) of every bound point (read-only view). */
  get localCoordinates(): Float64Array {
    return this.points.local;
  }

  /** Full evaluation of every point. */
  evaluate(lattice: Lattice, target: DeformTarget): void {
    this.check(lattice, target);
    lattice.displacements(this.current);
    this.evaluateFully(target);
  }

  /** Incremental update after the listed control points changed since the last call into `target`. */
  update(lattice: Lattice, changed: ArrayLike<number>, target: DeformTarget): void {
    this.check(lattice, target);
    if (!this.sameTarget(target)) { this.evaluate(lattice, target); return; }
    lattice.displacements(this.current);
    const list: number[] = [];
    for (let e = 0; e < changed.length; e++) {
      const q = changed[e];
      if (!Number.isInteger(q) || q < 0 || q >= lattice.count) throw new FfdError(`changed: control point index ${q} is out of range`);
      list.push(q);
    }
    // a point listed twice must be applied once (the Bernstein path adds its change per entry)
    const listed = this.listed;
    let kept = 0;
    for (const q of list) if (!listed[q]) { listed[q] = 1; list[kept++] = q; }
    list.length = kept;
    for (const q of list) listed[q] = 0;
    // a shaped lattice ties the points of its axis or poles (one moved moves its group's mean): find what changed
    if (lattice.shape.kind !== 'box') { this.sync(lattice, target); return; }
    this.applyChanges(lattice, list, target);
  }

  /** Finds the control points that changed since the last call and applies them the cheapest way. */
  sync(lattice: Lattice, target: DeformTarget): number {
    this.check(lattice, target);
    lattice.displacements(this.current);
    if (!this.sameTarget(target)) {
      this.evaluateFully(target);
      return lattice.count;
    }
    const cur = this.current, old = this.applied;
    const list: number[] = [];
    for (let q = 0; q < lattice.count; q++) {
      if (cur[3 * q] !== old[3 * q] || cur[3 * q + 1] !== old[3 * q + 1] || cur[3 * q + 2] !== old[3 * q + 2]) list.push(q);
    }
    if (list.length) this.applyChanges(lattice, list, target);
    return list.length;
  }

  /**
   * New weights × strength (as `bind` takes them) without binding again: the local coordinates stay, each
   * point's scale and whether it moves are recomputed, and everything derived from them (kernel rows,
   * buckets, drag tables, kept Jacobians) goes, so the next evaluate/update/sync evaluates in full exactly
   * as a fresh `bind(lattice, positions, normals, weights)` would: bit for bit. Bad weights throw (FfdError)
   * and change nothing.
   */
  setWeights(weights?: BindWeights): void {
    if (this.disposed) throw new FfdError('binding: used after dispose(); bind again');
    this.points = reweightPoints(this.points, weights);
    this.rows.dispose();
    this.rows = new PointRows(createTensorContractor());
    this.drag?.dispose();
    this.drag = undefined;
    this.jacobians = undefined;
    this.buckets = undefined;
    this.lastTarget = undefined;
  }

  /**
   * Frees what the binding holds beyond its bound points: the kernels' memory (wasm or twin), the
   * drag tables and kept Jacobians. Safe to call twice; evaluate/update/sync afterwards throw.
   */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.rows.dispose();
    this.drag?.dispose();
    this.drag = undefined;
    this.jacobians = undefined;
    this.buckets = undefined;
    this.lastTarget = undefined;
  }

  private applyChanges(lattice: Lattice, list: number[], target: DeformTarget): void {
    if (list.length === 0) return;
    if (list.length > Math.max(1, INCREMENTAL_LIMIT * lattice.count)) { this.evaluateFully(target); return; }
    const points = this.points;
    // a shaped lattice's float32 targets (the editor's drag) take the table drag too, on dense tables
    const tableDrag = points.globalOnly || (points.shaped && target.positions instanceof Float32Array);
    if (!tableDrag) {
      this.drag?.invalidate();
      updateSupport(points, this.rows, this.bucketsOf(), lattice, list, this.current, target);
    } else {
      this.drag ??= new BernsteinDrag();
      if (!this.drag.apply(points, lattice, list, this.current, this.applied, target, this.jacobians)) {
        this.evaluateFully(target);
        return;
      }
    }
    for (const q of list) {
      this.applied[3 * q] = this.current[3 * q];
      this.applied[3 * q + 1] = this.current[3 * q + 1];
      this.applied[3 * q + 2] = this.current[3 * q + 2];
    }
  }

  /** Every point from the current displacements; remembers the target. */
  private evaluateFully(target: DeformTarget): void {
    this.drag?.invalidate();
    const points = this.points;
    // the drag path needs J per point (all-Bernstein lattices, and shaped ones' float32 targets, with normals or det J)
    const keepJ = (points.globalOnly || (points.shaped && target.positions instanceof Float32Array)) && !!(target.normals || target.detJ);
    const J = keepJ ? (this.jacobians ??= new Float32Array(9 * this.count)) : undefined;
    evaluateAll(points, this.rows, points.globalOnly ? undefined : this.bucketsOf(), J, this.current, target);
    this.remember(target);
  }

  private bucketsOf(): PointBuckets {
    const points = this.points;
    return this.buckets ??= new PointBuckets(points.field.bases, points.local, points.moving);
  }

  private check(lattice: Lattice, target: DeformTarget): void {
    if (this.disposed) throw new FfdError('binding: used after dispose(); bind again');
    if (!this.fits(lattice)) throw new FfdError('binding: the lattice frame, counts, bases or outside mode changed since bind; bind again');
    const n = this.count;
    if (target.positions.length !== 3 * n) throw new FfdError(`target.positions: expected ${3 * n} numbers, got ${target.positions.length}`);
    if (target.normals) {
      if (!this.points.restNormals) throw new FfdError('target.normals: bind with rest normals to get deformed normals');
      if (target.normals.length !== 3 * n) throw new FfdError(`target.normals: expected ${3 * n} numbers, got ${target.normals.length}`);
    }
    if (target.detJ && target.detJ.length !== n) throw new FfdError(`target.detJ: expected ${n} numbers, got ${target.detJ.length}`);
  }

  private sameTarget(target: DeformTarget): boolean {
    return this.lastTarget !== undefined && target.positions === this.lastTarget.positions && target.normals === this.lastTarget.normals
      && target.detJ === this.lastTarget.detJ && this.lastHadNormals === !!target.normals && this.lastHadDet === !!target.detJ
      && (target.positions as Tagged)[LAST_WRITER] === this
      && (!target.normals || (target.normals as Tagged)[LAST_WRITER] === this)
      && (!target.detJ || (target.detJ as Tagged)[LAST_WRITER] === this);
  }

  private remember(target: DeformTarget): void {
    this.applied.set(this.current);
    this.lastTarget = { positions: target.positions, normals: target.normals, detJ: target.detJ };
    this.lastHadNormals = !!target.normals;
    this.lastHadDet = !!target.detJ;
    (target.positions as Tagged)[LAST_WRITER] = this;
    if (target.normals) (target.normals as Tagged)[LAST_WRITER] = this;
    if (target.detJ) (target.detJ as Tagged)[LAST_WRITER] = this;
  }
}
