/**
 * The basis weights the tensor kernels compute themselves, in plain JS: the twin's (and the wasm
 * wrapper's binomial row). They live with the kernels so that the kernels import nothing from the
 * rest of the core; each is the same arithmetic, operation for operation, as core/basis.ts
 * (AxisBasis.evalStrided / eval), which the kernel tests check bit for bit.
 */

/** C(d, i) for i in 0..d into out[0..d], by the recurrence of basis.ts binomialRow (the same roundings). */
export function binomialInto<T extends Float64Array>(out: T, d: number): T {
  out[0] = 1;
  for (let i = 1; i <= d; i++) out[i] = (out[i - 1] * (d - i + 1)) / i;
  return out;
}

/**
 * Cubic weights (kind 0 = Bernstein with 4 points, 1 = uniform B-spline, 2 = Catmull–Rom; last = n − 1)
 * at coordinate s, written strided: w[offset + e·stride] for e in 0..3, and their derivatives d/ds
 * into dw likewise when given.
 */
export function cubicWeightsReference(kind: number, last: number, s: number, w: Float64Array, dw: Float64Array | null,
  offset: number, stride: number): void {
  const o0 = offset, o1 = offset + stride, o2 = offset + 2 * stride, o3 = offset + 3 * stride;
  if (kind === 0) {
    let flat = false;
    if (s < 0) { s = 0; flat = true; } else if (s > 1) { s = 1; flat = true; }
    const r = 1 - s, s2 = s * s, r2 = r * r;
    w[o0] = r2 * r; w[o1] = 3 * s * r2; w[o2] = 3 * s2 * r; w[o3] = s2 * s;
    if (dw) {
      if (flat) { dw[o0] = 0; dw[o1] = 0; dw[o2] = 0; dw[o3] = 0; }
      else { dw[o0] = -3 * r2; dw[o1] = 3 * r * (r - 2 * s); dw[o2] = 3 * s * (2 * r - s); dw[o3] = 3 * s2; }
    }
    return;
  }
  const x = s * last, f = x - Math.floor(x), f2 = f * f, f3 = f2 * f;
  if (kind === 1) {
    const g = 1 - f;
    w[o0] = (g * g * g) / 6; w[o1] = (3 * f3 - 6 * f2 + 4) / 6;
    w[o2] = (-3 * f3 + 3 * f2 + 3 * f + 1) / 6; w[o3] = f3 / 6;
    if (dw) {
      dw[o0] = -0.5 * g * g * last; dw[o1] = (1.5 * f2 - 2 * f) * last;
      dw[o2] = (-1.5 * f2 + f + 0.5) * last; dw[o3] = 0.5 * f2 * last;
    }
    return;
  }
  w[o0] = (-f3 + 2 * f2 - f) / 2; w[o1] = (3 * f3 - 5 * f2 + 2) / 2;
  w[o2] = (-3 * f3 + 4 * f2 + f) / 2; w[o3] = (f3 - f2) / 2;
  if (dw) {
    dw[o0] = ((-3 * f2 + 4 * f - 1) / 2) * last; dw[o1] = ((9 * f2 - 10 * f) / 2) * last;
    dw[o2] = ((-9 * f2 + 8 * f + 1) / 2) * last; dw[o3] = ((3 * f2 - 2 * f) / 2) * last;
  }
}

/**
 * Bernstein weights of degree d (d + 1 rows) at s clamped to [0, 1], written strided: w[a] =
 * (C[a]·s^a)·r^(d−a), r = 1 − s, with the powers by repeated multiplication. `binom` holds C(d, ·);
 * `rPow` is scratch of d + 1 numbers.
 */
export function bernsteinWeightsReference(d: number, binom: Float64Array, rPow: Float64Array, s: number,
  w: Float64Array, offset: number, stride: number): void {
  if (s < 0) s = 0; else if (s > 1) s = 1;
  const r = 1 - s;
  let p = 1;
  for (let a = d; a >= 0; a--) { rPow[a] = p; p *= r; }
  p = 1;
  for (let a = 0; a <= d; a++) { w[offset + a * stride] = binom[a] * p * rPow[a]; p *= s; }
}
