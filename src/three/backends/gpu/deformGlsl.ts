import { isPeriodic, type AxisBases, type BindWeights, type Lattice, type LatticeShape, type OutsideFalloffCurve, type OutsideMode, type Vec3 } from '../../../core/index.js';
import { axisEntries, axisWeightsGlsl } from './basisGlsl.js';
import { glslFloat } from './glslNumbers.js';
import { shapeDualGlsl, shapeFalloffGlsl, type GpuShapeForm } from './shapeGlsl.js';

/**
 * Where a binding's per-point scale c (X' = X + c·D) comes from: none (c = 1, the plain program), the
 * strength alone (a uniform), or per-vertex weights (the `ffdWeight` attribute) × strength, inverted or not.
 */
export type GpuWeighting = 'none' | 'strength' | 'vertex';

/**
 * What the generated shader depends on: counts, bases, outside mode (with the falloff curve), and how
 * points are weighted (not the frame, the falloff distance, the strength, the weights or the points).
 */
export interface GpuLatticeShape {
  counts: Vec3;
  basis: AxisBases;
  outside: OutsideMode;
  /** Outside mode 'falloff' only. */
  curve?: OutsideFalloffCurve;
  weighting: GpuWeighting;
  /** A cylinder or sphere (absent for a box, so box keys and GLSL stay as they were): see shapeGlsl.ts. */
  form?: GpuShapeForm;
}

/** How `weights` (as the backend's bind takes them) weight the points: see GpuWeighting. */
export function weightingOf(weights: BindWeights | undefined): GpuWeighting {
  if (!weights) return 'none';
  return weights.weights ? 'vertex' : (weights.strength ?? 1) === 1 ? 'none' : 'strength';
}

export function shapeOf(lattice: Pick<Lattice, 'counts' | 'basis' | 'outside' | 'falloff'> & { shape?: LatticeShape },
  weighting: GpuWeighting = 'none'): GpuLatticeShape {
  const shape: GpuLatticeShape = { counts: [...lattice.counts], basis: [...lattice.basis], outside: lattice.outside, weighting };
  if (lattice.outside === 'falloff') shape.curve = lattice.falloff?.curve ?? 'smooth';
  const region = lattice.shape;
  if (region && region.kind !== 'box') {
    shape.form = { kind: region.kind, inner: region.inner, span: region.kind === 'cylinder' ? region.span : 2 * Math.PI, periodic: isPeriodic(region) };
  }
  return shape;
}

/**
 * The program cache key of a shape: two materials of one kind and one shape share a program. Not the core's
 * shapeKey (which also covers the frame and says when a binding must be rebuilt).
 */
export function programKey(shape: GpuLatticeShape): string {
  // plain shapes keep their key (and program) of before weights and falloff existed
  const curve = shape.outside === 'falloff' ? `:${shape.curve ?? 'smooth'}` : '';
  const weighting = shape.weighting === 'none' ? '' : `:${shape.weighting}`;
  const f = shape.form;
  const form = f ? `:${f.kind}:${f.inner}:${f.span}` : '';
  return `ffd:${shape.counts.join('x')}:${shape.basis.join(',')}:${shape.outside}${curve}${weighting}${form}`;
}

/** The per-vertex weight attribute of a 'vertex'-weighted program (one float a vertex, w before invert and strength). */
export const WEIGHT_ATTRIBUTE = 'ffdWeight';

/** Local coordinates of points the lattice does not move (keep mode): the shader passes them through. */
export const STILL_SENTINEL = -1e30;

/** Names of the uniforms the generated code reads (see deformationGlsl). */
export const FFD_UNIFORMS = ['ffdDisplacements', 'ffdDual', 'ffdToRoot', 'ffdToLocal', 'ffdStrength', 'ffdInvertWeights', 'ffdAxes', 'ffdFalloffDistance'] as const;

/**
 * GLSL of the scale c = w′·s·φ of a weighted or falloff shape: `float ffdScale(vec3 v, out vec3 grad)`
 * (grad = ∇c in root space, the weight taken as locally constant), as the core's bindPoints and
 * outsideScale: w′ = (invert ? 1 − w : w), φ from the distance |A·(L − clamp L)| to the box. The
 * caller leaves points with c ≤ 0 at rest.
 */
function scaleGlsl(shape: GpuLatticeShape): string {
  const lasts = shape.counts.map((n) => n - 1);
  let out = '';
  if (shape.weighting === 'vertex') out += `in float ${WEIGHT_ATTRIBUTE};\nuniform bool ffdInvertWeights;\n`;
  if (shape.weighting !== 'none') out += 'uniform float ffdStrength;\n';
  const falloff = shape.outside === 'falloff';
  if (falloff && shape.form) out += shapeFalloffGlsl(shape.form, shape.curve ?? 'smooth');
  else if (falloff) {
    // the offset beyond the box along one axis, in s units, from the encoded coordinate (s, or s·(n−1))
    const beyond = (a: number, e: string): string => shape.basis[a] === 'bernstein'
      ? `(${e} < 0.0 ? ${e} : ${e} > 1.0 ? ${e} - 1.0 : 0.0)`
      : `(${e} < 0.0 ? ${e} : ${e} > ${glslFloat(lasts[a]!)} ? ${e} - ${glslFloat(lasts[a]!)} : 0.0) / ${glslFloat(lasts[a]!)}`;
    const phi = shape.curve === 'linear' ? ['1.0 - x', '-1.0'] : ['1.0 - x * x * (3.0 - 2.0 * x)', '-6.0 * x * (1.0 - x)'];
    out += `uniform mat3 ffdAxes;
uniform float ffdFalloffDistance;
// φ(dist / d) outside the box (1 inside), ∇φ into grad; as the core's outsideScale
float ffdFalloff(vec3 v, out vec3 grad) {
  grad = vec3(0.0);
  vec3 o = vec3(${beyond(0, 'v.x')}, ${beyond(1, 'v.y')}, ${beyond(2, 'v.z')});
  if (o == vec3(0.0)) return 1.0;
  vec3 off = ffdAxes * o;
  float dist = length(off);
  if (dist == 0.0) return 1.0;
  float x = dist / ffdFalloffDistance;
  if (!(x < 1.0)) return 0.0;
  vec3 q = transpose(ffdAxes) * (off / dist);
  q = vec3(o.x == 0.0 ? 0.0 : q.x, o.y == 0.0 ? 0.0 : q.y, o.z == 0.0 ? 0.0 : q.z);
  grad = (${phi[1]}) / ffdFalloffDistance * (transpose(ffdDual) * q);
  return ${phi[0]};
}
`;
  }
  const weight = shape.weighting === 'vertex' ? `(ffdInvertWeights ? 1.0 - ${WEIGHT_ATTRIBUTE} : ${WEIGHT_ATTRIBUTE}) * ffdStrength`
    : shape.weighting === 'strength' ? 'ffdStrength' : '1.0';
  return `${out}float ffdScale(vec3 v, out vec3 grad) {
  grad = vec3(0.0);
  float c = ${weight};
  if (!(c > 0.0)) return 0.0;
${falloff ? '  vec3 g;\n  float f = ffdFalloff(v, g);\n  grad = c * g;\n  c *= f;\n' : ''}  return c;
}
`;
}

/**
 * The deformation as GLSL ES 3.00, generated once per lattice shape and used unchanged by the material
 * patcher (three.js) and by the transform-feedback agreement test. It declares:
 *
 *   uniform highp sampler2D ffdDisplacements  P − P⁰, RGBA32F, texel (j·nz + k, i) = control point (i,j,k)
 *   uniform mat3 ffdDual                      ∂(s,t,u)/∂X in the lattice's (root) space
 *   uniform mat3 ffdToRoot, ffdToLocal        the mesh's linear part to root space, and its inverse
 *   vec3 ffdDisplacement(vec3 v)              D = Σ w w w d, at the encoded local coordinates v
 *   vec3 ffdDisplacementDerivatives(vec3 v, out vec3 ds, out vec3 dt, out vec3 du)
 *   void ffdDeformPosition(v, position, out pos)
 *   void ffdDeform(v, position, normal, out pos, out nrm, out detJ, out mat3 jLocal)
 *   vec3 ffdVolumeColor(float detJ, float range)   as volumeColors.ts
 *
 * position/normal are the mesh's rest attributes in its own space; the results are in that space too
 * (normals as ObjectDeformer's CPU path: to root, cof(J)·n normalised, back with Rᵀ, normalised).
 */
export function deformationGlsl(shape: GpuLatticeShape): string {
  const [nx, ny, nz] = shape.counts;
  const [kx, ky, kz] = shape.basis;
  const mx = axisEntries(kx, nx), my = axisEntries(ky, ny), mz = axisEntries(kz, nz);
  const form = shape.form;
  const periodic = form?.periodic === true;
  const node = (kind: string, n: number, e: string, first: string, wraps = false): string =>
    kind === 'bernstein' ? e : wraps ? `(${first} + ${e} + ${n}) % ${n}` : `clamp(${first} + ${e}, 0, ${n - 1})`;
  const nodeY = (e: string): string => node(ky, ny, e, 'fy', periodic);
  // shaped: Σ dw = 0, so the t and u derivatives sum dw·(d − d of the first t or u entry at the same other
  // nodes); a group tied onto the axis, the centre or a pole then adds exactly 0 (not d·Σdw's float32
  // rounding, which ∂(t,u)/∂X ~ 1/ρ would blow up)
  // keep mode and falloff's far points come encoded as STILL_SENTINEL: the core's decision, not redone in float32
  const sentinel = shape.outside !== 'extend';
  const scaled = shape.weighting !== 'none' || shape.outside === 'falloff';
  const restPos = 'pos = position; return;';
  const restFull = 'pos = position; nrm = ffdUnit(normal); detJ = 1.0; jLocal = mat3(1.0); return;';
  const isStill = `v.x < ${glslFloat(STILL_SENTINEL / 10)}`;
  // with a scale sc (c = w′·s·φ), points with c ≤ 0 keep their rest attributes (not moved by 0·D)
  const still = (sentinel ? `  if (${isStill}) { ${restPos} }\n` : '')
    + (scaled ? `  vec3 gc;\n  float sc = ffdScale(v, gc);\n  if (!(sc > 0.0)) { ${restPos} }\n` : '');
  const stillFull = (sentinel ? `  if (${isStill}) { ${restFull} }\n` : '')
    + (scaled ? `  vec3 gc;\n  float sc = ffdScale(v, gc);\n  if (!(sc > 0.0)) { ${restFull} }\n` : '');
  const moved = (d: string): string => scaled ? `(sc * ${d})` : d;
  // J = I + c·G·M (+ D ⊗ ∇c where c depends on X: the falloff), as the core's writeDerived
  const dual = form ? 'ffdShapeDual(v)' : 'ffdDual';
  const jacobian = !scaled ? `mat3(1.0) + mat3(S, T, U) * ${dual}`
    : `mat3(1.0) + sc * (mat3(S, T, U) * ${dual})${shape.outside === 'falloff' ? ' + outerProduct(D, gc)' : ''}`;
  const weights = `  int fx, fy, fz;
  float wx[${mx}], dx[${mx}], wy[${my}], dy[${my}], wz[${mz}], dz[${mz}];
  ffdAxisX(v.x, fx, wx, dx); ffdAxisY(v.y, fy, wy, dy); ffdAxisZ(v.z, fz, wz, dz);
`;
  return `// latticework FFD ${programKey(shape)}
uniform highp sampler2D ffdDisplacements;
uniform mat3 ffdDual;
uniform mat3 ffdToRoot;
uniform mat3 ffdToLocal;
${form ? shapeDualGlsl(form, shape.basis, shape.counts) : ''}${scaled ? scaleGlsl(shape) : ''}
${axisWeightsGlsl('X', kx, nx)}
${axisWeightsGlsl('Y', ky, ny, periodic)}
${axisWeightsGlsl('Z', kz, nz)}
vec3 ffdFetch(int i, int j, int k) {
  return texelFetch(ffdDisplacements, ivec2(j * ${nz} + k, i), 0).xyz;
}

vec3 ffdDisplacement(vec3 v) {
${weights}  vec3 X = vec3(0.0);
  for (int a = 0; a < ${mx}; a++) {
    int i = ${node(kx, nx, 'a', 'fx')};
    vec3 ax = vec3(0.0);
    for (int b = 0; b < ${my}; b++) {
      int j = ${nodeY('b')};
      vec3 bx = vec3(0.0);
      for (int c = 0; c < ${mz}; c++) bx += wz[c] * ffdFetch(i, j, ${node(kz, nz, 'c', 'fz')});
      ax += wy[b] * bx;
    }
    X += wx[a] * ax;
  }
  return X;
}

// contracted axis by axis, as the core's FieldEvaluator.displacementAndDerivatives
vec3 ffdDisplacementDerivatives(vec3 v, out vec3 S, out vec3 T, out vec3 U) {
${weights}  vec3 X = vec3(0.0);
  S = vec3(0.0); T = vec3(0.0); U = vec3(0.0);
  for (int a = 0; a < ${mx}; a++) {
    int i = ${node(kx, nx, 'a', 'fx')};
    vec3 f = vec3(0.0), g = vec3(0.0), h = vec3(0.0);
${form ? `    vec3 ref[${mz}];\n    for (int c = 0; c < ${mz}; c++) ref[c] = ffdFetch(i, ${nodeY('0')}, ${node(kz, nz, 'c', 'fz')});\n` : ''}    for (int b = 0; b < ${my}; b++) {
      int j = ${nodeY('b')};
      vec3 e = vec3(0.0), p = vec3(0.0)${form ? ', q = vec3(0.0)' : ''};
${form ? `      vec3 d0 = ffdFetch(i, j, ${node(kz, nz, '0', 'fz')});\n` : ''}      for (int c = 0; c < ${mz}; c++) {
        vec3 d = ffdFetch(i, j, ${node(kz, nz, 'c', 'fz')});
        e += wz[c] * d; p += dz[c] * ${form ? '(d - d0)' : 'd'};${form ? ' q += wz[c] * (d - ref[c]);' : ''}
      }
      f += wy[b] * e; g += dy[b] * ${form ? 'q' : 'e'}; h += wy[b] * p;
    }
    X += wx[a] * f; S += dx[a] * f; T += wx[a] * g; U += wx[a] * h;
  }
  return X;
}

vec3 ffdUnit(vec3 n) {
  float len = length(n);
  return len > 0.0 ? n / len : vec3(0.0);
}

void ffdDeformPosition(vec3 v, vec3 position, out vec3 pos) {
${still}  pos = position + ffdToLocal * ${moved('ffdDisplacement(v)')};
}

void ffdDeform(vec3 v, vec3 position, vec3 normal, out vec3 pos, out vec3 nrm, out float detJ, out mat3 jLocal) {
${stillFull}  vec3 S, T, U;
  vec3 D = ffdDisplacementDerivatives(v, S, T, U);
  pos = position + ffdToLocal * ${moved('D')};
  // J = I + G·M with G = [∂D/∂s ∂D/∂t ∂D/∂u] and M = ∂(s,t,u)/∂X; its columns a, b, c
  mat3 J = ${jacobian};
  vec3 a = J[0], b = J[1], c = J[2];
  vec3 bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
  detJ = dot(a, bc);
  vec3 n = ffdUnit(transpose(ffdToLocal) * normal);
  nrm = ffdUnit(transpose(ffdToRoot) * ffdUnit(n.x * bc + n.y * ca + n.z * ab));
  jLocal = ffdToLocal * J * ffdToRoot;
}

vec3 ffdVolumeColor(float detJ, float range) {
  if (!(detJ > 0.0)) return vec3(0.9, 0.0, 0.0);
  float t = clamp(log2(detJ) / range, -1.0, 1.0);
  vec3 c = t < 0.0 ? vec3(0.15, 0.4, 1.0) : vec3(1.0, 0.5, 0.05);
  return vec3(1.0) + (c - vec3(1.0)) * abs(t);
}
`;
}
