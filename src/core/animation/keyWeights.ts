// The blend of key poses at time t, as one coefficient per key. poseAt and the glTF export share it,
// so the editor's curve and the exported weights channel are the same curve by construction.
//
// pose(t) = P⁰ + Σᵢ cᵢ(t)·(Pᵢ − P⁰). FFD is linear in the displacements P − P⁰ for a fixed binding,
// so the mesh at t is rest + Σᵢ cᵢ(t)·(mesh(Pᵢ) − rest): morph target i with weight cᵢ(t).
//
// - step:   cₖ = 1 on [tₖ, tₖ₊₁)                          = glTF STEP with one-hot values
// - linear: cₖ = 1 − u, cₖ₊₁ = u, u = (t − tₖ)/(tₖ₊₁ − tₖ)  = glTF LINEAR with one-hot values
// - smooth: cubic Hermite between keys with Catmull–Rom tangents in time (non-uniform keys):
//     mₖ = (Pₖ₊₁ − Pₖ₋₁)/(tₖ₊₁ − tₖ₋₁) inside, one-sided (Pₖ₊₁ − Pₖ)/(tₖ₊₁ − tₖ) at the ends;
//   in- and out-tangent equal (C¹). This is exactly glTF CUBICSPLINE with one-hot values and the
//   tangent vectors of keyTangents() (glTF tangents are per second and scaled by the segment length
//   in the spec's formula, as here). Two keys give the straight line.
// Before the first key and after the last the pose is clamped (as glTF samplers are).
import { FfdError } from '../errors.js';
import { checkAnimation, type LatticeAnimation } from './animation.js';

/** Index k of the segment [tₖ, tₖ₊₁) holding t, for t strictly inside the key range. */
function segmentOf(times: readonly { time: number }[], t: number): number {
  let lo = 0, hi = times.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid].time <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * Row k of the tangent matrix: mₖ = Σᵢ row[i]·Pᵢ (per second). Writes n numbers into `out`.
 * A single key has a zero tangent.
 */
export function keyTangent(out: Float64Array, animation: LatticeAnimation, k: number): Float64Array {
  checkAnimation(animation);
  const keys = animation.keys, n = keys.length;
  if (!Number.isInteger(k) || k < 0 || k >= n) throw new FfdError(`key index ${k} is out of range 0..${n - 1}`);
  out.fill(0, 0, n);
  if (n < 2) return out;
  const a = Math.max(0, k - 1), b = Math.min(n - 1, k + 1);
  const dt = keys[b].time - keys[a].time;
  out[b] += 1 / dt;
  out[a] -= 1 / dt;
  return out;
}

/** Writes the coefficient cᵢ(t) of every key into `out` (length ≥ key count); no allocation. */
export function keyWeights(out: Float64Array, animation: LatticeAnimation, t: number): Float64Array {
  checkAnimation(animation);
  // NaN would fail every comparison below and silently give the first key
  if (typeof t !== 'number' || !Number.isFinite(t)) throw new FfdError(`time: expected a finite number of seconds, got ${String(t)}`);
  const keys = animation.keys, n = keys.length;
  out.fill(0, 0, n);
  if (n === 1 || t <= keys[0].time) { out[0] = 1; return out; }
  if (t >= keys[n - 1].time) { out[n - 1] = 1; return out; }
  const k = segmentOf(keys, t);
  const t0 = keys[k].time, t1 = keys[k + 1].time, dt = t1 - t0;
  const u = (t - t0) / dt;
  if (animation.interpolation === 'step') {
    out[k] = 1;
  } else if (animation.interpolation === 'linear') {
    out[k] = 1 - u;
    out[k + 1] = u;
  } else {
    const u2 = u * u, u3 = u2 * u;
    const h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    out[k] += h00;
    out[k + 1] += h01;
    // tangents mₖ, mₖ₊₁ have at most two nonzero coefficients each (keyTangent), added in place
    addTangent(out, animation, k, dt * h10);
    addTangent(out, animation, k + 1, dt * h11);
  }
  return out;
}

function addTangent(out: Float64Array, animation: LatticeAnimation, k: number, scale: number): void {
  const keys = animation.keys, n = keys.length;
  const a = Math.max(0, k - 1), b = Math.min(n - 1, k + 1);
  const s = scale / (keys[b].time - keys[a].time);
  out[b] += s;
  out[a] -= s;
}
