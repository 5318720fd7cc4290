import type { OutputArray } from './deformTarget.js';

/**
 * For a point whose Jacobian J has columns a, b, c: det J = a·(b×c), and the deformed normal
 * n' = cof(J)·n = adj(J)ᵀ·n = n₀(b×c) + n₁(c×a) + n₂(a×b) (= det J · J⁻ᵀ n), normalised (0 where
 * n' = 0), from the rest normal n = restNormals[3p..]. Writes detJ[p] and normals[3p..] where given.
 *
 * This is mat3's `determinant` and `adjugate` unrolled on scalars: it runs once per point in the
 * evaluation loops, where a 9-number scratch matrix would cost loads and stores the registers
 * avoid (the tests check it against mat3).
 */
export function writeCofactorNormal(p: number, a0: number, a1: number, a2: number, b0: number, b1: number, b2: number,
  c0: number, c1: number, c2: number, restNormals: Float64Array | undefined, normals: OutputArray | undefined,
  detJ: OutputArray | undefined): void {
  const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
  if (detJ) detJ[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
  if (!normals || !restNormals) return;
  const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
  const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
  const p3 = 3 * p;
  const n0 = restNormals[p3], n1 = restNormals[p3 + 1], n2 = restNormals[p3 + 2];
  const x = n0 * bc0 + n1 * ca0 + n2 * ab0;
  const y = n0 * bc1 + n1 * ca1 + n2 * ab1;
  const z = n0 * bc2 + n1 * ca2 + n2 * ab2;
  const len = Math.sqrt(x * x + y * y + z * z);
  const inv = len > 0 ? 1 / len : 0;
  normals[p3] = x * inv; normals[p3 + 1] = y * inv; normals[p3 + 2] = z * inv;
}
