// Affine maps from glTF node matrices (column-major 4x4): points, their inverse, and normals.
import { determinant, invert, transformAt, transformTransposedAt } from '../core/mat3.js';

/** Column-major 3x3 linear part `m` and translation `t` of a 4x4 matrix. */
export interface Affine {
  readonly m: Float64Array; // 9
  readonly t: Float64Array; // 3
}

export function affineFromMat4(mat4: ArrayLike<number>): Affine {
  return {
    m: Float64Array.of(mat4[0], mat4[1], mat4[2], mat4[4], mat4[5], mat4[6], mat4[8], mat4[9], mat4[10]),
    t: Float64Array.of(mat4[12], mat4[13], mat4[14]),
  };
}

export function sameAffine(a: Affine, b: Affine): boolean {
  return a.m.every((v, i) => v === b.m[i]) && a.t.every((v, i) => v === b.t[i]);
}

/** Inverse of the 3x3 linear part, or null when it is singular (a zero scale). */
export function invertLinear(m: Float64Array): Float64Array | null {
  // inversion commutes with transposition: core/mat3 (row-major) inverts column-major matrices as well
  const det = determinant(m);
  if (!Number.isFinite(det) || Math.abs(det) < 1e-300) return null;
  return invert(new Float64Array(9), m);
}

/** out[o..] = m · v[vo..] (+ t when given), m column-major. */
export function applyLinear(m: ArrayLike<number>, v: ArrayLike<number>, vo: number, out: Float64Array, o: number, t?: ArrayLike<number>): void {
  // a column-major m read as row-major is mᵀ, so m·v is the transposed transform
  transformTransposedAt(out, o, m, v, vo);
  if (t) { out[o] += t[0]; out[o + 1] += t[1]; out[o + 2] += t[2]; }
}

/** out[o..] = mᵀ · v[vo..], m column-major. */
export function applyTransposed(m: ArrayLike<number>, v: ArrayLike<number>, vo: number, out: Float64Array, o: number): void {
  transformAt(out, o, m, v, vo);
}
