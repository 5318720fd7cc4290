import { FfdError } from '../errors.js';
import type { Lattice } from '../lattice.js';
import { isPeriodic } from '../shape/latticeShape.js';
import { tieFreeSet } from './tiedFreeSet.js';

/** How the proportional falloff weight drops from 1 at the dragged point to 0 at `radius`. */
export type FalloffCurve = 'smooth' | 'linear' | 'sphere' | 'constant';
export const FALLOFF_CURVES: readonly FalloffCurve[] = ['smooth', 'linear', 'sphere', 'constant'];

/**
 * Which control points a direct-manipulation solve may move.
 * - `all`: every control point (the default).
 * - `cells`: the index box covering the lattice cell of every dragged point, grown by `cells` cells
 *   on each side (one box even for several dragged points, so the rows stay separable).
 * - `falloff`: control points whose current position lies within `radius` (world units) of a dragged
 *   point's current position, weighted by the falloff curve: a weighted minimum-norm solve, so points
 *   near the drag move most (proportional editing).
 * - `points`: an explicit list (the editor's selection), optionally with weights > 0.
 */
export type FreeSetSpec =
  | { kind: 'all' }
  | { kind: 'cells'; cells: number }
  | { kind: 'falloff'; radius: number; curve?: FalloffCurve }
  | { kind: 'points'; indices: ArrayLike<number>; weights?: ArrayLike<number> };

/**
 * A resolved free set: the solve's unknowns, each a control point index and √weight (weights are 1 for
 * `all`/`cells`). On a cylinder or sphere a tied group (the points on the axis, centre or a pole,
 * tiedRings.ts) is one unknown: `members[f]` lists every control point unknown f moves (all by the same
 * change), indices[f] being the first; null when every unknown is its one point (every box).
 */
export interface FreeSet {
  readonly indices: Int32Array;
  readonly sqrtWeight: Float64Array;
  /** lo/hi node per axis (inclusive) when the set is exactly that index box with unit weights. */
  readonly box: Int32Array | null;
  readonly members: readonly Int32Array[] | null;
}

/** Where the dragged points are: local (s,t,u) and current world positions, 3 numbers each. */
export interface FreeSetAnchors {
  readonly local: ArrayLike<number>;
  readonly world: ArrayLike<number>;
}

export function resolveFreeSet(lattice: Lattice, spec: FreeSetSpec | undefined, anchors: FreeSetAnchors): FreeSet {
  return tieFreeSet(lattice, resolvePoints(lattice, spec, anchors));
}

/** The free set point by point (tied groups not yet merged). */
function resolvePoints(lattice: Lattice, spec: FreeSetSpec | undefined, anchors: FreeSetAnchors): FreeSet {
  const [nx, ny, nz] = lattice.counts;
  const kind = spec?.kind ?? 'all';
  if (!spec || kind === 'all') return boxSet(lattice, new Int32Array([0, nx - 1, 0, ny - 1, 0, nz - 1]));
  if (spec.kind === 'cells') {
    if (!Number.isInteger(spec.cells) || spec.cells < 0) throw new FfdError(`free set: cells must be a non-negative integer, got ${String(spec.cells)}`);
    const count = anchors.local.length / 3;
    if (count === 0) return boxSet(lattice, new Int32Array([0, nx - 1, 0, ny - 1, 0, nz - 1]));
    if (isPeriodic(lattice.shape)) return ringCells(lattice, spec.cells, anchors.local);
    const n = lattice.counts;
    const box = new Int32Array([n[0], 0, n[1], 0, n[2], 0]);
    for (let p = 0; p < count; p++) {
      for (let a = 0; a < 3; a++) {
        const cells = n[a] - 1;
        const cell = Math.min(Math.max(Math.floor(anchors.local[3 * p + a] * cells), 0), cells - 1);
        box[2 * a] = Math.min(box[2 * a], Math.max(cell - spec.cells, 0));
        box[2 * a + 1] = Math.max(box[2 * a + 1], Math.min(cell + 1 + spec.cells, cells));
      }
    }
    return boxSet(lattice, box);
  }
  if (spec.kind === 'falloff') return falloffSet(lattice, spec.radius, spec.curve ?? 'smooth', anchors.world);
  if (spec.kind === 'points') return listSet(lattice, spec.indices, spec.weights);
  throw new FfdError(`free set: unknown kind "${String(kind)}" (expected all, cells, falloff or points)`);
}

function boxSet(lattice: Lattice, box: Int32Array): FreeSet {
  const [, ny, nz] = lattice.counts;
  const size = (box[1] - box[0] + 1) * (box[3] - box[2] + 1) * (box[5] - box[4] + 1);
  const indices = new Int32Array(size);
  let f = 0;
  for (let i = box[0]; i <= box[1]; i++) for (let j = box[2]; j <= box[3]; j++) for (let k = box[4]; k <= box[5]; k++) indices[f++] = (i * ny + j) * nz + k;
  return { indices, sqrtWeight: new Float64Array(size).fill(1), box, members: null };
}

/**
 * `cells` on a full turn: the radial and height axes as on a box (one index range each), the angular
 * one the union of each dragged point's ring cell ⌊t·n⌋ grown by `cells` on each side, mod n (its
 * nodes are j/n apart and wrap across the seam, so it is no index range: the set is a list).
 */
function ringCells(lattice: Lattice, grow: number, local: ArrayLike<number>): FreeSet {
  const [nx, ny, nz] = lattice.counts, count = local.length / 3;
  const lo = [nx, 0, nz], hi = [0, 0, 0], around = new Uint8Array(ny);
  for (let p = 0; p < count; p++) {
    for (const a of [0, 2]) {
      const cells = lattice.counts[a] - 1;
      const cell = Math.min(Math.max(Math.floor(local[3 * p + a] * cells), 0), cells - 1);
      lo[a] = Math.min(lo[a], Math.max(cell - grow, 0));
      hi[a] = Math.max(hi[a], Math.min(cell + 1 + grow, cells));
    }
    const cell = Math.floor(local[3 * p + 1] * ny);
    for (let j = cell - grow; j <= cell + 1 + grow && j - (cell - grow) < ny; j++) around[((j % ny) + ny) % ny] = 1;
  }
  const indices: number[] = [];
  for (let i = lo[0]; i <= hi[0]; i++) for (let j = 0; j < ny; j++) {
    if (around[j]) for (let k = lo[2]; k <= hi[2]; k++) indices.push((i * ny + j) * nz + k);
  }
  return { indices: Int32Array.from(indices), sqrtWeight: new Float64Array(indices.length).fill(1), box: null, members: null };
}

export function falloffWeight(curve: FalloffCurve, x: number): number {
  // x = 1 − distance/radius, in (0, 1]
  switch (curve) {
    case 'smooth': return x * x * (3 - 2 * x);
    case 'linear': return x;
    case 'sphere': return Math.sqrt(x * (2 - x));
    case 'constant': return 1;
  }
}

function falloffSet(lattice: Lattice, radius: number, curve: FalloffCurve, world: ArrayLike<number>): FreeSet {
  if (!(radius > 0) || !Number.isFinite(radius)) throw new FfdError(`free set: falloff radius must be a positive number, got ${String(radius)}`);
  if (!FALLOFF_CURVES.includes(curve)) throw new FfdError(`free set: unknown falloff curve "${String(curve)}" (expected ${FALLOFF_CURVES.join(', ')})`);
  const pts = lattice.points, count = world.length / 3;
  const indices: number[] = [], weights: number[] = [];
  for (let q = 0; q < lattice.count; q++) {
    let best = Infinity;
    for (let p = 0; p < count; p++) {
      const dx = pts[3 * q] - world[3 * p], dy = pts[3 * q + 1] - world[3 * p + 1], dz = pts[3 * q + 2] - world[3 * p + 2];
      best = Math.min(best, Math.sqrt(dx * dx + dy * dy + dz * dz));
    }
    if (best < radius) {
      const w = falloffWeight(curve, 1 - best / radius);
      if (w > 0) { indices.push(q); weights.push(Math.sqrt(w)); }
    }
  }
  return { indices: Int32Array.from(indices), sqrtWeight: Float64Array.from(weights), box: null, members: null };
}

function listSet(lattice: Lattice, list: ArrayLike<number>, weights: ArrayLike<number> | undefined): FreeSet {
  if (weights && weights.length !== list.length) throw new FfdError(`free set: ${list.length} points but ${weights.length} weights`);
  const seen = new Uint8Array(lattice.count);
  const indices = new Int32Array(list.length), sqrtWeight = new Float64Array(list.length);
  for (let f = 0; f < list.length; f++) {
    const q = list[f];
    if (!Number.isInteger(q) || q < 0 || q >= lattice.count) throw new FfdError(`free set: control point index ${q} is out of range 0..${lattice.count - 1}`);
    if (seen[q]) throw new FfdError(`free set: control point ${q} is listed twice`);
    seen[q] = 1;
    const w = weights ? weights[f] : 1;
    if (!(w > 0) || !Number.isFinite(w)) throw new FfdError(`free set: weight of control point ${q} must be a positive number, got ${String(w)}`);
    indices[f] = q;
    sqrtWeight[f] = Math.sqrt(w);
  }
  return { indices, sqrtWeight, box: null, members: null };
}
