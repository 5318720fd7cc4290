import type { DeformTarget, OutputArray } from './deformTarget.js';
import { FfdError } from './errors.js';
import { FieldEvaluator } from './fieldEvaluator.js';
import type { Lattice } from './lattice.js';
import { PointBuckets } from './pointBuckets.js';
import { createTensorContractor, type CubicKind, type TensorContractor } from './wasm/TensorKernels.js';
import { BernsteinDrag } from './bernsteinDrag.js';

/** Points per kernel call: big enough to amortise the call, small enough to stay in cache. */
const GROUP_CHUNK = 1024;

/**
 * Tag on target arrays naming the binding that last wrote them: a target shared by two bindings
 * then fails `sameTarget` and is evaluated in full instead of patched from another binding's state.
 */
const LAST_WRITER = Symbol('latticework.lastWriter');
type Tagged = { [LAST_WRITER]?: FfdBinding };

/** Above this share of changed control points a full evaluation is cheaper than the incremental path. */
const INCREMENTAL_LIMIT = 0.125;

function shapeKey(l: Lattice): string {
  return JSON.stringify([l.frame, l.counts, l.basis, l.outside]);
}

/**
 * A point set bound to one lattice shape (frame, counts, bases, outside mode): local coordinates are
 * computed once, then `evaluate`/`update`/`sync` write deformed positions, normals and det J into
 * caller-owned buffers with no allocation per call.
 *
 * Incremental updates: on local-support bases only the points in the moved points' support are
 * recomputed (exactly, from the current lattice); on Bernstein axes (global support) the change
 * Σ w·Δd is added, with the local Jacobian kept per point so normals stay exact.
 */
export class FfdBinding {
  readonly count: number;
  private readonly field: FieldEvaluator;
  private readonly key: string;
  private readonly rest: Float64Array;
  private readonly restNormals: Float64Array | undefined;
  /** (s,t,u) per point. */
  private readonly local: Float64Array;
  /** 1 where the lattice moves the point (always, in extend mode). */
  private readonly moving: Uint8Array;
  private buckets: PointBuckets | undefined;
  /** Displacements last written into `lastTarget`. */
  private readonly applied: Float64Array;
  private readonly current: Float64Array;
  private lastTarget: DeformTarget | undefined;
  private lastHadNormals = false;
  private lastHadDet = false;
  /** World Jacobian per point (columns, 9 floats) for the global incremental path with normals/det J. */
  private jacobians: Float32Array | undefined;
  private keepsJacobians = false;
  /** The all-Bernstein incremental path, made on the first drag. */
  private drag: BernsteinDrag | undefined;
  /**
   * The SIMD contraction kernel (or its plain-JS twin). From the first full evaluation on it holds
   * the moving points as point rows in group order (see `readyRows`).
   */
  private readonly kernels: TensorContractor = createTensorContractor();
  private rowsReady = false;
  /** Points the lattice does not move (in no group), set with the point rows. */
  private still: Int32Array | undefined;
  /** Per axis: the kernel's cubic weight kind (0 Bernstein-4, 1 B-spline, 2 Catmull–Rom) or −1. */
  private readonly cubicKinds: [number, number, number];

  private constructor(lattice: Lattice, positions: ArrayLike<number>, normals: ArrayLike<number> | undefined) {
    if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
    const count = positions.length / 3;
    if (normals && normals.length !== positions.length) throw new FfdError(`normals: expected ${positions.length} numbers, got ${normals.length}`);
    this.count = count;
    this.field = new FieldEvaluator(lattice);
    this.key = shapeKey(lattice);
    this.rest = Float64Array.from(positions);
    for (let i = 0; i < this.rest.length; i++) {
      if (!Number.isFinite(this.rest[i])) throw new FfdError(`positions: point ${Math.floor(i / 3)} has a non-finite coordinate`);
    }
    this.restNormals = normals ? Float64Array.from(normals) : undefined;
    this.local = new Float64Array(3 * count);
    this.moving = new Uint8Array(count);
    const m = this.field.dual, o = this.field.origin;
    for (let p = 0; p < count; p++) {
      const x = this.rest[3 * p] - o[0], y = this.rest[3 * p + 1] - o[1], z = this.rest[3 * p + 2] - o[2];
      const s = m[0] * x + m[1] * y + m[2] * z;
      const t = m[3] * x + m[4] * y + m[5] * z;
      const u = m[6] * x + m[7] * y + m[8] * z;
      this.local[3 * p] = s; this.local[3 * p + 1] = t; this.local[3 * p + 2] = u;
      this.moving[p] = this.field.moves(s, t, u) ? 1 : 0;
    }
    this.cubicKinds = this.field.bases.map((b) =>
      b.kind === 'bspline' ? 1 : b.kind === 'catmull-rom' ? 2 : b.kind === 'bernstein' && b.n === 4 ? 0 : -1) as [number, number, number];
    this.applied = new Float64Array(3 * lattice.count);
    this.current = new Float64Array(3 * lattice.count);
  }

  /** Binds world-space positions (xyz interleaved) and optional rest normals to the lattice's shape. */
  static bind(lattice: Lattice, positions: ArrayLike<number>, normals?: ArrayLike<number>): FfdBinding {
    return new FfdBinding(lattice, positions, normals);
  }

  /** True if this binding can evaluate that lattice (same frame, counts, bases, outside mode). */
  fits(lattice: Lattice): boolean {
    return shapeKey(lattice) === this.key;
  }

  /** Local coordinates (s,t,u) of every bound point (read-only view). */
  get localCoordinates(): Float64Array {
    return this.local;
  }

  /** Full evaluation of every point. */
  evaluate(lattice: Lattice, target: DeformTarget): void {
    this.check(lattice, target);
    lattice.displacements(this.current);
    this.evaluateRange(this.current, target, null, 0, this.count);
    this.remember(target);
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
    this.applyChanges(lattice, list, target);
  }

  /** Finds the control points that changed since the last call and applies them the cheapest way. */
  sync(lattice: Lattice, target: DeformTarget): number {
    this.check(lattice, target);
    lattice.displacements(this.current);
    if (!this.sameTarget(target)) {
      this.evaluateRange(this.current, target, null, 0, this.count);
      this.remember(target);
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

  private applyChanges(lattice: Lattice, list: number[], target: DeformTarget): void {
    if (list.length === 0) return;
    if (list.length > Math.max(1, INCREMENTAL_LIMIT * lattice.count)) {
      this.evaluateRange(this.current, target, null, 0, this.count);
      this.remember(target);
      return;
    }
    if (!this.isGlobalOnly()) this.recomputeSupport(lattice, list, target);
    else this.addBernsteinDelta(lattice, list, target);
    for (const q of list) {
      this.applied[3 * q] = this.current[3 * q];
      this.applied[3 * q + 1] = this.current[3 * q + 1];
      this.applied[3 * q + 2] = this.current[3 * q + 2];
    }
  }

  private isGlobalOnly(): boolean {
    return this.field.bases.every((b) => !b.isLocal);
  }

  /** Local (or mixed) bases: recompute exactly the points in the support of the changed nodes. */
  private recomputeSupport(lattice: Lattice, list: number[], target: DeformTarget): void {
    this.buckets ??= new PointBuckets(this.field.bases, this.local, this.moving);
    const buckets = this.buckets;
    const nodes = new Int32Array(3 * list.length);
    list.forEach((q, e) => { const [i, j, k] = lattice.ijk(q); nodes[3 * e] = i; nodes[3 * e + 1] = j; nodes[3 * e + 2] = k; });
    const marked = new Uint8Array(buckets.bucketCount);
    buckets.markSupport(this.field.bases, nodes, list.length, marked);
    for (let b = 0; b < marked.length; b++) {
      if (!marked[b]) continue;
      const from = buckets.start[b], to = buckets.start[b + 1];
      if (to > from) this.evaluateRange(this.current, target, buckets.order, from, to);
    }
  }

  /** Bernstein on every axis: add w·Δd for the changed points (see BernsteinDrag); a full pass past its memory budget. */
  private addBernsteinDelta(lattice: Lattice, list: number[], target: DeformTarget): void {
    this.drag ??= new BernsteinDrag(this.field, this.local, this.moving, this.restNormals);
    if (!this.drag.apply(lattice, list, this.current, this.applied, target, this.jacobians)) {
      this.evaluateRange(this.current, target, null, 0, this.count);
    }
  }

  /**
   * Full evaluation of rows from..to of the group order (every point, when order is null; else
   * `order` is the bucket order and from..to a range of it). Points are contracted in groups that
   * share one node block (all points when every axis is Bernstein; one bucket per group otherwise)
   * by the SIMD kernel, which holds the points' local coordinates and rest positions as rows in
   * group order: a chunk's coordinates are a row offset, and on float32 targets the positions are
   * finished in the kernel (scattered by index) and copied into the target once.
   */
  private evaluateRange(disp: Float64Array, target: DeformTarget, order: Int32Array | null, from: number, to: number): void {
    this.drag?.invalidate();
    const needJ = !!(target.normals || target.detJ);
    this.keepsJacobians = needJ && this.isGlobalOnly();
    if (this.keepsJacobians && !this.jacobians) this.jacobians = new Float32Array(9 * this.count);
    const K = this.readyRows();
    const full = order === null;
    // float32 targets of a full evaluation: positions finished in the kernel's float32 copy
    const direct = full && target.positions instanceof Float32Array;
    // bucket order is far from index order: write rows in order, then gather once (see readyRows)
    const gathered = direct && !this.isGlobalOnly();
    // full evaluations into float32: the float32 contraction (the result is rounded to float32 anyway)
    const f32 = direct;
    if (full) {
      const still = this.still!;
      for (let e = 0; e < still.length; e++) this.writeRest(still[e], target, !direct);
    }
    if (this.isGlobalOnly()) {
      if (!full) throw new FfdError('binding: a partial evaluation needs a local-support basis');
      this.loadBlock(disp, null, f32);
      this.contractRows(target, 0, this.count - this.still!.length, needJ, direct, false, f32);
    } else if (full) {
      const buckets = this.buckets!;
      for (let b = 0; b < buckets.bucketCount; b++) {
        const a = buckets.start[b], z = buckets.start[b + 1];
        if (z > a) { this.loadBlock(disp, buckets.order[a], f32); this.contractRows(target, a, z, needJ, direct, gathered, f32); }
      }
    } else {
      // `order` is the bucket order (the rows' order): split the range at bucket boundaries
      let a = from;
      while (a < to) {
        const p0 = order[a];
        let z = a + 1;
        const bucket = this.bucketOfPoint(p0);
        while (z < to && this.bucketOfPoint(order[z]) === bucket) z++;
        this.loadBlock(disp, p0, false);
        this.contractRows(target, a, z, needJ, false, false, false);
        a = z;
      }
    }
    if (direct) {
      if (gathered) K.gather(this.count);
      const P32 = K.positions32, n = 3 * this.count;
      target.positions.set(P32.length === n ? P32 : P32.subarray(0, n));
    }
  }

  /**
   * The kernel with its point rows loaded (once): row r holds the r-th moving point of the group
   * order — index order when every axis is Bernstein, the bucket order otherwise — with its local
   * coordinates, rest position and index; its float32 positions hold the rest positions of the
   * points the lattice does not move (finish never writes those), and so do the rows32 triples
   * after the rows (for the gather, with pointMap = the inverse of the order).
   */
  private readyRows(): TensorContractor {
    const [bx, by, bz] = this.field.bases;
    const K = this.kernels.reserve(GROUP_CHUNK, bx.m, by.m, bz.m, true);
    if (this.rowsReady) return K;
    const N = this.count, moving = this.moving;
    let order: Int32Array;
    if (this.isGlobalOnly()) {
      let n = 0;
      for (let p = 0; p < N; p++) n += moving[p];
      order = new Int32Array(n);
      for (let p = 0, r = 0; p < N; p++) if (moving[p]) order[r++] = p;
    } else {
      this.buckets ??= new PointBuckets(this.field.bases, this.local, this.moving);
      order = this.buckets.order;
    }
    const still = this.still = new Int32Array(N - order.length);
    for (let p = 0, e = 0; p < N; p++) if (!moving[p]) still[e++] = p;
    K.reservePoints(order.length, N);
    K.reserve(GROUP_CHUNK, bx.m, by.m, bz.m, true);
    const S = K.pointStride, C = K.pointCoords, R = K.pointRest, I = K.pointIndex, P32 = K.positions32;
    const local = this.local, rest = this.rest;
    for (let r = 0; r < order.length; r++) {
      const p = order[r], p3 = 3 * p;
      C[r] = local[p3]; C[S + r] = local[p3 + 1]; C[2 * S + r] = local[p3 + 2];
      R[r] = rest[p3]; R[S + r] = rest[p3 + 1]; R[2 * S + r] = rest[p3 + 2];
      I[r] = p;
    }
    for (let e = 0; e < still.length; e++) {
      const p3 = 3 * still[e];
      P32[p3] = rest[p3]; P32[p3 + 1] = rest[p3 + 1]; P32[p3 + 2] = rest[p3 + 2];
    }
    // for the gather: target i reads rows32 triple map[i]; the still points' triples follow the rows
    const map = K.pointMap, R32 = K.rows32, moved = order.length;
    for (let r = 0; r < moved; r++) map[order[r]] = r;
    for (let e = 0; e < still.length; e++) {
      const p = still[e], p3 = 3 * p, o = 3 * (moved + e);
      map[p] = moved + e;
      R32[o] = rest[p3]; R32[o + 1] = rest[p3 + 1]; R32[o + 2] = rest[p3 + 2];
    }
    this.rowsReady = true;
    return K;
  }

  private bucketOfPoint(p: number): number {
    const [bx, by, bz] = this.field.bases;
    const dims = this.buckets!.dims;
    const a = bx.bucketOf(this.local[3 * p]) + (bx.isLocal ? 2 : 0);
    const b = by.bucketOf(this.local[3 * p + 1]) + (by.isLocal ? 2 : 0);
    const c = bz.bucketOf(this.local[3 * p + 2]) + (bz.isLocal ? 2 : 0);
    return (a * dims[1] + b) * dims[2] + c;
  }

  /**
   * Copies the node block of the group containing point `p` (or the whole grid, when every axis is
   * Bernstein and p is null) into the kernel's block: block[((a·my + b)·mz + c)·3 + comp]
   * (into block32, rounded, when `f32`).
   */
  private loadBlock(disp: Float64Array, p: number | null, f32: boolean): void {
    const f = this.field;
    const [bx, by, bz] = f.bases;
    const K = this.kernels.reserve(GROUP_CHUNK, bx.m, by.m, bz.m, true);
    if (p === null) { (f32 ? K.block32 : K.block).set(disp); return; }
    bx.eval(this.local[3 * p], f.ix, f.wx, null);
    by.eval(this.local[3 * p + 1], f.iy, f.wy, null);
    bz.eval(this.local[3 * p + 2], f.iz, f.wz, null);
    const block = f32 ? K.block32 : K.block, ny = f.ny, nz = f.nz;
    let o = 0;
    for (let a = 0; a < bx.m; a++) for (let b = 0; b < by.m; b++) for (let c = 0; c < bz.m; c++) {
      const q = 3 * ((f.ix[a] * ny + f.iy[b]) * nz + f.iz[c]);
      block[o++] = disp[q]; block[o++] = disp[q + 1]; block[o++] = disp[q + 2];
    }
  }

  /**
   * Contracts point rows from..to (one group) against the loaded block, in chunks of GROUP_CHUNK:
   * cubic axes get their weights in the kernel from the rows' coordinates in place, others from
   * AxisBasis; positions are finished in the kernel (`direct`: scattered into its float32 copy of
   * the target, or, `gathered`, into float32 rows in row order) or here into the target. With
   * `f32` (positions only, direct) the weights are rounded into float32 rows and the contraction
   * runs in float32 (8 points per SIMD iteration instead of 4).
   */
  private contractRows(target: DeformTarget, from: number, to: number, needJ: boolean, direct: boolean, gathered: boolean, f32: boolean): void {
    const bases = this.field.bases;
    const [bx, by, bz] = bases;
    const mx = bx.m, my = by.m, mz = bz.m;
    const K = this.kernels.reserve(GROUP_CHUNK, mx, my, mz, true);
    const kinds = this.cubicKinds;
    for (let a = from; a < to; a += GROUP_CHUNK) {
      const P = Math.min(GROUP_CHUNK, to - a);
      if (f32) {
        for (let axis = 0; axis < 3; axis++) {
          const kind = kinds[axis], basis = bases[axis];
          if (kind >= 0) { K.cubicWeightsFrom32(axis, kind as CubicKind, a, P, basis.n - 1, needJ); continue; }
          if (basis.kind === 'bernstein' && !needJ) { K.bernsteinWeightsFrom32(axis, a, P, basis.n); continue; }
          const W = axis === 0 ? K.wx : axis === 1 ? K.wy : K.wz;
          const D = needJ ? (axis === 0 ? K.dx : axis === 1 ? K.dy : K.dz) : null;
          const C = K.pointCoords, row = axis * K.pointStride + a, stride = K.stride;
          for (let e = 0; e < P; e++) basis.evalStrided(C[row + e], W, D, e, stride);
          K.weightsTo32(axis, basis.m, P, needJ);
        }
        if (needJ) K.contractWithDerivatives32(P, mx, my, mz);
        else K.contract32(P, mx, my, mz);
        if (gathered) K.finishRows32(a, P);
        else K.finish32(a, P);
        if (needJ) this.writeDerived(K.out32, K.stride, K, a, P, target);
        continue;
      }
      for (let axis = 0; axis < 3; axis++) {
        const kind = kinds[axis], basis = bases[axis];
        if (kind >= 0) { K.cubicWeightsFrom(axis, kind as CubicKind, a, P, basis.n - 1, needJ); continue; }
        const W = axis === 0 ? K.wx : axis === 1 ? K.wy : K.wz;
        const D = needJ ? (axis === 0 ? K.dx : axis === 1 ? K.dy : K.dz) : null;
        const C = K.pointCoords, row = axis * K.pointStride + a, stride = K.stride;
        for (let e = 0; e < P; e++) basis.evalStrided(C[row + e], W, D, e, stride);
      }
      if (needJ) K.contractWithDerivatives(P, mx, my, mz);
      else K.contract(P, mx, my, mz);
      if (gathered) K.finishRows(a, P);
      else if (direct) K.finish(a, P);
      else this.finishHere(K, a, P, target.positions);
      if (needJ) this.writeDerived(K.out, K.stride, K, a, P, target);
    }
  }

  /** The JS form of the kernel's `finish`, into any target (float64 targets, partial evaluations). */
  private finishHere(K: TensorContractor, from: number, P: number, pos: OutputArray): void {
    const out = K.out, st = K.stride, R = K.pointRest, S = K.pointStride, I = K.pointIndex;
    for (let e = 0; e < P; e++) {
      const r = from + e, p3 = 3 * I[r];
      pos[p3] = R[r] + out[e]; pos[p3 + 1] = R[S + r] + out[st + e]; pos[p3 + 2] = R[2 * S + r] + out[2 * st + e];
    }
  }

  /**
   * Normals, det J (and kept Jacobians) of the chunk's points from the out rows of the derivatives
   * (`out`, rows `st` apart: float64, or float32 from the float32 contraction). From the local
   * derivatives G = ∂D/∂(s,t,u): J = I + G·M with M = ∂(s,t,u)/∂X, by columns a, b, c; then as
   * writeCofactorNormal (the same operations, in one loop with the invariants in locals).
   */
  private writeDerived(out: OutputArray, st: number, K: TensorContractor, from: number, P: number, target: DeformTarget): void {
    const I = K.pointIndex, m = this.field.dual;
    const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
    const J = this.keepsJacobians ? this.jacobians : undefined;
    const det = target.detJ, nrm = target.normals, rn = this.restNormals;
    const withNormals = !!(nrm && rn);
    const o3 = 3 * st, o4 = 4 * st, o5 = 5 * st, o6 = 6 * st, o7 = 7 * st, o8 = 8 * st, o9 = 9 * st, o10 = 10 * st, o11 = 11 * st;
    for (let e = 0; e < P; e++) {
      const p = I[from + e];
      const sx = out[o3 + e], sy = out[o4 + e], sz = out[o5 + e];
      const tx = out[o6 + e], ty = out[o7 + e], tz = out[o8 + e];
      const ux = out[o9 + e], uy = out[o10 + e], uz = out[o11 + e];
      const a0 = 1 + sx * m0 + tx * m3 + ux * m6, a1 = sy * m0 + ty * m3 + uy * m6, a2 = sz * m0 + tz * m3 + uz * m6;
      const b0 = sx * m1 + tx * m4 + ux * m7, b1 = 1 + sy * m1 + ty * m4 + uy * m7, b2 = sz * m1 + tz * m4 + uz * m7;
      const c0 = sx * m2 + tx * m5 + ux * m8, c1 = sy * m2 + ty * m5 + uy * m8, c2 = 1 + sz * m2 + tz * m5 + uz * m8;
      if (J) {
        const o = 9 * p;
        J[o] = a0; J[o + 1] = a1; J[o + 2] = a2; J[o + 3] = b0; J[o + 4] = b1; J[o + 5] = b2; J[o + 6] = c0; J[o + 7] = c1; J[o + 8] = c2;
      }
      const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
      if (det) det[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
      if (!withNormals) continue;
      const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
      const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
      const p3 = 3 * p;
      const n0 = rn![p3], n1 = rn![p3 + 1], n2 = rn![p3 + 2];
      const x = n0 * bc0 + n1 * ca0 + n2 * ab0;
      const y = n0 * bc1 + n1 * ca1 + n2 * ab1;
      const z = n0 * bc2 + n1 * ca2 + n2 * ab2;
      const len = Math.sqrt(x * x + y * y + z * z);
      const inv = len > 0 ? 1 / len : 0;
      nrm![p3] = x * inv; nrm![p3 + 1] = y * inv; nrm![p3 + 2] = z * inv;
    }
  }

  /** Rest state of point p (one the lattice does not move); its position only when `positions`. */
  private writeRest(p: number, target: DeformTarget, positions: boolean): void {
    const p3 = 3 * p, rest = this.rest, pos = target.positions;
    if (positions) { pos[p3] = rest[p3]; pos[p3 + 1] = rest[p3 + 1]; pos[p3 + 2] = rest[p3 + 2]; }
    if (target.normals) this.writeRestNormal(p, target.normals);
    if (target.detJ) target.detJ[p] = 1;
    const J = this.keepsJacobians ? this.jacobians : undefined;
    if (J) { J.fill(0, 9 * p, 9 * p + 9); J[9 * p] = 1; J[9 * p + 4] = 1; J[9 * p + 8] = 1; }
  }

  private writeRestNormal(p: number, nrm: OutputArray): void {
    const rn = this.restNormals;
    if (!rn) return;
    const p3 = 3 * p;
    const x = rn[p3], y = rn[p3 + 1], z = rn[p3 + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    const inv = len > 0 ? 1 / len : 0;
    nrm[p3] = x * inv; nrm[p3 + 1] = y * inv; nrm[p3 + 2] = z * inv;
  }

  private check(lattice: Lattice, target: DeformTarget): void {
    if (!this.fits(lattice)) throw new FfdError('binding: the lattice frame, counts, bases or outside mode changed since bind; bind again');
    if (target.positions.length !== 3 * this.count) throw new FfdError(`target.positions: expected ${3 * this.count} numbers, got ${target.positions.length}`);
    if (target.normals) {
      if (!this.restNormals) throw new FfdError('target.normals: bind with rest normals to get deformed normals');
      if (target.normals.length !== 3 * this.count) throw new FfdError(`target.normals: expected ${3 * this.count} numbers, got ${target.normals.length}`);
    }
    if (target.detJ && target.detJ.length !== this.count) throw new FfdError(`target.detJ: expected ${this.count} numbers, got ${target.detJ.length}`);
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
