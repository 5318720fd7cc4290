import type { AxisBases, Vec3 } from '../../../core/index.js';
import { glslFloat } from './glslNumbers.js';

/** What the shader of a cylinder or sphere depends on (not the frame: ffdDual). span: 2π for a sphere. */
export interface GpuShapeForm {
  kind: 'cylinder' | 'sphere';
  /** r₀/R in [0, 1). */
  inner: number;
  span: number;
  /** The angular axis is the periodic B-spline (a full turn, every sphere). */
  periodic: boolean;
}

/**
 * GLSL of `mat3 ffdShapeDual(vec3 v)`: ∂(s,t,u)/∂X at the encoded local coordinates v, the shader twin of
 * the core's writeShapeDual (shapeCoordinates.ts) written in (s,t,u) instead of frame units (a,b,c):
 * with ρ = r₀ + s(1 − r₀), θ = t·span (a cylinder) and r = r₀ + s(1 − r₀), θ = 2πt, φ = πu (a sphere),
 * (a, b)/ρ = (cos θ, sin θ) and the rows are those of writeShapeDual, times the frame's dual rows
 * (ffdDual). On the axis, the centre and the poles (ρ = 0 or r = 0) the same limit side as the core
 * (the angle there is 0, and the angular row 0); the poles exactly (u = 0 or 1) take sin φ = 0, as
 * shapeToFrame does (sin π is not 0 in float). Within float32 of the south pole (1 − u below ~1e-4,
 * where float32 holds 1 − u to 6e-8) the angular derivative is lost: see docs/gpu.md.
 */
export function shapeDualGlsl(form: GpuShapeForm, basis: AxisBases, counts: Vec3): string {
  // v holds s itself on a Bernstein axis, s·(n−1) on a local one, t·n on the periodic angular axis
  const decode = (a: number, e: string): string => basis[a] === 'bernstein' ? e
    : `${e} / ${glslFloat(a === 1 && form.periodic ? counts[a] : counts[a] - 1)}`;
  const I = glslFloat(form.inner), W = glslFloat(1 - form.inner), K = glslFloat(1 / (1 - form.inner));
  const head = `// ∂(s,t,u)/∂X of a ${form.kind}, as the core's writeShapeDual
mat3 ffdShapeDual(vec3 v) {
  float s = ${decode(0, 'v.x')}, t = ${decode(1, 'v.y')}, u = ${decode(2, 'v.z')};
`;
  if (form.kind === 'cylinder') {
    return `${head}  float rho = ${I} + s * ${W};
  float th = t * ${glslFloat(form.span)};
  float ct = cos(th), st = sin(th);
  vec3 f = vec3(ct, st, 0.0) * ${K};
  vec3 g = rho > 0.0 ? vec3(-st, ct, 0.0) * (${glslFloat(1 / form.span)} / rho) : vec3(0.0);
  return transpose(mat3(f, g, vec3(0.0, 0.0, 1.0))) * ffdDual;
}
`;
  }
  return `${head}  float r = ${I} + s * ${W};
  float th = t * ${glslFloat(2 * Math.PI)}, ph = u * ${glslFloat(Math.PI)};
  float ct = cos(th), st = sin(th);
  // sin near a pole from its series: GLSL's sin promises an absolute error only, and ρ = r·sin φ divides
  float q = min(ph, ${glslFloat(Math.PI)} - ph);
  float sp = u > 0.0 && u < 1.0 ? (q < 0.01 ? q * (1.0 - q * q / 6.0) : sin(ph)) : 0.0;
  float cp = u <= 0.0 ? 1.0 : u >= 1.0 ? -1.0 : cos(ph);
  float rho = r * sp;
  vec3 f = r > 0.0 ? vec3(sp * ct, sp * st, cp) * ${K} : vec3(0.0, 0.0, ${K});
  vec3 g = rho > 0.0 ? vec3(-st, ct, 0.0) * (${glslFloat(1 / (2 * Math.PI))} / rho) : vec3(0.0);
  vec3 h = r > 0.0 ? vec3(cp * ct, cp * st, -sp) * (${glslFloat(1 / Math.PI)} / r) : vec3(0.0);
  return transpose(mat3(f, g, h)) * ffdDual;
}
`;
}
