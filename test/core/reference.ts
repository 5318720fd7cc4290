// Plain, slow reference formulas written independently of src/core, for the tests and the bench.
import type { BasisKind, OutsideMode, Vec3 } from '../../src/core/index.js';

export function factorial(n: number): number {
  let r = 1;
  for (let i = 2; i <= n; i++) r *= i;
  return r;
}

/** The seed report's bernstein(n, i, u): factorials per call. */
export function seedBernstein(n: number, i: number, u: number): number {
  return (factorial(n) / (factorial(i) * factorial(n - i))) * Math.pow(u, i) * Math.pow(1 - u, n - i);
}

/** Centred uniform cubic B-spline. */
function cubicBSpline(x: number): number {
  const a = Math.abs(x);
  if (a < 1) return 2 / 3 - a * a + (a * a * a) / 2;
  if (a < 2) return Math.pow(2 - a, 3) / 6;
  return 0;
}

/** Catmull–Rom (cardinal, tension 1/2) kernel. */
function catmullRom(x: number): number {
  const a = Math.abs(x);
  if (a < 1) return 1.5 * a * a * a - 2.5 * a * a + 1;
  if (a < 2) return -0.5 * a * a * a + 2.5 * a * a - 4 * a + 2;
  return 0;
}

function hat(x: number): number {
  return Math.max(0, 1 - Math.abs(x));
}

/**
 * Weight of every node 0..n−1 at local coordinate s, from kernel definitions: node q gets
 * Σ K(x − q') over the unclamped nodes q' that clamp to q. Bernstein clamps s to [0,1].
 */
export function referenceWeights(kind: BasisKind, n: number, s: number): number[] {
  const w = new Array<number>(n).fill(0);
  if (kind === 'bernstein') {
    const c = Math.min(1, Math.max(0, s));
    for (let i = 0; i < n; i++) w[i] = seedBernstein(n - 1, i, c);
    return w;
  }
  const x = s * (n - 1);
  const kernel = kind === 'bspline' ? cubicBSpline : kind === 'catmull-rom' ? catmullRom : hat;
  const cell = Math.floor(x);
  const nodes = kind === 'linear' ? [cell, cell + 1] : [cell - 1, cell, cell + 1, cell + 2];
  for (const q of nodes) w[Math.min(n - 1, Math.max(0, q))] += kernel(x - q);
  return w;
}

export interface PlainLattice {
  origin: Vec3; axes: [Vec3, Vec3, Vec3]; counts: Vec3; basis: [BasisKind, BasisKind, BasisKind]; outside: OutsideMode; points: ArrayLike<number>;
}

function cross(a: Vec3, b: Vec3): Vec3 { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function dot(a: Vec3, b: Vec3): number { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/** The seed's world2local, literally: s = (T×U)·(X−X0) / ((T×U)·S), and so on. */
export function seedLocal(l: PlainLattice, X: Vec3): Vec3 {
  const [S, T, U] = l.axes;
  const v: Vec3 = [X[0] - l.origin[0], X[1] - l.origin[1], X[2] - l.origin[2]];
  return [dot(cross(T, U), v) / dot(cross(T, U), S), dot(cross(S, U), v) / dot(cross(S, U), T), dot(cross(S, T), v) / dot(cross(S, T), U)];
}

export function restPoint(l: PlainLattice, i: number, j: number, k: number): Vec3 {
  const [nx, ny, nz] = l.counts;
  const [S, T, U] = l.axes;
  const a = i / (nx - 1), b = j / (ny - 1), c = k / (nz - 1);
  return [0, 1, 2].map((d) => l.origin[d] + a * S[d] + b * T[d] + c * U[d]) as Vec3;
}

/** X' = X + Σ w_i w_j w_k (P − P⁰), triple loop over all control points. */
export function referenceDeform(l: PlainLattice, X: Vec3): Vec3 {
  const [s, t, u] = seedLocal(l, X);
  const tol = 1e-9;
  const inside = [s, t, u].every((v) => v >= -tol && v <= 1 + tol);
  if (!inside && l.outside === 'keep') return [...X];
  const [nx, ny, nz] = l.counts;
  const ws = referenceWeights(l.basis[0], nx, s), wt = referenceWeights(l.basis[1], ny, t), wu = referenceWeights(l.basis[2], nz, u);
  const out: Vec3 = [...X];
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    const q = (i * ny + j) * nz + k;
    const P0 = restPoint(l, i, j, k);
    const w = ws[i] * wt[j] * wu[k];
    for (let d = 0; d < 3; d++) out[d] += w * (l.points[3 * q + d] - P0[d]);
  }
  return out;
}

/** The seed's evalLocal: Σ B_i(s) B_j(t) B_k(u) P_ijk over the deformed points (Bernstein, inside only). */
export function seedEvalLocal(l: PlainLattice, s: number, t: number, u: number): Vec3 {
  const [nx, ny, nz] = l.counts;
  const out: Vec3 = [0, 0, 0];
  for (let i = 0; i < nx; i++) {
    const p1: Vec3 = [0, 0, 0];
    for (let j = 0; j < ny; j++) {
      const p2: Vec3 = [0, 0, 0];
      for (let k = 0; k < nz; k++) {
        const q = (i * ny + j) * nz + k;
        const b = seedBernstein(nz - 1, k, u);
        for (let d = 0; d < 3; d++) p2[d] += b * l.points[3 * q + d];
      }
      const b = seedBernstein(ny - 1, j, t);
      for (let d = 0; d < 3; d++) p1[d] += b * p2[d];
    }
    const b = seedBernstein(nx - 1, i, s);
    for (let d = 0; d < 3; d++) out[d] += b * p1[d];
  }
  return out;
}
