// Evaluating an animation: the lattice at time t (clamped to the first/last key).
import type { Lattice } from '../lattice.js';
import type { LatticeAnimation } from './animation.js';
import { keyWeights } from './keyWeights.js';

/**
 * Control points at time t into `out` (3·N), from `weights` (scratch, ≥ key count numbers).
 * No allocation: the playback path.
 */
export function posePointsAt(out: Float64Array, animation: LatticeAnimation, t: number, weights: Float64Array): Float64Array {
  const rest = animation.shape.points, keys = animation.keys;
  keyWeights(weights, animation, t);
  // On a key (or clamped) the pose is that key's points bit for bit, not rest + 1·(P − rest).
  for (let i = 0; i < keys.length; i++) if (weights[i] === 1 && onlyOne(weights, keys.length, i)) return out.set(keys[i].points), out;
  out.set(rest);
  for (let i = 0; i < keys.length; i++) {
    const c = weights[i];
    if (c === 0) continue;
    const p = keys[i].points;
    for (let e = 0; e < out.length; e++) out[e] += c * (p[e] - rest[e]);
  }
  return out;
}

/** The lattice at time t: a new Lattice of the animation's shape. */
export function poseAt(animation: LatticeAnimation, t: number): Lattice {
  const points = posePointsAt(new Float64Array(animation.shape.points.length), animation, t, new Float64Array(animation.keys.length));
  return animation.shape.with({ points });
}

/** Writes the pose at t into an existing lattice of the same shape (the editor's live lattice). */
export function applyPoseAt(lattice: Lattice, animation: LatticeAnimation, t: number, scratch?: { points: Float64Array; weights: Float64Array }): void {
  const points = scratch?.points ?? new Float64Array(animation.shape.points.length);
  const weights = scratch?.weights ?? new Float64Array(animation.keys.length);
  lattice.setPoints(posePointsAt(points, animation, t, weights));
}

function onlyOne(weights: Float64Array, n: number, i: number): boolean {
  for (let j = 0; j < n; j++) if (j !== i && weights[j] !== 0) return false;
  return true;
}
