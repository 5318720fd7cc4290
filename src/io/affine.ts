// Affine maps from glTF node matrices (column-major 4x4): points, their inverse, and normals.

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

export function isIdentityAffine(a: Affine): boolean {
  const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  return a.m.every((v, i) => v === I[i]) && a.t.every((v) => v === 0);
}

export function sameAffine(a: Affine, b: Affine): boolean {
  return a.m.every((v, i) => v === b.m[i]) && a.t.every((v, i) => v === b.t[i]);
}

/** Inverse of the 3x3 linear part, or null when it is singular (a zero scale). */
export function invertLinear(m: Float64Array): Float64Array | null {
  const [a, b, c, d, e, f, g, h, i] = m; // columns (a b c), (d e f), (g h i)
  const A = e * i - f * h, B = f * g - d * i, C = d * h - e * g;
  const det = a * A + b * B + c * C;
  if (!Number.isFinite(det) || Math.abs(det) < 1e-300) return null;
  const s = 1 / det;
  return Float64Array.of(
    A * s, (c * h - b * i) * s, (b * f - c * e) * s,
    B * s, (a * i - c * g) * s, (c * d - a * f) * s,
    C * s, (b * g - a * h) * s, (a * e - b * d) * s,
  );
}

/** out[o..] = m · v[vo..] (+ t when given). */
export function applyLinear(m: ArrayLike<number>, v: ArrayLike<number>, vo: number, out: Float64Array, o: number, t?: ArrayLike<number>): void {
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = m[0] * x + m[3] * y + m[6] * z + (t ? t[0] : 0);
  out[o + 1] = m[1] * x + m[4] * y + m[7] * z + (t ? t[1] : 0);
  out[o + 2] = m[2] * x + m[5] * y + m[8] * z + (t ? t[2] : 0);
}

/** out[o..] = mᵀ · v[vo..]. */
export function applyTransposed(m: ArrayLike<number>, v: ArrayLike<number>, vo: number, out: Float64Array, o: number): void {
  const x = v[vo], y = v[vo + 1], z = v[vo + 2];
  out[o] = m[0] * x + m[1] * y + m[2] * z;
  out[o + 1] = m[3] * x + m[4] * y + m[5] * z;
  out[o + 2] = m[6] * x + m[7] * y + m[8] * z;
}
