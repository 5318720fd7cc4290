import type { FieldEvaluator } from '../fieldEvaluator.js';

type Floats = Float32Array | Float64Array;

/**
 * One drag step of a cylinder or sphere with normals or det J (dragWithNormalsReference's rank-one
 * update, with ∂(s,t,u)/∂X per point): pos += w·Δ and J += Δ ⊗ h, h = M(p)ᵀ(∂w/∂s, ∂w/∂t, ∂w/∂u)
 * with M(p) recomputed from the rest position (field.shapedDual), the weights from dense node-major
 * tables (rows N apart), J in SoA rows a0 a1 a2 b0 b1 b2 c0 c1 c2 (N apart); with writeOutputs, det J
 * and the normalised cofactor normal from the SoA rest normals (empty arrays are not written).
 */
export function dragShapedWithNormals(field: FieldEvaluator, rest: Float64Array, N: number, i: number, j: number, k: number,
  ex: number, ey: number, ez: number, writeOutputs: boolean,
  wx: Float32Array, wy: Float32Array, wz: Float32Array, dx: Float32Array, dy: Float32Array, dz: Float32Array,
  pos: Floats, J: Float32Array, restNormals: Float64Array, normals: Floats, detJ: Floats): void {
  const S = N, ox = i * S, oy = j * S, oz = k * S, M = field.dualScratch;
  const writeDet = writeOutputs && detJ.length > 0, writeNormals = writeOutputs && normals.length > 0;
  for (let p = 0; p < N; p++) {
    const a = wx[ox + p], b = wy[oy + p], c = wz[oz + p];
    const bc = b * c, w = a * bc, p3 = 3 * p;
    const gs = dx[ox + p] * bc, gt = a * dy[oy + p] * c, gu = a * b * dz[oz + p];
    // outside this node's support (half the points or more, on a local axis) J and the position stay;
    // the outputs are still written on the last pass, for the earlier passes' changes
    const moved = w !== 0 || gs !== 0 || gt !== 0 || gu !== 0;
    if (!moved && !writeOutputs) continue;
    let h0 = 0, h1 = 0, h2 = 0;
    if (moved) {
      pos[p3] += w * ex; pos[p3 + 1] += w * ey; pos[p3 + 2] += w * ez;
      field.shapedDual(rest[p3], rest[p3 + 1], rest[p3 + 2], M);
      h0 = gs * M[0] + gt * M[3] + gu * M[6]; h1 = gs * M[1] + gt * M[4] + gu * M[7]; h2 = gs * M[2] + gt * M[5] + gu * M[8];
    }
    const a0 = J[p] + ex * h0, a1 = J[S + p] + ey * h0, a2 = J[2 * S + p] + ez * h0;
    const b0 = J[3 * S + p] + ex * h1, b1 = J[4 * S + p] + ey * h1, b2 = J[5 * S + p] + ez * h1;
    const c0 = J[6 * S + p] + ex * h2, c1 = J[7 * S + p] + ey * h2, c2 = J[8 * S + p] + ez * h2;
    J[p] = a0; J[S + p] = a1; J[2 * S + p] = a2; J[3 * S + p] = b0; J[4 * S + p] = b1; J[5 * S + p] = b2;
    J[6 * S + p] = c0; J[7 * S + p] = c1; J[8 * S + p] = c2;
    if (!writeDet && !writeNormals) continue;
    const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
    if (writeDet) detJ[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
    if (!writeNormals) continue;
    const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
    const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
    const n0 = restNormals[p], n1 = restNormals[S + p], n2 = restNormals[2 * S + p];
    const x = n0 * bc0 + n1 * ca0 + n2 * ab0, y = n0 * bc1 + n1 * ca1 + n2 * ab1, z = n0 * bc2 + n1 * ca2 + n2 * ab2;
    const len = Math.sqrt(x * x + y * y + z * z), inv = len > 0 ? 1 / len : 0;
    normals[p3] = x * inv; normals[p3 + 1] = y * inv; normals[p3 + 2] = z * inv;
  }
}
