import { FfdError } from '../errors.js';
import type { OutputArray } from '../deformTarget.js';

/** Per-point weights of a binding (Blender's vertex group on the Lattice modifier). */
export interface BindWeights {
  /** One weight in [0, 1] per bound point. Default: every point 1. */
  weights?: ArrayLike<number>;
  /** Scales every weight; any finite number. Default 1. */
  strength?: number;
  /** Use 1 − w instead of w (with `weights` only, as Blender). Default false. */
  invertWeights?: boolean;
}

/**
 * The scale c of each point's displacement, X' = X + c·D(X): c = w'·s with w' = (invert ? 1 − w : w)
 * (Blender's rule). Undefined when every c is exactly 1 (no weights, strength 1), so the plain
 * path runs unchanged. Points with c ≤ 0 are left untouched by the caller (not multiplied by 0).
 */
export function weightScale(count: number, options: BindWeights | undefined): Float64Array | undefined {
  if (!options) return undefined;
  const { weights, strength = 1, invertWeights = false } = options;
  checkStrength(strength);
  if (weights === undefined) {
    // as Blender: without a group every weight is 1 and `invert` does not apply
    return strength === 1 ? undefined : new Float64Array(count).fill(strength);
  }
  if (weights.length !== count) throw new FfdError(`weights: expected ${count} weights (one per point), got ${weights.length}`);
  const c = new Float64Array(count);
  for (let p = 0; p < count; p++) {
    const w = weights[p];
    if (typeof w !== 'number' || !(w >= 0 && w <= 1)) throw new FfdError(`weights: point ${p} has weight ${String(w)}, expected a number in [0, 1]`);
    c[p] = (invertWeights ? 1 - w : w) * strength;
  }
  return c;
}

function checkStrength(strength: unknown): void {
  if (typeof strength !== 'number' || !Number.isFinite(strength)) throw new FfdError(`strength: expected a finite number, got ${String(strength)}`);
}

/** weightScale's checks without making the scales (for a binding that keeps w itself: the GPU one). */
export function checkWeights(count: number, options: BindWeights | undefined): void {
  if (!options) return;
  checkStrength(options.strength ?? 1);
  const weights = options.weights;
  if (weights === undefined) return;
  if (weights.length !== count) throw new FfdError(`weights: expected ${count} weights (one per point), got ${weights.length}`);
  for (let p = 0; p < count; p++) {
    const w = weights[p];
    if (typeof w !== 'number' || !(w >= 0 && w <= 1)) throw new FfdError(`weights: point ${p} has weight ${String(w)}, expected a number in [0, 1]`);
  }
}

/**
 * Scales the displacement of the listed points (index[from..to]) already written into `pos`:
 * X' = X + c·(P − X), P the unscaled result; c = 1 leaves P as written. Points with c ≤ 0 never
 * get here (they are not moving). The displacement is recovered from P − X, which for float32
 * targets costs about one float32 rounding of |X|.
 */
export function scalePositions(rest: Float64Array, scale: Float64Array, index: ArrayLike<number>, from: number, to: number, pos: OutputArray): void {
  for (let e = from; e < to; e++) {
    const p = index[e], c = scale[p];
    if (c === 1) continue;
    const p3 = 3 * p;
    const x = rest[p3], y = rest[p3 + 1], z = rest[p3 + 2];
    pos[p3] = x + c * (pos[p3] - x); pos[p3 + 1] = y + c * (pos[p3 + 1] - y); pos[p3 + 2] = z + c * (pos[p3 + 2] - z);
  }
}
