// The seed report's evaluator, written as plainly as the report does (factorial per basis call, a
// triple sum over all control points per vertex). The benchmark's baseline, not used by the library.
import type { Lattice, Vec3 } from '../src/core/index.js';

function fact(n: number): number {
  let res = 1;
  for (let i = n; i > 0; i--) res *= i;
  return res;
}

function bernstein(n: number, i: number, u: number): number {
  const coeff = fact(n) / (fact(i) * fact(n - i));
  return coeff * Math.pow(u, i) * Math.pow(1 - u, n - i);
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** evalWorld from the report: world → (s,t,u) by cross products, then Σ B B B P. Bernstein only. */
export function seedEvalWorld(lattice: Lattice, X: Vec3): Vec3 {
  const [S, T, U] = lattice.frame.axes;
  const v: Vec3 = [X[0] - lattice.frame.origin[0], X[1] - lattice.frame.origin[1], X[2] - lattice.frame.origin[2]];
  const c = [cross(T, U), cross(S, U), cross(S, T)];
  const e = [S, T, U];
  const local = c.map((ci, i) => (ci[0] * v[0] + ci[1] * v[1] + ci[2] * v[2]) / (ci[0] * e[i][0] + ci[1] * e[i][1] + ci[2] * e[i][2]));
  const [l, m, n] = lattice.counts.map((k) => k - 1);
  const out: Vec3 = [0, 0, 0];
  for (let i = 0; i <= l; i++) {
    const p1: Vec3 = [0, 0, 0];
    for (let j = 0; j <= m; j++) {
      const p2: Vec3 = [0, 0, 0];
      for (let k = 0; k <= n; k++) {
        const P = lattice.getPoint(lattice.index(i, j, k));
        const b = bernstein(n, k, local[2]);
        p2[0] += b * P[0]; p2[1] += b * P[1]; p2[2] += b * P[2];
      }
      const b = bernstein(m, j, local[1]);
      p1[0] += b * p2[0]; p1[1] += b * p2[1]; p1[2] += b * p2[2];
    }
    const b = bernstein(l, i, local[0]);
    out[0] += b * p1[0]; out[1] += b * p1[1]; out[2] += b * p1[2];
  }
  return out;
}
