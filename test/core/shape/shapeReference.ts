// Plain reference formulas for cylindrical and spherical lattices, written apart from src/core: the
// uniform cubic B-spline by its textbook formula, angles by atan2/acos, the tie of collapsed rings
// as a plain mean, and a triple loop over every control point.
import type { Lattice, Vec3 } from '../../../src/core/index.js';
import { referenceWeights, seedLocal } from '../reference.js';

/** The centred uniform cubic B-spline: (4 − 6x² + 3|x|³)/6 on |x| < 1, (2 − |x|)³/6 on 1 ≤ |x| < 2. */
export function cubicB(x: number): number {
  const a = Math.abs(x);
  if (a < 1) return (4 - 6 * a * a + 3 * a * a * a) / 6;
  if (a < 2) return ((2 - a) ** 3) / 6;
  return 0;
}

/** Periodic weights: node j (angle 2πj/n) gets Σ over whole turns m of B(t·n − j − m·n). */
export function periodicWeights(n: number, t: number): number[] {
  const w: number[] = [];
  for (let j = 0; j < n; j++) {
    let sum = 0;
    for (let m = -2; m <= 2; m++) sum += cubicB(t * n - j - m * n);
    w.push(sum);
  }
  return w;
}

/** (s, t, u) of a world point, from the frame's plain dual and the shape's textbook angles. */
export function referenceShapeLocal(l: Lattice, X: Vec3): Vec3 {
  const plainFrame = { origin: l.frame.origin, axes: l.frame.axes, counts: l.counts, basis: l.basis, outside: l.outside, points: l.points };
  const [a, b, c] = seedLocal(plainFrame, X);
  const shape = l.shape;
  if (shape.kind === 'box') return [a, b, c];
  const inner = shape.inner;
  let theta = Math.atan2(b, a);
  if (shape.kind === 'cylinder') {
    const full = shape.span === 2 * Math.PI;
    if (full ? theta < 0 : theta < shape.span / 2 - Math.PI) theta += 2 * Math.PI;
    return [(Math.hypot(a, b) - inner) / (1 - inner), theta / shape.span, c];
  }
  if (theta < 0) theta += 2 * Math.PI;
  const r = Math.hypot(a, b, c);
  return [(r - inner) / (1 - inner), theta / (2 * Math.PI), r > 0 ? Math.acos(Math.max(-1, Math.min(1, c / r))) / Math.PI : 0];
}

/** The control points' displacements with every collapsed group (all rest points equal) replaced by its mean. */
function tiedDisplacements(l: Lattice): Float64Array {
  const d = new Float64Array(3 * l.count);
  for (let q = 0; q < l.count; q++) {
    const p = l.getPoint(q), r = l.restPoint(q);
    for (let c = 0; c < 3; c++) d[3 * q + c] = p[c] - r[c];
  }
  const [nx, ny, nz] = l.counts;
  const groups: number[][] = [];
  const ring = (i: number, k: number): number[] => Array.from({ length: ny }, (_, j) => l.index(i, j, k));
  if (l.shape.kind === 'cylinder' && l.shape.inner === 0) for (let k = 0; k < nz; k++) groups.push(ring(0, k));
  if (l.shape.kind === 'sphere') {
    if (l.shape.inner === 0) groups.push(Array.from({ length: ny * nz }, (_, e) => l.index(0, Math.floor(e / nz), e % nz)));
    for (let i = l.shape.inner === 0 ? 1 : 0; i < nx; i++) { groups.push(ring(i, 0)); groups.push(ring(i, nz - 1)); }
  }
  for (const g of groups) for (let c = 0; c < 3; c++) {
    const mean = g.reduce((acc, q) => acc + d[3 * q + c], 0) / g.length;
    for (const q of g) d[3 * q + c] = mean;
  }
  return d;
}

/** X' = X + Σ w_i(s) w_j(t) w_k(u) d_ijk over every control point (inside points; outside as 'extend'). */
export function referenceShapeDeform(l: Lattice, X: Vec3): Vec3 {
  const [s, t, u] = referenceShapeLocal(l, X);
  const [nx, ny, nz] = l.counts;
  const periodic = l.shape.kind === 'sphere' || (l.shape.kind === 'cylinder' && l.shape.span === 2 * Math.PI);
  const ws = referenceWeights(l.basis[0], nx, s);
  const wt = periodic ? periodicWeights(ny, t) : referenceWeights(l.basis[1], ny, t);
  const wu = referenceWeights(l.basis[2], nz, u);
  const d = tiedDisplacements(l);
  const out: Vec3 = [...X];
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    const w = ws[i] * wt[j] * wu[k], q = 3 * ((i * ny + j) * nz + k);
    for (let c = 0; c < 3; c++) out[c] += w * d[q + c];
  }
  return out;
}
