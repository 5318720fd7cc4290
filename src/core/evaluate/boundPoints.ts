import { FfdError } from '../errors.js';
import { FieldEvaluator } from '../fieldEvaluator.js';
import type { Lattice } from '../lattice.js';
import { transformAt } from '../mat3.js';
import { weightScale, type BindWeights } from './pointScale.js';

/**
 * A point set bound to one lattice shape, computed once at bind and read by every evaluation
 * strategy (none of them keeps it: each gets it as an argument).
 */
export interface BoundPoints {
  readonly count: number;
  /** The shape's bases, ∂(s,t,u)/∂X (`dual`) and per-point scratch. */
  readonly field: FieldEvaluator;
  /** Rest positions, 3 per point. */
  readonly rest: Float64Array;
  readonly restNormals: Float64Array | undefined;
  /** (s,t,u) per point. */
  readonly local: Float64Array;
  /** 1 where the lattice moves the point (always, in extend mode). */
  readonly moving: Uint8Array;
  /** Every axis Bernstein (global support): one group, no buckets. */
  readonly globalOnly: boolean;
  /**
   * Per point, the scale c of its displacement (X' = X + c·D): weights × strength, × the falloff
   * outside the box. Undefined when every c is 1 (the plain path). Points with c ≤ 0 are not moving.
   */
  readonly scale: Float64Array | undefined;
  /** ∇c in world units, 3 per point, where c depends on X (falloff); undefined otherwise (weights are taken as locally constant). */
  readonly scaleGradient: Float64Array | undefined;
  /**
   * A cylinder or sphere: ∂(s,t,u)/∂X varies from point to point (field.shapedDual, recomputed from
   * the rest position where needed; only the float32 drag keeps it, in its kernel); a box's is field.dual.
   */
  readonly shaped: boolean;
  /** Per axis: the kernel's cubic weight kind (0 Bernstein-4, 1 B-spline, 2 Catmull–Rom) or −1. */
  readonly cubicKinds: readonly [number, number, number];
}

/**
 * Point p's scale c and whether it moves, from its local coordinates and its weight × strength `weighted`
 * (falloff, `scaleGradient` given: c = w·φ with ∇c = w·∇φ into scaleGradient, which must hold zeros;
 * `pointDual`: a shaped lattice's ∂(s,t,u)/∂X at the point).
 */
function decide(field: FieldEvaluator, local: Float64Array, p: number, weighted: Float64Array | undefined, scale: Float64Array | undefined,
  scaleGradient: Float64Array | undefined, pointDual: Float64Array, moving: Uint8Array): void {
  const p3 = 3 * p;
  if (scaleGradient) {
    const w = weighted ? weighted[p] : 1;
    const c = w > 0 ? w * field.scaleAt(local[p3], local[p3 + 1], local[p3 + 2], scaleGradient, p3, pointDual, 0) : 0;
    scale![p] = c;
    if (w !== 1) { scaleGradient[p3] *= w; scaleGradient[p3 + 1] *= w; scaleGradient[p3 + 2] *= w; }
    moving[p] = c > 0 ? 1 : 0;
    return;
  }
  moving[p] = field.moves(local[p3], local[p3 + 1], local[p3 + 2]) && (!scale || scale[p] > 0) ? 1 : 0;
}

/**
 * `points` with other weights: the scales and moving flags recomputed as `bindPoints` computes them (the
 * same per-point arithmetic, so bit for bit a fresh bind's); the local coordinates, rest points and field
 * are the same objects. A shaped lattice with falloff recomputes each point's ∂(s,t,u)/∂X (not kept).
 */
export function reweightPoints(points: BoundPoints, weights: BindWeights | undefined): BoundPoints {
  const { count, field, local, rest } = points;
  const weighted = weightScale(count, weights);
  const fades = field.falloff !== undefined;
  const scale = fades ? new Float64Array(count) : weighted;
  const scaleGradient = fades ? new Float64Array(3 * count) : undefined;
  const moving = new Uint8Array(count);
  const pointDual = new Float64Array(9), scratch = new Float64Array(3);
  for (let p = 0; p < count; p++) {
    const p3 = 3 * p;
    if (fades && points.shaped) field.shapedPoint(rest[p3], rest[p3 + 1], rest[p3 + 2], scratch, 0, pointDual, 0);
    decide(field, local, p, weighted, scale, scaleGradient, pointDual, moving);
  }
  return { ...points, scale, scaleGradient, moving };
}

/** Validates the point set and computes its local coordinates in the lattice's frame. */
export function bindPoints(lattice: Lattice, positions: ArrayLike<number>, normals: ArrayLike<number> | undefined,
  weights?: BindWeights): BoundPoints {
  if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
  const count = positions.length / 3;
  if (normals && normals.length !== positions.length) throw new FfdError(`normals: expected ${positions.length} numbers, got ${normals.length}`);
  const field = new FieldEvaluator(lattice);
  const weighted = weightScale(count, weights);
  // outside mode 'falloff': c = (w′·s)·φ, ∇c = (w′·s)·∇φ (the weight locally constant)
  const fades = field.falloff !== undefined;
  const scale = fades ? new Float64Array(count) : weighted;
  const scaleGradient = fades ? new Float64Array(3 * count) : undefined;
  const rest = Float64Array.from(positions);
  for (let i = 0; i < rest.length; i++) {
    if (!Number.isFinite(rest[i])) throw new FfdError(`positions: point ${Math.floor(i / 3)} has a non-finite coordinate`);
  }
  const local = new Float64Array(3 * count);
  const moving = new Uint8Array(count);
  const m = field.dual, o = field.origin, d = new Float64Array(3);
  const shaped = field.shaped, pointDual = new Float64Array(9);
  for (let p = 0; p < count; p++) {
    const p3 = 3 * p;
    if (shaped) field.shapedPoint(rest[p3], rest[p3 + 1], rest[p3 + 2], local, p3, fades ? pointDual : null, 0);
    else {
      d[0] = rest[p3] - o[0]; d[1] = rest[p3 + 1] - o[1]; d[2] = rest[p3 + 2] - o[2];
      transformAt(local, p3, m, d, 0);
    }
    decide(field, local, p, weighted, scale, scaleGradient, pointDual, moving);
  }
  const cubicKinds = field.bases.map((b) =>
    b.kind === 'bspline' ? 1 : b.kind === 'catmull-rom' ? 2 : b.kind === 'bernstein' && b.n === 4 ? 0 : -1) as [number, number, number];
  return {
    count, field, rest, local, moving, cubicKinds, scale, scaleGradient, shaped,
    restNormals: normals ? Float64Array.from(normals) : undefined,
    globalOnly: field.bases.every((b) => !b.isLocal),
  };
}
