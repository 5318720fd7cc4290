import { FfdError } from '../errors.js';
import type { Frame } from '../frame.js';
import type { Vec3 } from '../types.js';

/** A flat or thin model still gets this much radius or height (fraction of the diagonal), as the box fit does. */
const MIN_HALF_THICKNESS = 0.01;

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/**
 * The frame of a rest cylinder or sphere around the points, from their principal axes (largest spread
 * first) and the spread along each. A cylinder's axis is the principal direction whose other two
 * spreads are closest (the roundest cross-section: a bottle's length, a disc's normal; the largest
 * spread on a tie), θ = 0 along the first other one; its centre line passes through the middle of the
 * points' extent across it, its radius reaches the farthest point, its height spans their extent
 * along it. A sphere's pole is the first principal axis, its centre the middle of the points' extent,
 * its radius reaches the farthest point. Both grow by `padding` × the diagonal of that extent.
 */
export function fitShaped(shape: 'cylinder' | 'sphere', positions: ArrayLike<number>, n: number,
  principal: { axes: [Vec3, Vec3, Vec3]; spreads: Vec3 }, padding: number): Frame {
  const { axes, spreads } = principal;
  let axis = 0;
  if (shape === 'cylinder') {
    let best = -1;
    for (let a = 0; a < 3; a++) {
      const x = spreads[(a + 1) % 3], y = spreads[(a + 2) % 3], big = Math.max(x, y);
      const ratio = big > 0 ? Math.min(x, y) / big : 1;
      if (ratio > best + 1e-12) { best = ratio; axis = a; }
    }
  }
  const U = axes[axis], S = axes[axis === 0 ? 1 : 0], T = cross(U, S);
  const dirs = [S, T, U];
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  const proj = (p: number, d: Vec3): number => positions[3 * p] * d[0] + positions[3 * p + 1] * d[1] + positions[3 * p + 2] * d[2];
  for (let p = 0; p < n; p++) for (let a = 0; a < 3; a++) {
    const v = proj(p, dirs[a]);
    if (v < lo[a]) lo[a] = v;
    if (v > hi[a]) hi[a] = v;
  }
  const mid = [0, 1, 2].map((a) => lo[a] / 2 + hi[a] / 2);
  const diag = 2 * Math.hypot(hi[0] / 2 - lo[0] / 2, hi[1] / 2 - lo[1] / 2, hi[2] / 2 - lo[2] / 2);
  if (!(diag > 0)) throw new FfdError('positions: all vertices coincide; a lattice needs a model with some extent');
  const pad = padding * diag, least = MIN_HALF_THICKNESS * diag;
  let reach = 0;
  for (let p = 0; p < n; p++) {
    const ds = proj(p, S) - mid[0], dt = proj(p, T) - mid[1], du = shape === 'sphere' ? proj(p, U) - mid[2] : 0;
    reach = Math.max(reach, Math.hypot(ds, dt, du));
  }
  const R = Math.max(reach + pad, least);
  if (!Number.isFinite(R)) throw new FfdError('positions: the model spans more than float64 can hold once padded; scale it down');
  const centre = [0, 1, 2].map((c) => mid[0] * S[c] + mid[1] * T[c] + mid[2] * U[c]);
  if (shape === 'sphere') {
    return { origin: centre as Vec3, axes: [S.map((x) => R * x) as Vec3, T.map((x) => R * x) as Vec3, U.map((x) => R * x) as Vec3] };
  }
  const half = Math.max(hi[2] / 2 - lo[2] / 2 + pad, least);
  // the origin is the base centre: half the height below the middle, along the axis
  const origin = [0, 1, 2].map((c) => centre[c] - half * U[c]) as Vec3;
  return { origin, axes: [S.map((x) => R * x) as Vec3, T.map((x) => R * x) as Vec3, U.map((x) => 2 * half * x) as Vec3] };
}
