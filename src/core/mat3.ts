/**
 * 3×3 matrices in the gl-matrix manner: plain functions over 9-element arrays, output argument
 * first, no allocation, `out` may alias an input.
 *
 * Layout: row-major, a[3·r + c] (the core's convention: `dualRows`, `Lattice.jacobian`). determinant,
 * adjugate, invert and transpose do not depend on the layout (they commute with transposition), so
 * column-major callers (glTF matrices in src/io) use them as they are; for a column-major matrix
 * `transformTransposed*` is the ordinary product m·v and `multiply(out, b, a)` is a·b.
 */

/** Anything indexable as a 3×3 matrix (9 numbers). */
export type Mat3Like = ArrayLike<number>;
/** A writable 3×3 matrix. */
export type Mat3Out = { [index: number]: number; readonly length: number };

/** A new identity matrix (the one allocating function: call it outside hot loops). */
export function create(): Float64Array {
  return Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
}

export function identity<T extends Mat3Out>(out: T): T {
  out[0] = 1; out[1] = 0; out[2] = 0;
  out[3] = 0; out[4] = 1; out[5] = 0;
  out[6] = 0; out[7] = 0; out[8] = 1;
  return out;
}

export function copy<T extends Mat3Out>(out: T, a: Mat3Like): T {
  for (let i = 0; i < 9; i++) out[i] = a[i];
  return out;
}

/** The matrix whose columns are a, b, c (row-major storage). */
export function fromColumns<T extends Mat3Out>(out: T, a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): T {
  out[0] = a[0]; out[1] = b[0]; out[2] = c[0];
  out[3] = a[1]; out[4] = b[1]; out[5] = c[1];
  out[6] = a[2]; out[7] = b[2]; out[8] = c[2];
  return out;
}

export function determinant(a: Mat3Like): number {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  return a00 * (a22 * a11 - a12 * a21) + a01 * (a12 * a20 - a22 * a10) + a02 * (a21 * a10 - a11 * a20);
}

/** out = adj(a), the transposed cofactor matrix: a·adj(a) = adj(a)·a = det(a)·I. */
export function adjugate<T extends Mat3Out>(out: T, a: Mat3Like): T {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  out[0] = a11 * a22 - a12 * a21;
  out[1] = a02 * a21 - a01 * a22;
  out[2] = a01 * a12 - a02 * a11;
  out[3] = a12 * a20 - a10 * a22;
  out[4] = a00 * a22 - a02 * a20;
  out[5] = a02 * a10 - a00 * a12;
  out[6] = a10 * a21 - a11 * a20;
  out[7] = a01 * a20 - a00 * a21;
  out[8] = a00 * a11 - a01 * a10;
  return out;
}

/** out = a⁻¹, or null (out untouched) when a is singular or not finite. */
export function invert<T extends Mat3Out>(out: T, a: Mat3Like): T | null {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  const b01 = a22 * a11 - a12 * a21, b11 = a12 * a20 - a22 * a10, b21 = a21 * a10 - a11 * a20;
  const det = a00 * b01 + a01 * b11 + a02 * b21;
  if (det === 0 || !Number.isFinite(det)) return null;
  const s = 1 / det;
  out[0] = b01 * s;
  out[1] = (a02 * a21 - a22 * a01) * s;
  out[2] = (a12 * a01 - a02 * a11) * s;
  out[3] = b11 * s;
  out[4] = (a22 * a00 - a02 * a20) * s;
  out[5] = (a02 * a10 - a12 * a00) * s;
  out[6] = b21 * s;
  out[7] = (a01 * a20 - a21 * a00) * s;
  out[8] = (a11 * a00 - a01 * a10) * s;
  return out;
}

export function transpose<T extends Mat3Out>(out: T, a: Mat3Like): T {
  const a01 = a[1], a02 = a[2], a12 = a[5];
  out[0] = a[0]; out[1] = a[3]; out[2] = a[6];
  out[3] = a01; out[4] = a[4]; out[5] = a[7];
  out[6] = a02; out[7] = a12; out[8] = a[8];
  return out;
}

/** out = a·b. */
export function multiply<T extends Mat3Out>(out: T, a: Mat3Like, b: Mat3Like): T {
  const a00 = a[0], a01 = a[1], a02 = a[2], a10 = a[3], a11 = a[4], a12 = a[5], a20 = a[6], a21 = a[7], a22 = a[8];
  const b00 = b[0], b01 = b[1], b02 = b[2], b10 = b[3], b11 = b[4], b12 = b[5], b20 = b[6], b21 = b[7], b22 = b[8];
  out[0] = a00 * b00 + a01 * b10 + a02 * b20;
  out[1] = a00 * b01 + a01 * b11 + a02 * b21;
  out[2] = a00 * b02 + a01 * b12 + a02 * b22;
  out[3] = a10 * b00 + a11 * b10 + a12 * b20;
  out[4] = a10 * b01 + a11 * b11 + a12 * b21;
  out[5] = a10 * b02 + a11 * b12 + a12 * b22;
  out[6] = a20 * b00 + a21 * b10 + a22 * b20;
  out[7] = a20 * b01 + a21 * b11 + a22 * b21;
  out[8] = a20 * b02 + a21 * b12 + a22 * b22;
  return out;
}

/** out = m·v (v and out 3-vectors; may alias). */
export function transformVec3<T extends Mat3Out>(out: T, m: Mat3Like, v: ArrayLike<number>): T {
  return transformAt(out, 0, m, v, 0);
}

/** out[o..o+2] = m·v[vo..vo+2], for interleaved xyz arrays (may alias). */
export function transformAt<T extends Mat3Out>(out: T, o: number, m: Mat3Like, v: ArrayLike<number>, vo: number): T {
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = m[0] * x + m[1] * y + m[2] * z;
  out[o + 1] = m[3] * x + m[4] * y + m[5] * z;
  out[o + 2] = m[6] * x + m[7] * y + m[8] * z;
  return out;
}

/** out[o..o+2] = mᵀ·v[vo..vo+2] (may alias). */
export function transformTransposedAt<T extends Mat3Out>(out: T, o: number, m: Mat3Like, v: ArrayLike<number>, vo: number): T {
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = m[0] * x + m[3] * y + m[6] * z;
  out[o + 1] = m[1] * x + m[4] * y + m[7] * z;
  out[o + 2] = m[2] * x + m[5] * y + m[8] * z;
  return out;
}
