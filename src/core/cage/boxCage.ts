// A starting cage: the box around a set of points, grown by an offset, each side split into
// resolution × resolution squares (two triangles each), outward-facing.
import { FfdError } from '../errors.js';
import type { Cage } from './cage.js';

export const MAX_BOX_RESOLUTION = 64;

export interface BoxCageOptions {
  /** Squares along each side of each box face (1..MAX_BOX_RESOLUTION). Default 1. */
  resolution?: number;
  /** Distance the box is grown by on every side; default 5% of the points' bounding-box diagonal. */
  offset?: number;
}

/** The subdivided box enclosing every point (xyz triples) strictly, with `offset` of room. */
export function boxCage(points: ArrayLike<number>, options: BoxCageOptions = {}): Cage {
  const resolution = options.resolution ?? 1;
  if (!Number.isInteger(resolution) || resolution < 1 || resolution > MAX_BOX_RESOLUTION) {
    throw new FfdError(`box cage resolution must be an integer from 1 to ${MAX_BOX_RESOLUTION}, got ${resolution}`);
  }
  if (points.length < 3) throw new FfdError('a box cage needs at least one point');
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < points.length; i++) {
    const v = points[i];
    if (!Number.isFinite(v)) throw new FfdError(`point ${Math.floor(i / 3)} has a non-finite coordinate (${v})`);
    lo[i % 3] = Math.min(lo[i % 3], v);
    hi[i % 3] = Math.max(hi[i % 3], v);
  }
  const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const offset = options.offset ?? 0.05 * diagonal;
  if (!Number.isFinite(offset) || offset < 0) throw new FfdError(`box cage offset must be a finite number ≥ 0, got ${offset}`);
  // a flat or single-point set still gets a box with volume
  const grow = Math.max(offset, diagonal > 0 ? 1e-6 * diagonal : 1e-6 * Math.max(1, Math.abs(lo[0]), Math.abs(lo[1]), Math.abs(lo[2])));
  for (let a = 0; a < 3; a++) { lo[a] -= grow; hi[a] += grow; }
  return boxGrid(lo, hi, resolution);
}

/** The surface grid of the box [lo, hi] with `n` squares per side, shared vertices welded. */
export function boxGrid(lo: readonly number[], hi: readonly number[], n: number): Cage {
  const index = new Map<number, number>();
  const xyz: number[] = [];
  const tri: number[] = [];
  const side = n + 1;
  // a lattice point (i, j, k) in 0..n on the surface gets one vertex
  const vertex = (i: number, j: number, k: number): number => {
    const key = (i * side + j) * side + k;
    let v = index.get(key);
    if (v === undefined) {
      v = xyz.length / 3;
      index.set(key, v);
      xyz.push(lo[0] + ((hi[0] - lo[0]) * i) / n, lo[1] + ((hi[1] - lo[1]) * j) / n, lo[2] + ((hi[2] - lo[2]) * k) / n);
    }
    return v;
  };
  // each face: fixed axis a at 0 or n; (u, v) the other two axes in the order that makes u × v outward
  for (let a = 0; a < 3; a++) {
    for (const end of [0, n]) {
      const u = end === n ? (a + 1) % 3 : (a + 2) % 3;
      const v = end === n ? (a + 2) % 3 : (a + 1) % 3;
      const at = (s: number, t: number): number => {
        const p = [0, 0, 0];
        p[a] = end; p[u] = s; p[v] = t;
        return vertex(p[0], p[1], p[2]);
      };
      for (let s = 0; s < n; s++) {
        for (let t = 0; t < n; t++) {
          const p00 = at(s, t), p10 = at(s + 1, t), p11 = at(s + 1, t + 1), p01 = at(s, t + 1);
          tri.push(p00, p10, p11, p00, p11, p01);
        }
      }
    }
  }
  return { vertices: Float64Array.from(xyz), triangles: Uint32Array.from(tri) };
}
