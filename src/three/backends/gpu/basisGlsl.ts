import { binomialRow, type BasisKind } from '../../../core/index.js';
import { glslFloat } from './glslNumbers.js';

/**
 * GLSL for the weights of one lattice axis: `void ffdAxis<A>(float v, out int first, out float w[M],
 * out float dw[M])`, the shader twin of core AxisBasis.eval, with the same formulas in the same order.
 *
 * What `v` holds depends on the basis (see localAttribute.ts): s itself on a Bernstein axis, x = s·(n−1)
 * on a local one, encoded so that the shader's decisions (s < 0, s > 1, ⌊x⌋) are the core's float64 ones.
 * Node e of the axis is e itself on Bernstein (first = 0) and clamp(first + e, 0, n−1) on local bases.
 */
export function axisWeightsGlsl(axis: 'X' | 'Y' | 'Z', kind: BasisKind, n: number, periodic = false): string {
  const name = `ffdAxis${axis}`;
  // a periodic axis (a full turn, the B-spline only) has x = t·n and nodes taken mod n (by the caller)
  const last = periodic ? n : n - 1;
  const L = glslFloat(last);
  if (kind === 'bernstein') {
    const c = Array.from(binomialRow(last), glslFloat).join(', ');
    return `const float FFD_C${axis}[${n}] = float[${n}](${c});
void ${name}(float s, out int first, out float w[${n}], out float dw[${n}]) {
  first = 0;
  // beyond a face the field is constant (s clamped) and so has no derivative, as in the core
  bool flatField = false;
  if (s < 0.0) { s = 0.0; flatField = true; } else if (s > 1.0) { s = 1.0; flatField = true; }
  float r = 1.0 - s;
  float sp[${n}];
  float rp[${n + 1}];
  float p = 1.0;
  for (int a = 0; a < ${n}; a++) { sp[a] = p; p *= s; }
  p = 1.0;
  for (int a = ${last}; a >= 0; a--) { rp[a] = p; p *= r; }
  rp[${n}] = 0.0;
  for (int a = 0; a < ${n}; a++) {
    w[a] = FFD_C${axis}[a] * sp[a] * rp[a];
    float up = a > 0 ? float(a) * sp[max(a - 1, 0)] * rp[a] : 0.0;
    float down = a < ${last} ? float(${last} - a) * sp[a] * rp[a + 1] : 0.0;
    dw[a] = flatField ? 0.0 : FFD_C${axis}[a] * (up - down);
  }
}
`;
  }
  const m = kind === 'linear' ? 2 : 4;
  const head = `void ${name}(float x, out int first, out float w[${m}], out float dw[${m}]) {
  float cell = floor(x);
  float f = x - cell;
${periodic
    // t in [0, 1) (the encoder keeps ⌊x⌋ ≤ n − 1): first ≥ −1, so (first + e + n) mod n is never negative
    ? `  first = int(clamp(cell, 0.0, ${glslFloat(n - 1)})) - 1;\n`
    : `  // far outside (extend mode) every node clamps to an end node anyway; keep the int conversion in range
  first = int(clamp(cell, -4.0, ${glslFloat(last + 4)}))${kind === 'linear' ? '' : ' - 1'};
`}`;
  if (kind === 'linear') {
    return `${head}  w[0] = 1.0 - f; w[1] = f;
  dw[0] = -${L}; dw[1] = ${L};
}
`;
  }
  if (kind === 'bspline') {
    return `${head}  float f2 = f * f, f3 = f2 * f, g = 1.0 - f;
  w[0] = (g * g * g) / 6.0;
  w[1] = (3.0 * f3 - 6.0 * f2 + 4.0) / 6.0;
  w[2] = (-3.0 * f3 + 3.0 * f2 + 3.0 * f + 1.0) / 6.0;
  w[3] = f3 / 6.0;
  dw[0] = (-0.5 * g * g) * ${L};
  dw[1] = (1.5 * f2 - 2.0 * f) * ${L};
  dw[2] = (-1.5 * f2 + f + 0.5) * ${L};
  dw[3] = 0.5 * f2 * ${L};
}
`;
  }
  return `${head}  float f2 = f * f, f3 = f2 * f;
  w[0] = (-f3 + 2.0 * f2 - f) / 2.0;
  w[1] = (3.0 * f3 - 5.0 * f2 + 2.0) / 2.0;
  w[2] = (-3.0 * f3 + 4.0 * f2 + f) / 2.0;
  w[3] = (f3 - f2) / 2.0;
  dw[0] = ((-3.0 * f2 + 4.0 * f - 1.0) / 2.0) * ${L};
  dw[1] = ((9.0 * f2 - 10.0 * f) / 2.0) * ${L};
  dw[2] = ((-9.0 * f2 + 8.0 * f + 1.0) / 2.0) * ${L};
  dw[3] = ((3.0 * f2 - 2.0 * f) / 2.0) * ${L};
}
`;
}

/** Entries per axis evaluation: the core's AxisBasis.m. */
export function axisEntries(kind: BasisKind, n: number): number {
  return kind === 'bernstein' ? n : kind === 'linear' ? 2 : 4;
}
