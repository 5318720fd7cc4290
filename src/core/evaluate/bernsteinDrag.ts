import type { DeformTarget } from '../deformTarget.js';
import type { Lattice } from '../lattice.js';
import { setPointDual, type DragKernel } from '../wasm/dragLayout.js';
import { dragPositionsReference, dragWithNormalsReference } from '../wasm/dragReference.js';
import { createDragKernel } from '../wasm/kernels.js';
import type { BoundPoints } from './boundPoints.js';

/** Past this, per-point weight tables are not built and the binding falls back to a full evaluation. */
const TABLE_BUDGET_BYTES = 256 * 1024 * 1024;

const EMPTY = new Float64Array(0);

/** Per-axis weight (and derivative) tables, node-major: row e of axis a at w[e·stride + p]. */
interface WeightTables {
  wx: Float32Array; wy: Float32Array; wz: Float32Array;
  dx: Float32Array | null; dy: Float32Array | null; dz: Float32Array | null;
}

/**
 * Writes each axis's weights (and derivatives, where given) of every bound point into dense
 * node-major tables with rows `stride` apart; zero for the points the lattice does not move; the
 * x tables times the point's scale c, where the binding has one.
 */
function fillWeightTables(points: BoundPoints, stride: number, t: WeightTables): void {
  const f = points.field, local = points.local, moving = points.moving, N = points.count;
  const axes = [[t.wx, t.dx, f.ix, f.wx, f.dx], [t.wy, t.dy, f.iy, f.wy, f.dy], [t.wz, t.dz, f.iz, f.wz, f.dz]] as const;
  const scale = points.scale;
  axes.forEach(([w, d, idx, ws, ds], axis) => {
    const basis = f.bases[axis], n = basis.n;
    for (let p = 0; p < N; p++) {
      const moves = moving[p] === 1;
      if (moves) basis.eval(local[3 * p + axis], idx, ws, d ? ds : null);
      // a scaled point (c·D) scales the x tables by c: every product w_i·w_j·w_k and its gradient scale with it
      const c = axis === 0 && scale ? scale[p] : 1;
      if (basis.isLocal) {
        // a local axis (a shaped lattice's): its m entries scattered into dense rows, zero elsewhere
        for (let e = 0; e < n; e++) { w[e * stride + p] = 0; if (d) d[e * stride + p] = 0; }
        if (moves) for (let e = 0; e < basis.m; e++) { w[idx[e] * stride + p] += c * ws[e]; if (d) d[idx[e] * stride + p] += c * ds[e]; }
        continue;
      }
      for (let e = 0; e < n; e++) {
        w[e * stride + p] = moves ? (c === 1 ? ws[e] : c * ws[e]) : 0;
        if (d) d[e * stride + p] = moves ? (c === 1 ? ds[e] : c * ds[e]) : 0;
      }
    }
  });
}

/**
 * The drag path of an all-Bernstein lattice (global support: one control point moves every point).
 * A step adds w_q(p)·Δd_q for each changed control point q, from per-axis weight tables built once
 * per binding (node-major, so one node's column is contiguous), and gives each point's world Jacobian
 * the rank-one update J += Δd ⊗ ∇w_q, so normals and det J stay exact without a full evaluation.
 * Float32 targets (the editor's) run on the f32x4 drag kernel, which keeps its own working copy of
 * positions, Jacobians and normals; float64 targets run the kernel's plain twin (dragReference.ts)
 * on the target's own arrays, in place. Holds only what it built (tables, the kernel); the bound
 * points, displacements and Jacobians come in as arguments.
 */
export class BernsteinDrag {
  /** Tables for the float64 path (rows of points.count). */
  private tables: WeightTables | undefined;
  /** Rest normals as 3 rows of points.count, for the float64 path. */
  private restNormalRows: Float64Array | undefined;
  /** The SIMD drag kernel and what it holds: nothing current, or the state after the last full evaluation. */
  private kernel: DragKernel | undefined;
  private loaded: 'none' | 'positions' | 'normals' = 'none';
  /**
   * The kernel's wx view when its tables (and rest normals, duals) were last filled, and whether
   * with derivatives: they depend only on the bound points, so a reload after a full evaluation
   * copies only positions and J, unless a reserve that grew replaced the views.
   */
  private filledView: Float32Array | undefined;
  private filledWithNormals = false;

  /** The target was rewritten by a full evaluation: the kernel's copy must be reloaded before the next step. */
  invalidate(): void {
    this.loaded = 'none';
  }

  /** Frees the tables and the kernel's memory. */
  dispose(): void {
    this.kernel?.dispose();
    this.kernel = undefined;
    this.filledView = undefined;
    this.tables = undefined;
    this.restNormalRows = undefined;
    this.loaded = 'none';
  }

  /**
   * One drag step: `list` changed from `applied` to `current` (displacements, 3 per control point);
   * `target` holds the result of the previous step and `jacobians` (9 rows of points.count, J's
   * columns) the Jacobians from the last full evaluation. Returns false past the memory budget.
   */
  apply(points: BoundPoints, lattice: Lattice, list: readonly number[], current: Float64Array, applied: Float64Array,
    target: DeformTarget, jacobians: Float32Array | undefined): boolean {
    const needJ = !!(target.normals || target.detJ);
    // c depending on X (falloff) adds w·Δd ⊗ ∇c to J, which the per-axis tables cannot hold
    if (needJ && points.scaleGradient) return false;
    if (target.positions instanceof Float32Array && this.dragWithKernel(points, lattice, list, current, applied, target, jacobians, needJ)) return true;
    // a shaped lattice's per-point ∂(s,t,u)/∂X lives only in the kernel's memory (float32 targets, binding.ts)
    if (needJ && points.shaped) return false;
    const t = this.weightTables(points, needJ);
    if (!t) return false;
    const N = points.count, m = points.field.dual, pos = target.positions;
    const rn = needJ ? this.restNormals(points) : EMPTY;
    for (let e = 0; e < list.length; e++) {
      const q = list[e];
      const [i, j, k] = lattice.ijk(q);
      const ex = current[3 * q] - applied[3 * q], ey = current[3 * q + 1] - applied[3 * q + 1], ez = current[3 * q + 2] - applied[3 * q + 2];
      if (!needJ) { dragPositionsReference(N, N, i, j, k, ex, ey, ez, t.wx, t.wy, t.wz, pos); continue; }
      dragWithNormalsReference(N, N, i, j, k, ex, ey, ez, m, e === list.length - 1 ? 1 : 0, t.wx, t.wy, t.wz, t.dx!, t.dy!, t.dz!,
        pos, jacobians!, rn, target.normals ?? EMPTY, target.detJ ?? EMPTY);
    }
    return true;
  }

  /**
   * The same drag step on the SIMD kernel, for float32 targets (the editor's): the kernel keeps its
   * own float32 working copy of positions, Jacobians and normals next to the weight tables, and the
   * result is copied into the target. A cylinder's or sphere's J updates take each point's
   * ∂(s,t,u)/∂X from the kernel's duals table. Returns false where the tables would not fit the budget.
   */
  private dragWithKernel(points: BoundPoints, lattice: Lattice, list: readonly number[], current: Float64Array, applied: Float64Array,
    target: DeformTarget, jacobians: Float32Array | undefined, needJ: boolean): boolean {
    const K = this.readyKernel(points, target, jacobians, needJ);
    if (!K) return false;
    const N = points.count, m = points.field.dual, shaped = points.shaped;
    for (let e = 0; e < list.length; e++) {
      const q = list[e];
      const [i, j, k] = lattice.ijk(q);
      const ex = current[3 * q] - applied[3 * q], ey = current[3 * q + 1] - applied[3 * q + 1], ez = current[3 * q + 2] - applied[3 * q + 2];
      if (!needJ) K.dragPositions(N, i, j, k, ex, ey, ez);
      else if (shaped) K.dragWithPointDuals(N, i, j, k, ex, ey, ez, e === list.length - 1 ? 1 : 0);
      else K.dragWithNormals(N, i, j, k, ex, ey, ez, m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], e === list.length - 1 ? 1 : 0);
    }
    target.positions.set(K.positions.subarray(0, 3 * N));
    if (target.normals) target.normals.set(K.normals.subarray(0, 3 * N));
    if (target.detJ) target.detJ.set(K.detJ.subarray(0, N));
    return true;
  }

  /** The drag kernel loaded with the target's current state (once per full evaluation), and the tables where not yet. */
  private readyKernel(points: BoundPoints, target: DeformTarget, jacobians: Float32Array | undefined, needJ: boolean): DragKernel | undefined {
    if (this.loaded === (needJ ? 'normals' : 'positions')) return this.kernel;
    const [bx, by, bz] = points.field.bases;
    const N = points.count, duals = needJ && points.shaped;
    const floats = N * ((bx.n + by.n + bz.n) * (needJ ? 2 : 1) + (needJ ? 19 : 3) + (duals ? 9 : 0));
    if (floats * 4 > TABLE_BUDGET_BYTES) return undefined;
    this.kernel ??= createDragKernel();
    const K = this.kernel.reserve(N, bx.n, by.n, bz.n, needJ, duals);
    const S = K.stride;
    if (this.filledView !== K.wx || (needJ && !this.filledWithNormals)) this.fillKernel(points, K, needJ, duals);
    K.positions.set(target.positions.subarray(0, 3 * N));
    if (needJ) {
      const J = jacobians!, KJ = K.J;
      for (let r = 0; r < 9; r++) KJ.set(J.subarray(r * N, (r + 1) * N), r * S);
    }
    this.loaded = needJ ? 'normals' : 'positions';
    return K;
  }

  /** What the kernel holds of the bound points: the weight tables, and with J the rest normals and (shaped) duals. */
  private fillKernel(points: BoundPoints, K: DragKernel, needJ: boolean, duals: boolean): void {
    const N = points.count, S = K.stride;
    fillWeightTables(points, S, needJ ? K : { wx: K.wx, wy: K.wy, wz: K.wz, dx: null, dy: null, dz: null });
    if (needJ) {
      const rn = points.restNormals, KN = K.restNormals;
      for (let p = 0; p < N; p++) for (let c = 0; c < 3; c++) KN[c * S + p] = rn ? rn[3 * p + c] : 0;
    }
    if (duals) {
      // each point's ∂(s,t,u)/∂X from its rest position (9 float32 a point, 36 bytes)
      const f = points.field, M = f.dualScratch, rest = points.rest, D = K.duals;
      for (let p = 0; p < N; p++) {
        f.shapedDual(rest[3 * p], rest[3 * p + 1], rest[3 * p + 2], M);
        setPointDual(D, p, M);
      }
    }
    this.filledView = K.wx;
    this.filledWithNormals = needJ;
  }

  /** Tables for the float64 path, built on its first step; undefined past the memory budget. */
  private weightTables(points: BoundPoints, withDerivatives: boolean): WeightTables | undefined {
    if (this.tables && (!withDerivatives || this.tables.dx)) return this.tables;
    const [bx, by, bz] = points.field.bases;
    const N = points.count;
    const floats = N * (bx.n + by.n + bz.n) * (withDerivatives ? 2 : 1);
    if (floats * 4 > TABLE_BUDGET_BYTES) return undefined;
    const make = (n: number) => new Float32Array(n * N);
    const d = withDerivatives;
    const t: WeightTables = { wx: make(bx.n), wy: make(by.n), wz: make(bz.n), dx: d ? make(bx.n) : null, dy: d ? make(by.n) : null, dz: d ? make(bz.n) : null };
    fillWeightTables(points, N, t);
    this.tables = t;
    return t;
  }

  /** The rest normals as 3 rows of points.count (zeros without rest normals: det J only). */
  private restNormals(points: BoundPoints): Float64Array {
    if (this.restNormalRows) return this.restNormalRows;
    const N = points.count, rn = points.restNormals;
    const rows = this.restNormalRows = new Float64Array(rn ? 3 * N : 0);
    if (rn) for (let p = 0; p < N; p++) for (let c = 0; c < 3; c++) rows[c * N + p] = rn[3 * p + c];
    return rows;
  }
}
