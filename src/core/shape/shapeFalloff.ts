import { falloffCurve, falloffSlope, type OutsideFalloff } from '../outsideFalloff.js';
import type { LatticeShape } from './latticeShape.js';

/** The world lengths the shaped falloff distance is measured in: R = |S| (radius), h = |U| (a cylinder's height). */
export interface ShapeLengths {
  radius: number;
  height: number;
}

/**
 * The outside scale c = φ(dist/d) of a cylinder or sphere at (s, t, u), and ∇c (world units) into
 * grad[at..] from M = ∂(s,t,u)/∂X (row-major, mAt): ∇c = φ′/d · Mᵀ·∂dist/∂(s,t,u).
 * dist² = (R(1 − r₀)·e_s)² + (h·e_u)² + (R·ρ·span·e_t)², e the excess of each coordinate beyond
 * [0, 1] and ρ = r₀ + s(1 − r₀) the radius in units of R: the exact distance to a round solid
 * cylinder (beyond its side, top or bottom) or sphere; past a partial span's end faces the arc
 * length at the point's radius (at least the distance to the face).
 */
export function shapeOutsideScale(falloff: OutsideFalloff, shape: LatticeShape, lengths: ShapeLengths, s: number, t: number, u: number,
  M: ArrayLike<number>, mAt: number, grad: Float64Array | null, at: number): number {
  if (grad) { grad[at] = 0; grad[at + 1] = 0; grad[at + 2] = 0; }
  if (shape.kind === 'box') return 1;
  const es = s < 0 ? s : s > 1 ? s - 1 : 0, et = t < 0 ? t : t > 1 ? t - 1 : 0, eu = u < 0 ? u : u > 1 ? u - 1 : 0;
  if (es === 0 && et === 0 && eu === 0) return 1;
  const R = lengths.radius, lr = R * (1 - shape.inner), lh = lengths.height;
  const span = shape.kind === 'cylinder' ? shape.span : 0, rho = shape.inner + s * (1 - shape.inner);
  const la = R * rho * span;
  const dist = Math.sqrt(lr * lr * es * es + lh * lh * eu * eu + la * la * et * et);
  if (dist === 0) return 1;
  const x = dist / falloff.distance;
  if (!(x < 1)) return 0;
  if (grad) {
    // ∂dist/∂(s,t,u); the arc term's length depends on s through ρ
    const gs = (lr * lr * es + la * R * span * (1 - shape.inner) * et * et) / dist, gt = (la * la * et) / dist, gu = (lh * lh * eu) / dist;
    const k = falloffSlope(falloff.curve, x) / falloff.distance;
    for (let c = 0; c < 3; c++) grad[at + c] = k * (M[mAt + c] * gs + M[mAt + 3 + c] * gt + M[mAt + 6 + c] * gu);
  }
  return falloffCurve(falloff.curve, x);
}
