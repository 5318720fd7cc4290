import { FfdError } from './errors.js';
import { Lattice, type LatticeOptions } from './lattice.js';
import { fitShaped } from './shape/shapeFit.js';
import { symmetricEigen3 } from './symmetricEigen.js';
import type { AxisBases, BasisKind, OutsideMode, Vec3 } from './types.js';

export interface FitOptions {
  counts?: Vec3;
  basis?: BasisKind | AxisBases;
  outside?: OutsideMode;
  /** With outside 'falloff': its distance (world units) and curve. */
  falloff?: LatticeOptions['falloff'];
  /** Added on every side, as a fraction of the bounding box diagonal. Default 0.05. */
  padding?: number;
  /** Fit the box to the principal axes of the points instead of the world axes. */
  oriented?: boolean;
  /**
   * Default 'box'. A cylinder around the principal axis of the roundest cross-section, or a sphere
   * around the box centre on the principal axes (both always oriented); counts default to 4×8×4.
   */
  shape?: 'box' | 'cylinder' | 'sphere';
}

/** A flat axis still gets this much thickness (fraction of the diagonal), so the frame has volume. */
const MIN_HALF_THICKNESS = 0.01;

function checkPoints(positions: ArrayLike<number>): number {
  if (positions === null || typeof positions !== 'object' || typeof positions.length !== 'number') {
    throw new FfdError(`positions: expected an array of x, y, z numbers, got ${String(positions)}`);
  }
  if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
  const n = positions.length / 3;
  if (n === 0) throw new FfdError('positions: the model has no vertices');
  for (let i = 0; i < positions.length; i++) {
    if (typeof positions[i] !== 'number' || !Number.isFinite(positions[i])) throw new FfdError(`positions: vertex ${Math.floor(i / 3)} has a non-finite coordinate (${positions[i]})`);
  }
  return n;
}

/** Principal axes of the point set as a right-handed orthonormal basis, largest spread first. */
function principalAxes(positions: ArrayLike<number>, n: number): [Vec3, Vec3, Vec3] {
  return principalFrame(positions, n).axes;
}

/** Principal axes (as principalAxes) and the spread (variance, in scaled units) along each. */
export function principalFrame(positions: ArrayLike<number>, n: number): { axes: [Vec3, Vec3, Vec3]; spreads: Vec3 } {
  // The axes do not depend on the scale: work on positions / max|coordinate| so that the sums and
  // squares neither overflow (1e300) nor underflow (1e-300).
  let big = 0;
  for (let i = 0; i < 3 * n; i++) big = Math.max(big, Math.abs(positions[i]));
  const k = big > 0 ? 1 / big : 1;
  const scaled = (i: number): number => (k === Infinity ? positions[i] * 2 ** 1000 : positions[i] * k);
  let mx = 0, my = 0, mz = 0;
  for (let p = 0; p < n; p++) { mx += scaled(3 * p); my += scaled(3 * p + 1); mz += scaled(3 * p + 2); }
  mx /= n; my /= n; mz /= n;
  const c = new Float64Array(9);
  for (let p = 0; p < n; p++) {
    const x = scaled(3 * p) - mx, y = scaled(3 * p + 1) - my, z = scaled(3 * p + 2) - mz;
    c[0] += x * x; c[1] += x * y; c[2] += x * z; c[4] += y * y; c[5] += y * z; c[8] += z * z;
  }
  c[3] = c[1]; c[6] = c[2]; c[7] = c[5];
  const { values, vectors } = symmetricEigen3(c);
  const order = [0, 1, 2].sort((a, b) => values[b] - values[a]);
  const axes = order.map((col) => {
    const v: Vec3 = [vectors[col], vectors[3 + col], vectors[6 + col]];
    // a deterministic sign: largest component positive
    const big = v.reduce((best, x, i) => (Math.abs(x) > Math.abs(v[best]) ? i : best), 0);
    return v[big] < 0 ? (v.map((x) => -x) as Vec3) : v;
  }) as [Vec3, Vec3, Vec3];
  const [a, b] = axes;
  axes[2] = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return { axes, spreads: order.map((col) => values[col]) as Vec3 };
}

/** A rest lattice around the points: their box (world or principal axes) plus padding. */
export function fitLattice(positions: ArrayLike<number>, options: FitOptions = {}): Lattice {
  const n = checkPoints(positions);
  if (options === null || typeof options !== 'object') throw new FfdError(`options: expected an object, got ${String(options)}`);
  const padding = options.padding ?? 0.05;
  if (!Number.isFinite(padding) || padding < 0) throw new FfdError(`padding: expected a number ≥ 0, got ${padding}`);
  const shape = options.shape ?? 'box';
  if (shape !== 'box' && shape !== 'cylinder' && shape !== 'sphere') throw new FfdError(`shape: expected "box", "cylinder" or "sphere", got ${JSON.stringify(shape) ?? String(shape)}`);
  if (shape !== 'box') {
    const frame = fitShaped(shape, positions, n, principalFrame(positions, n), padding);
    return new Lattice({ frame, shape, counts: options.counts ?? [4, 8, 4], basis: options.basis, outside: options.outside, falloff: options.falloff });
  }
  const dirs: [Vec3, Vec3, Vec3] = options.oriented ? principalAxes(positions, n) : [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let p = 0; p < n; p++) {
    const x = positions[3 * p], y = positions[3 * p + 1], z = positions[3 * p + 2];
    for (let a = 0; a < 3; a++) {
      const d = dirs[a];
      const v = x * d[0] + y * d[1] + z * d[2];
      if (v < lo[a]) lo[a] = v;
      if (v > hi[a]) hi[a] = v;
    }
  }
  // Halves (hi/2 − lo/2) cannot overflow where hi − lo would (points near ±1.7e308).
  const halfExtent = [0, 1, 2].map((a) => hi[a] / 2 - lo[a] / 2);
  const diag = 2 * Math.hypot(halfExtent[0], halfExtent[1], halfExtent[2]);
  // Exactly zero, not "small": a model at 1e-150 is as fittable as one at 1.
  if (!(diag > 0)) throw new FfdError('positions: all vertices coincide; a lattice needs a model with some extent');
  if (!Number.isFinite(diag * (1 + 2 * padding))) {
    throw new FfdError('positions: the model spans more than float64 can hold once padded; scale it down');
  }
  const pad = padding * diag;
  const origin: Vec3 = [0, 0, 0];
  const axes: Vec3[] = [];
  for (let a = 0; a < 3; a++) {
    const center = lo[a] / 2 + hi[a] / 2;
    const half = Math.max(halfExtent[a] + pad, MIN_HALF_THICKNESS * diag);
    const d = dirs[a];
    for (let c = 0; c < 3; c++) origin[c] += (center - half) * d[c];
    axes.push([2 * half * d[0], 2 * half * d[1], 2 * half * d[2]]);
  }
  return new Lattice({ frame: { origin, axes: axes as [Vec3, Vec3, Vec3] }, counts: options.counts ?? [4, 4, 4], basis: options.basis, outside: options.outside, falloff: options.falloff });
}
