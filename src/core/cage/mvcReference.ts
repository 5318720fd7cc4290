// Mean value coordinates for a closed triangle mesh, written straight from the pseudo-code of Ju,
// Schaefer and Warren, "Mean Value Coordinates for Closed Triangular Meshes" (SIGGRAPH 2005),
// section 3.3 (the robust form: θ from arcsin of half the chord, the on-face and coplanar cases).
// Slow and allocating on purpose: the reference the fast path (mvcKernel.ts) is tested against.
import type { Vec3 } from '../types.js';
import type { Cage } from './cage.js';
import { cageDiagonal } from './cage.js';

/** The paper's ε: angles (radians) and, times the cage diagonal, distances. */
export const MVC_EPSILON = 1e-10;

/** The normalised mean value coordinates of `x`: one weight per cage vertex, summing to 1. */
export function mvcWeightsReference(cage: Cage, x: Vec3): Float64Array {
  const { vertices, triangles } = cage;
  const n = vertices.length / 3;
  const weights = new Float64Array(n);
  const eps = MVC_EPSILON;
  const d: number[] = [], u: Vec3[] = [];
  for (let j = 0; j < n; j++) {
    const p: Vec3 = [vertices[3 * j], vertices[3 * j + 1], vertices[3 * j + 2]];
    d[j] = norm(sub(p, x));
    if (d[j] < eps * cageDiagonal(vertices)) { weights[j] = 1; return weights; } // x at vertex j
    u[j] = scale(sub(p, x), 1 / d[j]);
  }
  let total = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    const idx = [triangles[t], triangles[t + 1], triangles[t + 2]];
    const theta = [0, 1, 2].map((i) => 2 * Math.asin(Math.min(1, norm(sub(u[idx[(i + 1) % 3]], u[idx[(i + 2) % 3]])) / 2)));
    const h = (theta[0] + theta[1] + theta[2]) / 2;
    if (Math.PI - h < eps) {
      // x lies on t: 2D barycentric coordinates
      weights.fill(0);
      const w = [0, 1, 2].map((i) => Math.sin(theta[i]) * d[idx[(i + 2) % 3]] * d[idx[(i + 1) % 3]]);
      const sum = w[0] + w[1] + w[2];
      for (let i = 0; i < 3; i++) weights[idx[i]] = w[i] / sum;
      return weights;
    }
    const c = [0, 1, 2].map((i) => (2 * Math.sin(h) * Math.sin(h - theta[i])) / (Math.sin(theta[(i + 1) % 3]) * Math.sin(theta[(i + 2) % 3])) - 1);
    const sign = Math.sign(det(u[idx[0]], u[idx[1]], u[idx[2]]));
    const s = c.map((ci) => sign * Math.sqrt(Math.max(0, 1 - ci * ci)));
    if (s.some((si) => Math.abs(si) <= eps)) continue; // x lies outside t in its plane: t adds nothing
    for (let i = 0; i < 3; i++) {
      const next = (i + 1) % 3, prev = (i + 2) % 3;
      const w = (theta[i] - c[next] * theta[prev] - c[prev] * theta[next]) / (d[idx[i]] * Math.sin(theta[next]) * s[prev]);
      weights[idx[i]] += w;
      total += w;
    }
  }
  for (let j = 0; j < n; j++) weights[j] /= total;
  return weights;
}

/** Σ_j w_j(x) posed_j: where `x` goes when the cage moves from rest to `posed`. */
export function mvcDeformReference(cage: Cage, posed: ArrayLike<number>, x: Vec3): Vec3 {
  const w = mvcWeightsReference(cage, x);
  const out: Vec3 = [0, 0, 0];
  for (let j = 0; j < w.length; j++) for (let a = 0; a < 3; a++) out[a] += w[j] * posed[3 * j + a];
  return out;
}

function sub(a: Vec3, b: Vec3): Vec3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function scale(a: Vec3, s: number): Vec3 { return [a[0] * s, a[1] * s, a[2] * s]; }
function norm(a: Vec3): number { return Math.hypot(a[0], a[1], a[2]); }
function det(a: Vec3, b: Vec3, c: Vec3): number {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
