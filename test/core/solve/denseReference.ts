// A slow, plain reference for the direct-manipulation solve, built only from the public Lattice API:
// B is measured by moving one control point at a time and evaluating the lattice, and the solve is
// Gauss–Jordan elimination with partial pivoting on the normal equations.
import { Lattice, type Vec3 } from '../../../src/core/index.js';

/** B[c][q] = how far point c moves (in x) when control point q moves by one unit in x. */
export function measuredRows(lattice: Lattice, points: Vec3[]): number[][] {
  const probe = lattice.clone();
  const base = points.map((p) => probe.evaluate(p));
  const B = points.map(() => new Array<number>(lattice.count).fill(0));
  for (let q = 0; q < lattice.count; q++) {
    const p = probe.getPoint(q);
    probe.setPoint(q, [p[0] + 1, p[1], p[2]]);
    points.forEach((x, c) => { B[c][q] = probe.evaluate(x)[0] - base[c][0]; });
    probe.setPoint(q, p);
  }
  return B;
}

/** Solves M·X = R (M n×n, R n×k) by Gauss–Jordan with partial pivoting. */
export function gaussSolve(M: number[][], R: number[][]): number[][] {
  const n = M.length, k = R[0]?.length ?? 0;
  const a = M.map((row, i) => [...row, ...R[i]]);
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(a[r][col]) > Math.abs(a[pivot][col])) pivot = r;
    [a[col], a[pivot]] = [a[pivot], a[col]];
    const d = a[col][col];
    for (let c = 0; c < n + k; c++) a[col][c] /= d;
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = a[r][col];
      if (f !== 0) for (let c = 0; c < n + k; c++) a[r][c] -= f * a[col][c];
    }
  }
  return a.map((row) => row.slice(n));
}

/**
 * Reference ΔP (N×3) for constraint moves dX (m×3): over free points `free` with weights w (default 1),
 * constraint weights c (default 1), damping λ. Under-determined: W Bᵀ (C^½ B W Bᵀ C^½ + λ)⁻¹ C^½ ... written
 * as the two textbook forms, chosen by shape.
 */
export function referenceSolve(B: number[][], dX: number[][], options: { free?: number[]; w?: number[]; c?: number[]; damping?: number } = {}): number[][] {
  const m = B.length, N = B[0].length;
  const free = options.free ?? [...Array(N).keys()];
  const w = options.w ?? free.map(() => 1), c = options.c ?? B.map(() => 1), lambda = options.damping ?? 0;
  // A = C^½ B_free W^½, b = C^½ dX; y = A⁺ b; ΔP_free = W^½ y
  const A = B.map((row, i) => free.map((q, f) => Math.sqrt(c[i]) * row[q] * Math.sqrt(w[f])));
  const b = dX.map((row, i) => row.map((v) => Math.sqrt(c[i]) * v));
  const n = free.length;
  let y: number[][];
  if (m <= n) {
    const G = A.map((ra, i) => A.map((rb, j) => ra.reduce((s, v, k) => s + v * rb[k], 0) + (i === j ? lambda : 0)));
    const z = gaussSolve(G, b);
    y = free.map((_, f) => [0, 1, 2].map((d) => A.reduce((s, row, i) => s + row[f] * z[i][d], 0)));
  } else {
    const M = free.map((_, f) => free.map((__, g) => A.reduce((s, row) => s + row[f] * row[g], 0) + (f === g ? lambda : 0)));
    const Atb = free.map((_, f) => [0, 1, 2].map((d) => A.reduce((s, row, i) => s + row[f] * b[i][d], 0)));
    y = gaussSolve(M, Atb);
  }
  const dP = Array.from({ length: N }, () => [0, 0, 0]);
  free.forEach((q, f) => { for (let d = 0; d < 3; d++) dP[q][d] = Math.sqrt(w[f]) * y[f][d]; });
  return dP;
}
