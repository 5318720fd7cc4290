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

/**
 * The unknowns of a shaped lattice's solve, found from the public API alone: control points whose rest
 * positions coincide (a cylinder's axis ring, a sphere's poles and centre) form one group, every other
 * point is its own. Ascending by first member.
 */
export function coincidentGroups(lattice: Lattice): number[][] {
  const rest = Array.from({ length: lattice.count }, (_, q) => lattice.restPoint(q));
  let size = 0;
  for (const p of rest) size = Math.max(size, Math.abs(p[0]), Math.abs(p[1]), Math.abs(p[2]));
  const groupOf = new Array<number>(lattice.count).fill(-1), groups: number[][] = [];
  for (let q = 0; q < lattice.count; q++) {
    if (groupOf[q] >= 0) continue;
    groupOf[q] = groups.length;
    const g = [q];
    for (let r = q + 1; r < lattice.count; r++) {
      if (groupOf[r] < 0 && Math.hypot(rest[r][0] - rest[q][0], rest[r][1] - rest[q][1], rest[r][2] - rest[q][2]) <= 1e-12 * size) { groupOf[r] = groups.length; g.push(r); }
    }
    groups.push(g);
  }
  return groups;
}

/** B[c][u] = how far point c moves (in x) when every control point of unknown u moves by one unit in x. */
export function measuredGroupRows(lattice: Lattice, points: Vec3[], unknowns: number[][]): number[][] {
  const probe = lattice.clone();
  const base = points.map((p) => probe.evaluate(p));
  return points.map((x, c) => unknowns.map((members) => {
    const saved = members.map((q) => probe.getPoint(q));
    members.forEach((q, e) => probe.setPoint(q, [saved[e][0] + 1, saved[e][1], saved[e][2]]));
    const moved = probe.evaluate(x)[0] - base[c][0];
    members.forEach((q, e) => probe.setPoint(q, saved[e]));
    return moved;
  }));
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
