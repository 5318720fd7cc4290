import type { Vec3 } from '../types.js';
import { FULL_TURN, isPeriodic, type LatticeShape } from './latticeShape.js';

/**
 * Local coordinates (s, t, u) of a cylinder or sphere from frame units (a, b, c) (the dual rows
 * applied to X − origin), into out[at..at+2], and, when `jac` is given, ∂(s,t,u)/∂(a,b,c) row-major
 * into jac[jat..jat+8].
 *
 * Cylinder: ρ = |(a, b)|, θ = atan2(b, a); s = (ρ − r₀)/(1 − r₀), t = θ/span, u = c. On a full
 * turn θ is taken in [0, 2π) (t in [0, 1), periodic); on a partial span in [span/2 − π, span/2 + π),
 * so a point just before the start has t slightly below 0 and one just past the end slightly above 1.
 * Sphere: r = |(a, b, c)|, s = (r − r₀)/(1 − r₀), t = azimuth/2π in [0, 1), u = polar angle/π in
 * [0, 1] (0 at +c, the north pole). On the axis (ρ = 0) and at the centre the angles are taken as 0
 * and their derivatives as those of the θ = 0 side: the field there does not depend on θ (the
 * collapsed rings are tied, latticeShape.ts), so only the Jacobian's limit side is chosen.
 */
export function shapedLocal(shape: LatticeShape, a: number, b: number, c: number, out: Float64Array, at: number,
  jac: Float64Array | null, jat: number): void {
  const inner = shape.kind === 'box' ? 0 : shape.inner, k = 1 / (1 - inner);
  const rho = Math.sqrt(a * a + b * b);
  let theta = Math.atan2(b, a);
  const span = shape.kind === 'cylinder' ? shape.span : FULL_TURN;
  if (isPeriodic(shape)) {
    if (theta < 0) theta += FULL_TURN;
  } else if (theta < span / 2 - Math.PI) theta += FULL_TURN;
  let t = theta / span;
  if (t >= 1 && isPeriodic(shape)) t = 0;
  // ∂θ/∂(a, b) = (−b, a)/ρ² (0 on the axis), ∂ρ/∂(a, b) = (a, b)/ρ ((1, 0) on the axis)
  const inv2 = rho > 0 ? 1 / (rho * rho) : 0;
  const ra = rho > 0 ? a / rho : 1, rb = rho > 0 ? b / rho : 0;
  if (shape.kind === 'cylinder') {
    out[at] = (rho - inner) * k; out[at + 1] = t; out[at + 2] = c;
    if (jac) {
      jac[jat] = ra * k; jac[jat + 1] = rb * k; jac[jat + 2] = 0;
      jac[jat + 3] = (-b * inv2) / span; jac[jat + 4] = (a * inv2) / span; jac[jat + 5] = 0;
      jac[jat + 6] = 0; jac[jat + 7] = 0; jac[jat + 8] = 1;
    }
    return;
  }
  const r2 = rho * rho + c * c, r = Math.sqrt(r2);
  out[at] = (r - inner) * k; out[at + 1] = t; out[at + 2] = Math.atan2(rho, c) / Math.PI;
  if (jac) {
    if (r > 0) { jac[jat] = (a / r) * k; jac[jat + 1] = (b / r) * k; jac[jat + 2] = (c / r) * k; } else { jac[jat] = 0; jac[jat + 1] = 0; jac[jat + 2] = k; }
    jac[jat + 3] = (-b * inv2) / FULL_TURN; jac[jat + 4] = (a * inv2) / FULL_TURN; jac[jat + 5] = 0;
    // φ = atan2(ρ, c): ∂φ = (c·∂ρ − ρ·∂c)/r²
    const q = r2 > 0 ? 1 / (r2 * Math.PI) : 0;
    jac[jat + 6] = c * ra * q; jac[jat + 7] = c * rb * q; jac[jat + 8] = -rho * q;
  }
}

/** Frame units (a, b, c) of local coordinates (s, t, u): the inverse of shapedLocal (the rest map). */
export function shapeToFrame(shape: LatticeShape, s: number, t: number, u: number): Vec3 {
  if (shape.kind === 'box') return [s, t, u];
  const r = shape.inner + s * (1 - shape.inner);
  if (shape.kind === 'cylinder') {
    const theta = t * shape.span;
    return [r * Math.cos(theta), r * Math.sin(theta), u];
  }
  const theta = t * FULL_TURN;
  // the poles exactly (sin π is 1.2e-16, not 0): the pole rings' rest points coincide
  const sinPhi = u === 0 || u === 1 ? 0 : Math.sin(u * Math.PI), cosPhi = u === 0 ? 1 : u === 1 ? -1 : Math.cos(u * Math.PI);
  return [r * sinPhi * Math.cos(theta), r * sinPhi * Math.sin(theta), r * cosPhi];
}

/** Local coordinates of control point (i, j, k) at rest: i/(n−1), j/n on a periodic axis (else j/(n−1)), k/(n−1). */
export function restLocal(shape: LatticeShape, counts: Vec3, i: number, j: number, k: number): Vec3 {
  const [nx, ny, nz] = counts;
  return [i / (nx - 1), isPeriodic(shape) ? j / ny : j / (ny - 1), k / (nz - 1)];
}
