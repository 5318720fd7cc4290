import type { DeformTarget } from './deformTarget.js';

/**
 * For a point whose Jacobian has columns a, b, c: det J = a·(b×c), and the deformed normal
 * n' = cof(J)·n = n₀(b×c) + n₁(c×a) + n₂(a×b) (= det J · J⁻ᵀ n), normalised, from the rest normal n.
 * Writes whichever of target.detJ / target.normals exist.
 */
export function writeCofactorNormal(p: number, a0: number, a1: number, a2: number, b0: number, b1: number, b2: number,
  c0: number, c1: number, c2: number, restNormals: Float64Array | undefined, target: DeformTarget): void {
  const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
  if (target.detJ) target.detJ[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
  const nrm = target.normals;
  if (!nrm || !restNormals) return;
  const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
  const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
  const p3 = 3 * p;
  const n0 = restNormals[p3], n1 = restNormals[p3 + 1], n2 = restNormals[p3 + 2];
  const x = n0 * bc0 + n1 * ca0 + n2 * ab0;
  const y = n0 * bc1 + n1 * ca1 + n2 * ab1;
  const z = n0 * bc2 + n1 * ca2 + n2 * ab2;
  const len = Math.sqrt(x * x + y * y + z * z);
  const inv = len > 0 ? 1 / len : 0;
  nrm[p3] = x * inv; nrm[p3 + 1] = y * inv; nrm[p3 + 2] = z * inv;
}
