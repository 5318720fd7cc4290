import { FfdError } from './errors.js';

/** How the deformation fades outside the box: C¹ smoothstep (default) or straight. */
export type OutsideFalloffCurve = 'smooth' | 'linear';
export const OUTSIDE_FALLOFF_CURVES: readonly OutsideFalloffCurve[] = ['smooth', 'linear'];

/** The `falloff` outside mode's parameters: the distance (world units) at which the deformation is gone. */
export interface OutsideFalloff {
  distance: number;
  curve: OutsideFalloffCurve;
}

/** Checks a falloff given by a caller or a file; `where` names it in the message. */
export function validateOutsideFalloff(value: unknown, where = 'falloff'): OutsideFalloff {
  if (typeof value !== 'object' || value === null) throw new FfdError(`${where}: the "falloff" outside mode needs { distance, curve }`);
  const { distance, curve = 'smooth' } = value as { distance?: unknown; curve?: unknown };
  if (typeof distance !== 'number' || !Number.isFinite(distance) || !(distance > 0)) {
    throw new FfdError(`${where}.distance: expected a positive finite number (world units), got ${JSON.stringify(distance) ?? String(distance)}`);
  }
  if (!OUTSIDE_FALLOFF_CURVES.includes(curve as OutsideFalloffCurve)) {
    throw new FfdError(`${where}.curve: expected ${OUTSIDE_FALLOFF_CURVES.map((c) => `"${c}"`).join(' or ')}, got ${JSON.stringify(curve) ?? String(curve)}`);
  }
  return { distance, curve: curve as OutsideFalloffCurve };
}

/** φ(t) on [0, 1): 1 at the box, 0 at the falloff distance; `smooth` is 1 − (3t² − 2t³) (C¹ at both ends). */
export function falloffCurve(curve: OutsideFalloffCurve, t: number): number {
  return curve === 'linear' ? 1 - t : 1 - t * t * (3 - 2 * t);
}

/** φ′(t). */
export function falloffSlope(curve: OutsideFalloffCurve, t: number): number {
  return curve === 'linear' ? -1 : -6 * t * (1 - t);
}

/**
 * The scale c = φ(dist/d) of the displacement at local coordinates (s,t,u) (1 inside the box, 0 at
 * and beyond d), and, into `grad` (when given), ∇c in world units. dist is |A·(L − clamp(L))|: the
 * world distance from X to the image of its clamped local point, with A the frame's axes as columns
 * (row-major) and M = A⁻¹ the dual rows. That is the exact distance to a box with perpendicular
 * axes, and an upper bound of it for a sheared frame. Its gradient is Mᵀ·P·Aᵀ·r, r the unit offset
 * and P keeping the axes along which L was clamped.
 */
export function outsideScale(falloff: OutsideFalloff, A: Float64Array, M: Float64Array, s: number, t: number, u: number,
  grad: Float64Array | null, at: number): number {
  const ds = s < 0 ? s : s > 1 ? s - 1 : 0, dt = t < 0 ? t : t > 1 ? t - 1 : 0, du = u < 0 ? u : u > 1 ? u - 1 : 0;
  if (grad) { grad[at] = 0; grad[at + 1] = 0; grad[at + 2] = 0; }
  if (ds === 0 && dt === 0 && du === 0) return 1;
  const vx = A[0] * ds + A[1] * dt + A[2] * du, vy = A[3] * ds + A[4] * dt + A[5] * du, vz = A[6] * ds + A[7] * dt + A[8] * du;
  const dist = Math.sqrt(vx * vx + vy * vy + vz * vz);
  if (dist === 0) return 1;
  const x = dist / falloff.distance;
  if (!(x < 1)) return 0; // NaN too: coordinates that overflowed are far away
  if (grad) {
    const rx = vx / dist, ry = vy / dist, rz = vz / dist;
    const qs = ds === 0 ? 0 : A[0] * rx + A[3] * ry + A[6] * rz;
    const qt = dt === 0 ? 0 : A[1] * rx + A[4] * ry + A[7] * rz;
    const qu = du === 0 ? 0 : A[2] * rx + A[5] * ry + A[8] * rz;
    const k = falloffSlope(falloff.curve, x) / falloff.distance;
    grad[at] = k * (M[0] * qs + M[3] * qt + M[6] * qu);
    grad[at + 1] = k * (M[1] * qs + M[4] * qt + M[7] * qu);
    grad[at + 2] = k * (M[2] * qs + M[5] * qt + M[8] * qu);
  }
  return falloffCurve(falloff.curve, x);
}
