import type { AxisBases, OutsideFalloffCurve, Vec3 } from '../../../core/index.js';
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
  const head = `// (s,t,u) from the encoded v
vec3 ffdShapeLocal(vec3 v) {
  return vec3(${decode(0, 'v.x')}, ${decode(1, 'v.y')}, ${decode(2, 'v.z')});
}

// ∂(s,t,u)/∂X of a ${form.kind}, as the core's writeShapeDual
mat3 ffdShapeDual(vec3 v) {
  vec3 L = ffdShapeLocal(v);
  float s = L.x, t = L.y, u = L.z;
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

/**
 * GLSL of `float ffdFalloff(vec3 v, out vec3 grad)` for a cylinder or sphere: the core's shapeOutsideScale
 * (shapeFalloff.ts) line by line: dist² = (R(1 − r₀)·e_s)² + (h·e_u)² + (R·ρ·span·e_t)² with e the excess
 * beyond [0, 1], R = |S| and h = |U| (columns of ffdAxes), ∇φ = φ′/d · (∂(s,t,u)/∂X)ᵀ·∂dist/∂(s,t,u).
 */
export function shapeFalloffGlsl(form: GpuShapeForm, curve: OutsideFalloffCurve): string {
  const phi = curve === 'linear' ? ['1.0 - x', '-1.0'] : ['1.0 - x * x * (3.0 - 2.0 * x)', '-6.0 * x * (1.0 - x)'];
  const span = glslFloat(form.kind === 'cylinder' ? form.span : 0), W = glslFloat(1 - form.inner);
  const excess = (e: string): string => `(${e} < 0.0 ? ${e} : ${e} > 1.0 ? ${e} - 1.0 : 0.0)`;
  return `uniform mat3 ffdAxes;
uniform float ffdFalloffDistance;
// φ(dist / d) outside the ${form.kind} (1 inside), ∇φ into grad; as the core's shapeOutsideScale
float ffdFalloff(vec3 v, out vec3 grad) {
  grad = vec3(0.0);
  vec3 L = ffdShapeLocal(v);
  vec3 e = vec3(${excess('L.x')}, ${excess('L.y')}, ${excess('L.z')});
  if (e == vec3(0.0)) return 1.0;
  float R = length(ffdAxes[0]), lr = R * ${W}, lh = length(ffdAxes[2]);
  float rho = ${glslFloat(form.inner)} + L.x * ${W};
  float la = R * rho * ${span};
  float dist = sqrt(lr * lr * e.x * e.x + lh * lh * e.z * e.z + la * la * e.y * e.y);
  if (dist == 0.0) return 1.0;
  float x = dist / ffdFalloffDistance;
  if (!(x < 1.0)) return 0.0;
  // ∂dist/∂(s,t,u); the arc term's length depends on s through ρ
  vec3 q = vec3(lr * lr * e.x + la * R * ${span} * ${W} * e.y * e.y, la * la * e.y, lh * lh * e.z) / dist;
  grad = (${phi[1]}) / ffdFalloffDistance * (transpose(ffdShapeDual(v)) * q);
  return ${phi[0]};
}
`;
}
