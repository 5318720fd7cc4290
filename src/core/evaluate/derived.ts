import { writeCofactorNormal } from '../cofactorNormal.js';
import type { DeformTarget } from '../deformTarget.js';
import type { OutputArray } from '../deformTarget.js';
import type { BoundPoints } from './boundPoints.js';

/**
 * Normals, det J (and kept Jacobians) of a chunk of P points, rows from.. of `index`, from the out
 * rows of the derivatives (`out`, rows `st` apart: float64, or float32 from the float32
 * contraction). From the local derivatives G = ∂D/∂(s,t,u): J = I + G·M with M = ∂(s,t,u)/∂X,
 * by columns a, b, c (with a scaled displacement c·D: I + c·G·M + D ⊗ ∇c); then writeCofactorNormal. `jacobians` (when given) keeps J's columns as
 * 9 rows of `points.count` (J[r·N + p], r = a0 a1 a2 b0 b1 b2 c0 c1 c2), for the drag path.
 */
export function writeDerived(points: BoundPoints, out: OutputArray, st: number, index: Int32Array, from: number, P: number,
  jacobians: Float32Array | undefined, target: DeformTarget, rowRest?: Float64Array, rowStride = 0): void {
  const m = points.field.dual, N = points.count, J = jacobians;
  let m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5], m6 = m[6], m7 = m[7], m8 = m[8];
  // a cylinder or sphere: ∂(s,t,u)/∂X per point, from its rest position (rows `rowRest`, in row order: read in sequence)
  const field = points.field, M = points.shaped ? field.dualScratch : undefined;
  const rn = points.restNormals, nrm = target.normals, det = target.detJ;
  const sc = points.scale, g = points.scaleGradient;
  const o3 = 3 * st, o4 = 4 * st, o5 = 5 * st, o6 = 6 * st, o7 = 7 * st, o8 = 8 * st, o9 = 9 * st, o10 = 10 * st, o11 = 11 * st;
  for (let e = 0; e < P; e++) {
    const p = index[from + e];
    if (M) {
      const r = from + e;
      if (rowRest) field.shapedDual(rowRest[r], rowRest[rowStride + r], rowRest[2 * rowStride + r], M);
      else field.shapedDual(points.rest[3 * p], points.rest[3 * p + 1], points.rest[3 * p + 2], M);
      m0 = M[0]; m1 = M[1]; m2 = M[2]; m3 = M[3]; m4 = M[4]; m5 = M[5]; m6 = M[6]; m7 = M[7]; m8 = M[8];
    }
    const sx = out[o3 + e], sy = out[o4 + e], sz = out[o5 + e];
    const tx = out[o6 + e], ty = out[o7 + e], tz = out[o8 + e];
    const ux = out[o9 + e], uy = out[o10 + e], uz = out[o11 + e];
    let a0 = 1 + sx * m0 + tx * m3 + ux * m6, a1 = sy * m0 + ty * m3 + uy * m6, a2 = sz * m0 + tz * m3 + uz * m6;
    let b0 = sx * m1 + tx * m4 + ux * m7, b1 = 1 + sy * m1 + ty * m4 + uy * m7, b2 = sz * m1 + tz * m4 + uz * m7;
    let c0 = sx * m2 + tx * m5 + ux * m8, c1 = sy * m2 + ty * m5 + uy * m8, c2 = 1 + sz * m2 + tz * m5 + uz * m8;
    if (sc) {
      // scaled displacement c·D: J = I + c·∂D/∂X (+ D ⊗ ∇c where c depends on X: the falloff)
      const c = sc[p];
      a0 = 1 + c * (a0 - 1); a1 *= c; a2 *= c; b0 *= c; b1 = 1 + c * (b1 - 1); b2 *= c; c0 *= c; c1 *= c; c2 = 1 + c * (c2 - 1);
      if (g) {
        const gx = g[3 * p], gy = g[3 * p + 1], gz = g[3 * p + 2];
        const Dx = out[e], Dy = out[st + e], Dz = out[2 * st + e];
        a0 += Dx * gx; a1 += Dy * gx; a2 += Dz * gx;
        b0 += Dx * gy; b1 += Dy * gy; b2 += Dz * gy;
        c0 += Dx * gz; c1 += Dy * gz; c2 += Dz * gz;
      }
    }
    if (J) {
      J[p] = a0; J[N + p] = a1; J[2 * N + p] = a2; J[3 * N + p] = b0; J[4 * N + p] = b1; J[5 * N + p] = b2;
      J[6 * N + p] = c0; J[7 * N + p] = c1; J[8 * N + p] = c2;
    }
    writeCofactorNormal(p, a0, a1, a2, b0, b1, b2, c0, c1, c2, rn, nrm, det);
  }
}

/** Rest state of point p (one the lattice does not move); its position only when `positions`. */
export function writeRest(points: BoundPoints, p: number, target: DeformTarget, positions: boolean, jacobians: Float32Array | undefined): void {
  const p3 = 3 * p, rest = points.rest, pos = target.positions;
  if (positions) { pos[p3] = rest[p3]; pos[p3 + 1] = rest[p3 + 1]; pos[p3 + 2] = rest[p3 + 2]; }
  const rn = points.restNormals, nrm = target.normals;
  if (nrm && rn) {
    const x = rn[p3], y = rn[p3 + 1], z = rn[p3 + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    const inv = len > 0 ? 1 / len : 0;
    nrm[p3] = x * inv; nrm[p3 + 1] = y * inv; nrm[p3 + 2] = z * inv;
  }
  if (target.detJ) target.detJ[p] = 1;
  const J = jacobians;
  if (J) {
    const N = points.count;
    for (let r = 0; r < 9; r++) J[r * N + p] = r % 4 === 0 ? 1 : 0;
  }
}
