// A .prm's numbers and the lattice they mean, both ways. The lattice: Bernstein, outside 'keep',
// origin = box origin, edges S, T, U = R·(Lx,0,0), R·(0,Ly,0), R·(0,0,Lz) with R = Rx·Ry·Rz, and
// P − P⁰ = R·diag(L)·mu = mu_x·S + mu_y·T + mu_z·U.
import { FfdError } from '../errors.js';
import { dualRows } from '../frame.js';
import { Lattice } from '../lattice.js';
import type { Vec3 } from '../types.js';
import { anglesFromRotation, rotationFromAngles } from './boxRotation.js';

export interface PrmParams {
  counts: Vec3;
  lengths: Vec3;
  origin: Vec3;
  /** Degrees about x, y, z. */
  angles: Vec3;
  /** mu along each box axis, flat index (i·ny + j)·nz + k. */
  mu: [Float64Array, Float64Array, Float64Array];
}

/** The lattice a .prm describes; FfdError where it has none (a point beyond float64, a degenerate box). */
export function latticeFromPrm(params: PrmParams): Lattice {
  const r = rotationFromAngles(params.angles);
  const axes = [0, 1, 2].map((c) => [r[c] * params.lengths[c], r[3 + c] * params.lengths[c], r[6 + c] * params.lengths[c]]) as [Vec3, Vec3, Vec3];
  const lattice = new Lattice({ frame: { origin: params.origin, axes }, counts: params.counts, basis: 'bernstein', outside: 'keep' });
  const points = lattice.points.slice();
  const [mx, my, mz] = params.mu;
  for (let q = 0; q < lattice.count; q++) {
    for (let c = 0; c < 3; c++) points[3 * q + c] += mx[q] * axes[0][c] + my[q] * axes[1][c] + mz[q] * axes[2][c];
  }
  for (let q = 0; q < points.length; q++) {
    if (!Number.isFinite(points[q])) throw new FfdError(`control point ${lattice.ijk(Math.floor(q / 3)).join(' ')} moves beyond float64's range`);
  }
  lattice.setPoints(points);
  return lattice;
}

/**
 * The numbers of a lattice whose frame is a box (orthogonal edges; the caller checks). R's columns are
 * the unit edges; a mirrored (left-handed) frame is a rotation with a negative z length.
 */
export function prmFromLattice(lattice: Lattice): PrmParams {
  const { origin, axes } = lattice.frame;
  const lengths = axes.map((v) => Math.hypot(v[0], v[1], v[2])) as Vec3;
  const r = new Float64Array(9);
  for (let c = 0; c < 3; c++) for (let row = 0; row < 3; row++) r[3 * row + c] = axes[c][row] / lengths[c];
  const det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]);
  if (det < 0) {
    lengths[2] = -lengths[2];
    for (let row = 0; row < 3; row++) r[3 * row + 2] = -r[3 * row + 2];
  }
  // mu: the displacement in the frame's own coordinates (its dual basis), i.e. in edges.
  const dual = dualRows(lattice.frame);
  const d = lattice.displacements();
  const mu = [0, 1, 2].map((a) => {
    const out = new Float64Array(lattice.count);
    for (let q = 0; q < lattice.count; q++) out[q] = dual[3 * a] * d[3 * q] + dual[3 * a + 1] * d[3 * q + 1] + dual[3 * a + 2] * d[3 * q + 2];
    return out;
  }) as PrmParams['mu'];
  return { counts: [...lattice.counts], lengths, origin: [...origin], angles: anglesFromRotation(r), mu };
}

/** Largest difference of frame and control points, over the lattice's size (its largest coordinate or edge). */
export function latticeDifference(a: Lattice, b: Lattice): number {
  let size = 0, worst = 0;
  for (let c = 0; c < 3; c++) {
    size = Math.max(size, Math.abs(a.frame.origin[c]), Math.hypot(...a.frame.axes[c]));
    worst = Math.max(worst, Math.abs(a.frame.origin[c] - b.frame.origin[c]));
    for (let e = 0; e < 3; e++) worst = Math.max(worst, Math.abs(a.frame.axes[e][c] - b.frame.axes[e][c]));
  }
  for (let i = 0; i < a.points.length; i++) {
    size = Math.max(size, Math.abs(a.points[i]));
    worst = Math.max(worst, Math.abs(a.points[i] - b.points[i]));
  }
  return worst / size;
}

/**
 * The shortest decimal within `tolerance` of x (0 when |x| is within it). The nearest decimal of d
 * significant digits only gets closer as d grows (the shorter ones are among the longer), so the
 * fewest digits that fit are found by bisection.
 */
function shortest(x: number, tolerance: number): number {
  if (Math.abs(x) <= tolerance) return 0;
  if (!(Math.abs(Number(x.toPrecision(16)) - x) <= tolerance)) return x;
  let lo = 0, hi = 16; // hi digits fit, lo do not
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (Math.abs(Number(x.toPrecision(mid)) - x) <= tolerance) hi = mid; else lo = mid;
  }
  return Number(x.toPrecision(hi));
}

/** What the rounding of a lattice adds to a .prm may take away again: this much of its size. */
const TIDY_BUDGET = 4e-16;

/**
 * The same box with each computed number (length, angle, mu) replaced by the shortest decimal within
 * float64's rounding of the lattice, so that a .prm read and written back keeps its typed numbers
 * (0.3, not 0.30000000000000004). Kept only if the lattice it gives is within TIDY_BUDGET of
 * `lattice` (relative to its size); else the exact numbers.
 */
export function tidyPrm(lattice: Lattice, params: PrmParams): PrmParams {
  const o = lattice.frame.origin;
  let size = Math.max(...o.map(Math.abs)), reach = 0;
  for (let q = 0; q < lattice.count; q++) {
    const dx = lattice.points[3 * q] - o[0], dy = lattice.points[3 * q + 1] - o[1], dz = lattice.points[3 * q + 2] - o[2];
    reach = Math.max(reach, Math.hypot(dx, dy, dz));
    size = Math.max(size, Math.abs(lattice.points[3 * q]), Math.abs(lattice.points[3 * q + 1]), Math.abs(lattice.points[3 * q + 2]));
  }
  for (const l of params.lengths) { size = Math.max(size, Math.abs(l)); reach = Math.max(reach, Math.abs(l)); }
  for (const share of [1, 0.25]) {
    const unit = TIDY_BUDGET * share * size;
    const tidy: PrmParams = {
      counts: params.counts,
      lengths: params.lengths.map((l) => shortest(l, unit)) as Vec3,
      origin: params.origin,
      angles: params.angles.map((a) => shortest(a, (unit / reach) * (180 / Math.PI))) as Vec3,
      mu: params.mu.map((m, a) => m.map((x) => shortest(x, unit / Math.abs(params.lengths[a])))) as PrmParams['mu'],
    };
    try {
      if (latticeDifference(lattice, latticeFromPrm(tidy)) <= TIDY_BUDGET) return tidy;
    } catch (error) {
      if (!(error instanceof FfdError)) throw error;
    }
  }
  return params;
}
