// A plain TypeScript transcription of PyGeM's FFD (pygem/ffd.py __call__, pygem/utils.py
// angles2matrix) for the tests, written from PyGeM's parameters and independently of src/core:
// local coordinates through the inverse of M = R·diag(L) (R = Rx·Ry·Rz, zero angles skipped as
// angles2matrix does), points inside the closed unit box moved by the Bernstein sum of mu, the shift
// mapped back by M; points outside stay.
import type { Vec3 } from '../../../src/core/index.js';

/** One `parameter x|y|z` row: i j k value. */
export type PrmRow = [number, number, number, number];

export interface PygemParams {
  n: Vec3;
  length: Vec3;
  origin: Vec3;
  /** Degrees, about x, y, z. */
  angles: Vec3;
  /** Rows of parameter x, y, z; missing rows are 0. */
  mu: [PrmRow[], PrmRow[], PrmRow[]];
}

type M3 = number[][];

function multiply(a: M3, b: M3): M3 {
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c]));
}

/** angles2matrix(z, y, x): the product Rx·Ry·Rz of the non-zero rotations, (Rx·Ry)·Rz as numpy reduces it. */
export function pygemRotation(degrees: Vec3): M3 {
  const [x, y, z] = degrees.map((d) => d * (Math.PI / 180)); // numpy.radians
  const factors: M3[] = [];
  if (x) factors.push([[1, 0, 0], [0, Math.cos(x), -Math.sin(x)], [0, Math.sin(x), Math.cos(x)]]);
  if (y) factors.push([[Math.cos(y), 0, Math.sin(y)], [0, 1, 0], [-Math.sin(y), 0, Math.cos(y)]]);
  if (z) factors.push([[Math.cos(z), -Math.sin(z), 0], [Math.sin(z), Math.cos(z), 0], [0, 0, 1]]);
  return factors.reduce(multiply, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
}

/** Solves m·x = b by Gaussian elimination with partial pivoting. */
function solve(m: M3, b: number[]): number[] {
  const a = m.map((row, r) => [...row, b[r]]);
  for (let c = 0; c < 3; c++) {
    let p = c;
    for (let r = c + 1; r < 3; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]];
    for (let r = c + 1; r < 3; r++) {
      const f = a[r][c] / a[c][c];
      for (let k = c; k < 4; k++) a[r][k] -= f * a[c][k];
    }
  }
  const x = [0, 0, 0];
  for (let r = 2; r >= 0; r--) x[r] = (a[r][3] - a[r].slice(r + 1, 3).reduce((s, v, k) => s + v * x[r + 1 + k], 0)) / a[r][r];
  return x;
}

function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

/** PyGeM's FFD applied to one point. */
export function pygemDeform(params: PygemParams, p: Vec3): Vec3 {
  const r = pygemRotation(params.angles);
  const m = r.map((row) => row.map((v, c) => v * params.length[c]));
  const local = solve(m, [0, 1, 2].map((c) => p[c] - params.origin[c]));
  if (!local.every((s) => s >= 0 && s <= 1)) return [...p];
  const [nx, ny, nz] = params.n;
  const grid = params.mu.map(() => Array.from({ length: nx }, () => Array.from({ length: ny }, () => new Array<number>(nz).fill(0))));
  params.mu.forEach((rows, axis) => { for (const [i, j, k, v] of rows) grid[axis][i][j][k] = v; });
  const bern = (n: number, i: number, s: number) => binomial(n - 1, i) * Math.pow(1 - s, n - 1 - i) * Math.pow(s, i);
  const shift = [0, 0, 0];
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    const w = bern(nx, i, local[0]) * bern(ny, j, local[1]) * bern(nz, k, local[2]);
    for (let a = 0; a < 3; a++) shift[a] += w * grid[a][i][j][k];
  }
  const moved = local.map((s, a) => s + shift[a]);
  return [0, 1, 2].map((c) => params.origin[c] + m[c][0] * moved[0] + m[c][1] * moved[1] + m[c][2] * moved[2]) as Vec3;
}
