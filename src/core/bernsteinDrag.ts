import type { AxisBasis } from './basis.js';
import { writeCofactorNormal } from './cofactorNormal.js';
import type { DeformTarget } from './deformTarget.js';
import type { FieldEvaluator } from './fieldEvaluator.js';
import type { Lattice } from './lattice.js';
import { createDragKernel, type DragKernel } from './wasm/DragKernels.js';

/** Past this, per-point weight tables are not built and the binding falls back to a full evaluation. */
const TABLE_BUDGET_BYTES = 256 * 1024 * 1024;

interface WeightTables {
  wx: Float32Array; wy: Float32Array; wz: Float32Array;
  dx?: Float32Array; dy?: Float32Array; dz?: Float32Array;
}

/**
 * The drag path of an all-Bernstein lattice (global support: one control point moves every point).
 * A step adds w_q(p)·Δd_q for each changed control point q, from per-axis weight tables built once
 * per binding (node-major, so one node's column is contiguous), and gives each point's world Jacobian
 * the rank-one update J += Δd ⊗ ∇w_q, so normals and det J stay exact without a full evaluation.
 * Float32 targets (the editor's) run on the f32x4 drag kernel, which keeps its own working copy of
 * positions, Jacobians and normals; float64 targets run the same arithmetic in JS, in place.
 */
export class BernsteinDrag {
  private readonly count: number;
  private tables: WeightTables | undefined;
  /** The SIMD drag kernel and what it holds: nothing current, or the state after the last full evaluation. */
  private dragKernel: DragKernel | undefined;
  private dragLoaded: 'none' | 'positions' | 'normals' = 'none';
  // the binding's state for the call in progress
  private current: Float64Array = new Float64Array(0);
  private applied: Float64Array = new Float64Array(0);
  private jacobians: Float32Array | undefined;

  constructor(private readonly field: FieldEvaluator, private readonly local: Float64Array,
    private readonly moving: Uint8Array, private readonly restNormals: Float64Array | undefined) {
    this.count = moving.length;
  }

  /** The target was rewritten by a full evaluation: the kernel's copy must be reloaded before the next step. */
  invalidate(): void {
    this.dragLoaded = 'none';
  }

  /**
   * One drag step: `list` changed from `applied` to `current` (displacements, 3 per control point);
   * `target` holds the result of the previous step and `jacobians` (9 per point, J's columns) the
   * binding's Jacobians from its last full evaluation. Returns false past the memory budget.
   */
  apply(lattice: Lattice, list: readonly number[], current: Float64Array, applied: Float64Array,
    target: DeformTarget, jacobians: Float32Array | undefined): boolean {
    this.current = current; this.applied = applied; this.jacobians = jacobians;
    const needJ = !!(target.normals || target.detJ);
    if (target.positions instanceof Float32Array && this.dragWithKernel(lattice, list, target, needJ)) return true;
    const tables = this.weightTables(needJ);
    if (!tables) return false;
    const J = needJ ? this.jacobians! : null;
    const { wx, wy, wz, dx, dy, dz } = tables;
    const N = this.count;
    const m = this.field.dual;
    const pos = target.positions;
    for (const q of list) {
      const [i, j, k] = lattice.ijk(q);
      const ex = this.current[3 * q] - this.applied[3 * q];
      const ey = this.current[3 * q + 1] - this.applied[3 * q + 1];
      const ez = this.current[3 * q + 2] - this.applied[3 * q + 2];
      const ox = i * N, oy = j * N, oz = k * N;
      if (!J) {
        for (let p = 0; p < N; p++) {
          const w = wx[ox + p] * wy[oy + p] * wz[oz + p];
          const p3 = 3 * p;
          pos[p3] += w * ex; pos[p3 + 1] += w * ey; pos[p3 + 2] += w * ez;
        }
        continue;
      }
      const last = q === list[list.length - 1];
      // M = ∂(s,t,u)/∂X is loop-invariant: keep it in locals
      const m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
      const DX = dx!, DY = dy!, DZ = dz!;
      for (let p = 0; p < N; p++) {
        const a = wx[ox + p], b = wy[oy + p], c = wz[oz + p];
        const bc = b * c, w = a * bc;
        const p3 = 3 * p;
        pos[p3] += w * ex; pos[p3 + 1] += w * ey; pos[p3 + 2] += w * ez;
        // h = ∇_X w = Mᵀ (∂w/∂s, ∂w/∂t, ∂w/∂u)
        const gs = DX[ox + p] * bc, gt = a * DY[oy + p] * c, gu = a * b * DZ[oz + p];
        const h0 = gs * m0 + gt * m3 + gu * m6;
        const h1 = gs * m1 + gt * m4 + gu * m7;
        const h2 = gs * m2 + gt * m5 + gu * m8;
        const o = 9 * p;
        // column c of J gets Δd·h_c
        const a0 = J[o] + ex * h0, a1 = J[o + 1] + ey * h0, a2 = J[o + 2] + ez * h0;
        const b0 = J[o + 3] + ex * h1, b1 = J[o + 4] + ey * h1, b2 = J[o + 5] + ez * h1;
        const c0 = J[o + 6] + ex * h2, c1 = J[o + 7] + ey * h2, c2 = J[o + 8] + ez * h2;
        J[o] = a0; J[o + 1] = a1; J[o + 2] = a2; J[o + 3] = b0; J[o + 4] = b1; J[o + 5] = b2; J[o + 6] = c0; J[o + 7] = c1; J[o + 8] = c2;
        if (last) writeCofactorNormal(p, a0, a1, a2, b0, b1, b2, c0, c1, c2, this.restNormals, target);
      }
    }
    return true;
  }

  /**
   * The same drag step on the SIMD kernel, for float32 targets (the editor's): the kernel keeps its
   * own float32 working copy of positions, Jacobians and normals next to the weight tables, and the
   * result is copied into the target. Returns false where the tables would not fit the budget.
   */
  private dragWithKernel(lattice: Lattice, list: readonly number[], target: DeformTarget, needJ: boolean): boolean {
    const K = this.readyDragKernel(target, needJ);
    if (!K) return false;
    const N = this.count, m = this.field.dual;
    for (let e = 0; e < list.length; e++) {
      const q = list[e];
      const [i, j, k] = lattice.ijk(q);
      const ex = this.current[3 * q] - this.applied[3 * q];
      const ey = this.current[3 * q + 1] - this.applied[3 * q + 1];
      const ez = this.current[3 * q + 2] - this.applied[3 * q + 2];
      if (!needJ) K.dragPositions(N, i, j, k, ex, ey, ez);
      else K.dragWithNormals(N, i, j, k, ex, ey, ez, m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], e === list.length - 1 ? 1 : 0);
    }
    target.positions.set(K.positions.subarray(0, 3 * N));
    if (target.normals) target.normals.set(K.normals.subarray(0, 3 * N));
    if (target.detJ) target.detJ.set(K.detJ.subarray(0, N));
    return true;
  }

  /** The drag kernel loaded with this binding's tables and the target's current state (built once per full evaluation). */
  private readyDragKernel(target: DeformTarget, needJ: boolean): DragKernel | undefined {
    if (this.dragLoaded === (needJ ? 'normals' : 'positions')) return this.dragKernel;
    const [bx, by, bz] = this.field.bases;
    const N = this.count;
    const floats = N * ((bx.n + by.n + bz.n) * (needJ ? 2 : 1) + (needJ ? 19 : 3));
    if (floats * 4 > TABLE_BUDGET_BYTES) return undefined;
    this.dragKernel ??= createDragKernel();
    const K = this.dragKernel.reserve(N, bx.n, by.n, bz.n, needJ);
    const S = K.stride, f = this.field, local = this.local, moving = this.moving;
    const axes: [AxisBasis, Float32Array, Float32Array | null, Int32Array, Float64Array, Float64Array][] = [
      [bx, K.wx, needJ ? K.dx : null, f.ix, f.wx, f.dx], [by, K.wy, needJ ? K.dy : null, f.iy, f.wy, f.dy], [bz, K.wz, needJ ? K.dz : null, f.iz, f.wz, f.dz]];
    axes.forEach(([basis, w, d, idx, ws, ds], axis) => {
      for (let p = 0; p < N; p++) {
        if (moving[p]) basis.eval(local[3 * p + axis], idx, ws, d ? ds : null);
        for (let e = 0; e < basis.n; e++) {
          w[e * S + p] = moving[p] ? ws[e] : 0;
          if (d) d[e * S + p] = moving[p] ? ds[e] : 0;
        }
      }
    });
    K.positions.set(target.positions.subarray(0, 3 * N));
    if (needJ) {
      const J = this.jacobians!, KJ = K.J, rn = this.restNormals, KN = K.restNormals;
      for (let p = 0; p < N; p++) {
        for (let r = 0; r < 9; r++) KJ[r * S + p] = J[9 * p + r];
        for (let c = 0; c < 3; c++) KN[c * S + p] = rn ? rn[3 * p + c] : 0;
      }
    }
    this.dragLoaded = needJ ? 'normals' : 'positions';
    return K;
  }

  /**
   * Per-point Bernstein weights (and derivatives) per axis, node-major Float32Arrays; zero for points
   * the lattice does not move. Built on the first incremental update; undefined past the memory budget.
   */
  private weightTables(withDerivatives: boolean): WeightTables | undefined {
    if (this.tables && (!withDerivatives || this.tables.dx)) return this.tables;
    const [bx, by, bz] = this.field.bases;
    const N = this.count;
    const floats = N * (bx.n + by.n + bz.n) * (withDerivatives ? 2 : 1);
    if (floats * 4 > TABLE_BUDGET_BYTES) return undefined;
    const make = (n: number) => new Float32Array(n * N);
    const t: WeightTables = { wx: make(bx.n), wy: make(by.n), wz: make(bz.n) };
    if (withDerivatives) { t.dx = make(bx.n); t.dy = make(by.n); t.dz = make(bz.n); }
    const f = this.field;
    const axes: [AxisBasis, Float32Array, Float32Array | undefined, Int32Array, Float64Array, Float64Array][] = [
      [bx, t.wx, t.dx, f.ix, f.wx, f.dx], [by, t.wy, t.dy, f.iy, f.wy, f.dy], [bz, t.wz, t.dz, f.iz, f.wz, f.dz]];
    axes.forEach(([basis, w, d, idx, ws, ds], axis) => {
      for (let p = 0; p < N; p++) {
        if (!this.moving[p]) continue;
        basis.eval(this.local[3 * p + axis], idx, ws, d ? ds : null);
        for (let e = 0; e < basis.n; e++) {
          w[e * N + p] = ws[e];
          if (d) d[e * N + p] = ds[e];
        }
      }
    });
    this.tables = t;
    return t;
  }
}
