import * as THREE from 'three';

/** Which pass a patched material draws: the surface itself, or the shadow maps (depth, point-light distance). */
export type PatchVariant = 'surface' | 'depth' | 'distance';

/** The uniform objects shared by every material patched for one binding (values change, objects do not). */
export interface FfdUniforms {
  ffdDisplacements: { value: THREE.Texture };
  ffdDual: { value: THREE.Matrix3 };
  ffdToRoot: { value: THREE.Matrix3 };
  ffdToLocal: { value: THREE.Matrix3 };
  ffdVolumeOn: { value: boolean };
  ffdVolumeRange: { value: number };
  /** Weighted programs: the strength s, and whether w′ = 1 − w. */
  ffdStrength: { value: number };
  ffdInvertWeights: { value: boolean };
  /** Falloff programs: the frame's axes as columns (local offset → root space), and the distance d. */
  ffdAxes: { value: THREE.Matrix3 };
  ffdFalloffDistance: { value: number };
}

/** The per-vertex local coordinates attribute (see localAttribute.ts). */
export const LOCAL_ATTRIBUTE = 'ffdLocal';

const MAIN = /void\s+main\s*\(\s*\)\s*\{/;

function replaceOnce(source: string, what: string, by: string, where: string): string {
  if (!source.includes(what)) throw new Error(`latticework GPU backend: ${where} has no "${what}" to patch (three.js chunk changed?)`);
  return source.replace(what, by);
}

/** begin_vertex / beginnormal_vertex with the rest attributes swapped for the deformed ones. */
function beginVertex(): string {
  return replaceOnce(THREE.ShaderChunk.begin_vertex, 'vec3 transformed = vec3( position );', 'vec3 transformed = ffdPosition;', 'begin_vertex');
}

function beginNormalVertex(): string {
  let chunk = replaceOnce(THREE.ShaderChunk.beginnormal_vertex, 'vec3 objectNormal = vec3( normal );', 'vec3 objectNormal = ffdNormal;', 'beginnormal_vertex');
  // tangents are carried by J (in the mesh's space), as edge vectors are
  chunk = replaceOnce(chunk, 'vec3 objectTangent = vec3( tangent.xyz );', 'vec3 objectTangent = ffdJacobian * tangent.xyz;', 'beginnormal_vertex');
  return chunk;
}

/** The vertex-stage code for one variant: declarations, the generated deformation and ffdRun(). */
function vertexHeader(glsl: string, variant: PatchVariant): string {
  const run = variant === 'surface'
    ? `void ffdRun() {
  float detJ;
  ffdDeform(${LOCAL_ATTRIBUTE}, position, normal, ffdPosition, ffdNormal, detJ, ffdJacobian);
  vFfdDetJ = detJ;
  vFfdVolumeColor = ffdVolumeOn ? ffdVolumeColor(detJ, ffdVolumeRange) : vec3(1.0);
}`
    // shadow passes need positions only (half the work); a displacement map there sees the rest normal
    : `void ffdRun() {
  ffdDeformPosition(${LOCAL_ATTRIBUTE}, position, ffdPosition);
  ffdNormal = normal; ffdJacobian = mat3(1.0);
}`;
  return `in vec3 ${LOCAL_ATTRIBUTE};
uniform bool ffdVolumeOn;
uniform float ffdVolumeRange;
out vec3 vFfdVolumeColor;
out float vFfdDetJ;
vec3 ffdPosition;
vec3 ffdNormal;
mat3 ffdJacobian;
${glsl}
${run}
`;
}

/** Can this material be patched? Raw shaders and shader materials without three's chunks cannot. */
export function canPatch(material: THREE.Material): boolean {
  const m = material as THREE.ShaderMaterial;
  if ((m as { isRawShaderMaterial?: boolean }).isRawShaderMaterial) return false;
  if (m.isShaderMaterial) return MAIN.test(m.vertexShader) && m.vertexShader.includes('#include <begin_vertex>');
  return true;
}

/**
 * Rewrites a three.js shader object (as onBeforeCompile receives it) so the vertex stage deforms: the
 * generated GLSL runs once at the top of main(), begin_vertex / beginnormal_vertex read its results, so
 * every later chunk (morph, skinning, instancing, displacement map, projection, shadows, lighting) works
 * on the deformed mesh. The surface variant also lets the fragment stage show the volume colours
 * (det J, as volumeColors.ts) in place of vertex colours while they are on.
 */
export function patchShader(shader: { vertexShader: string; fragmentShader: string; uniforms: Record<string, THREE.IUniform> },
  glsl: string, uniforms: FfdUniforms, variant: PatchVariant): void {
  Object.assign(shader.uniforms, uniforms);
  let vs = vertexHeader(glsl, variant) + shader.vertexShader;
  if (!MAIN.test(vs)) throw new Error('latticework GPU backend: vertex shader has no main()');
  vs = vs.replace(MAIN, 'void main() {\n  ffdRun();');
  vs = replaceOnce(vs, '#include <begin_vertex>', beginVertex(), 'vertex shader');
  if (vs.includes('#include <beginnormal_vertex>')) vs = vs.replace('#include <beginnormal_vertex>', beginNormalVertex());
  shader.vertexShader = vs;
  if (variant === 'surface' && shader.fragmentShader.includes('#include <color_fragment>')) {
    shader.fragmentShader = `in vec3 vFfdVolumeColor;\nuniform bool ffdVolumeOn;\n${shader.fragmentShader}`.replace('#include <color_fragment>',
      'if ( ffdVolumeOn ) diffuseColor.rgb *= vFfdVolumeColor;\nelse {\n#include <color_fragment>\n}');
  }
}

/**
 * A patched copy of `source` (its own instance, so per-mesh uniforms are uploaded per draw: three.js skips
 * the upload between two draws of one material). Any onBeforeCompile of the source still runs first. The
 * program cache key adds the lattice shape and variant, so meshes of one shape share programs.
 */
export function patchMaterial<M extends THREE.Material>(source: M, glsl: string, key: string, uniforms: FfdUniforms, variant: PatchVariant): M {
  const material = source.clone() as M;
  const own = source.onBeforeCompile.bind(source);
  const hadOwn = source.onBeforeCompile !== THREE.Material.prototype.onBeforeCompile;
  const ownKey = source.customProgramCacheKey();
  material.onBeforeCompile = (shader, renderer) => {
    if (hadOwn) own(shader, renderer);
    patchShader(shader, glsl, uniforms, variant);
  };
  material.customProgramCacheKey = () => `${hadOwn ? ownKey : ''}|${key}|${variant}`;
  material.name = source.name;
  return material;
}

/** Patched depth and distance materials, so shadows are cast by the deformed shape. */
export function shadowMaterials(glsl: string, key: string, uniforms: FfdUniforms): { depth: THREE.MeshDepthMaterial; distance: THREE.MeshDistanceMaterial } {
  return {
    depth: patchMaterial(new THREE.MeshDepthMaterial(), glsl, key, uniforms, 'depth'),
    distance: patchMaterial(new THREE.MeshDistanceMaterial(), glsl, key, uniforms, 'distance'),
  };
}
