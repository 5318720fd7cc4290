import type { Vec3 } from '../types.js';
import { FULL_TURN, isPeriodic, type LatticeShape } from './latticeShape.js';

/**
 * Local coordinates (s, t, u) of a cylinder or sphere from frame units (a, b, c) (the dual rows
 * applied to X − origin), into out[at..at+2] (∂(s,t,u)/∂X: writeShapeDual).
 *
 * Cylinder: ρ = |(a, b)|, θ = atan2(b, a); s = (ρ − r₀)/(1 − r₀), t = θ/span, u = c. On a full
 * turn θ is taken in [0, 2π) (t in [0, 1), periodic); on a partial span in [span/2 − π, span/2 + π),
 * so a point just before the start has t slightly below 0 and one just past the end slightly above 1.
 * Sphere: r = |(a, b, c)|, s = (r − r₀)/(1 − r₀), t = azimuth/2π in [0, 1), u = polar angle/π in
 * [0, 1] (0 at +c, the north pole). On the axis (ρ = 0) and at the centre the angles are taken as 0
 * and their derivatives as those of the θ = 0 side: the field there does not depend on θ (the
 * collapsed rings are tied, latticeShape.ts), so only the Jacobian's limit side is chosen.
 */
export function shapedLocal(shape: LatticeShape, a: number, b: number, c: number, out: Float64Array, at: number): void {
  const inner = shape.kind === 'box' ? 0 : shape.inner, k = 1 / (1 - inner);
  const rho = Math.sqrt(a * a + b * b);
  let theta = Math.atan2(b, a);
  const span = shape.kind === 'cylinder' ? shape.span : FULL_TURN;
  if (isPeriodic(shape)) {
    if (theta < 0) theta += FULL_TURN;
  } else if (theta < span / 2 - Math.PI) theta += FULL_TURN;
  let t = theta / span;
  if (t >= 1 && isPeriodic(shape)) t = 0;
  if (shape.kind === 'cylinder') {
    out[at] = (rho - inner) * k; out[at + 1] = t; out[at + 2] = c;
  } else {
    out[at] = (Math.sqrt(rho * rho + c * c) - inner) * k; out[at + 1] = t; out[at + 2] = Math.atan2(rho, c) / Math.PI;
  }
}

/**
 * ∂(s,t,u)/∂X of a cylinder (`cylinder` true) or sphere at frame units (a, b, c), row-major into
 * M[0..8]: the shape's ∂(s,t,u)/∂(a,b,c) times the frame's dual rows d (∂(a,b,c)/∂X), unrolled (the
 * evaluation loops call it per point rather than keep 9 numbers a point). k = 1/(1 − r₀); `angular` =
 * 1/span (a sphere's: 1/2π). ∂ρ/∂(a,b) = (a, b)/ρ, ∂θ/∂(a,b) = (−b, a)/ρ²; a sphere's
 * ∂r = (a, b, c)/r and ∂φ = (c·∂ρ − ρ·∂c)/r². On the axis (ρ = 0) the θ = 0 side's limit.
 */
export function writeShapeDual(cylinder: boolean, k: number, angular: number, a: number, b: number, c: number, d: Float64Array, M: Float64Array): void {
  const rho2 = a * a + b * b, rho = Math.sqrt(rho2);
  const inv2 = rho > 0 ? angular / rho2 : 0, ra = rho > 0 ? a / rho : 1, rb = rho > 0 ? b / rho : 0;
  let f0: number, f1: number, f2: number, h0: number, h1: number, h2: number;
  if (cylinder) {
    f0 = ra * k; f1 = rb * k; f2 = 0; h0 = 0; h1 = 0; h2 = 1;
  } else {
    const r2 = rho2 + c * c, r = Math.sqrt(r2);
    if (r > 0) { const kr = k / r; f0 = a * kr; f1 = b * kr; f2 = c * kr; } else { f0 = 0; f1 = 0; f2 = k; }
    const q = r2 > 0 ? 1 / (r2 * Math.PI) : 0;
    h0 = c * ra * q; h1 = c * rb * q; h2 = -rho * q;
  }
  const g0 = -b * inv2, g1 = a * inv2;
  M[0] = f0 * d[0] + f1 * d[3] + f2 * d[6]; M[1] = f0 * d[1] + f1 * d[4] + f2 * d[7]; M[2] = f0 * d[2] + f1 * d[5] + f2 * d[8];
  M[3] = g0 * d[0] + g1 * d[3]; M[4] = g0 * d[1] + g1 * d[4]; M[5] = g0 * d[2] + g1 * d[5];
  M[6] = h0 * d[0] + h1 * d[3] + h2 * d[6]; M[7] = h0 * d[1] + h1 * d[4] + h2 * d[7]; M[8] = h0 * d[2] + h1 * d[5] + h2 * d[8];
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
