import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { Lattice } from '../../../src/core/index.js';
import { deformationGlsl, programKey, shapeOf } from '../../../src/three/backends/gpu/deformGlsl.js';
import { canPatch, patchMaterial, patchShader, type FfdUniforms } from '../../../src/three/backends/gpu/materialPatcher.js';

const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [4, 4, 4], basis: ['bernstein', 'bspline', 'catmull-rom'] });
const glsl = deformationGlsl(shapeOf(lattice));
const key = programKey(shapeOf(lattice));

function uniforms(): FfdUniforms {
  return {
    ffdDisplacements: { value: new THREE.Texture() }, ffdDual: { value: new THREE.Matrix3() }, ffdToRoot: { value: new THREE.Matrix3() },
    ffdToLocal: { value: new THREE.Matrix3() }, ffdVolumeOn: { value: false }, ffdVolumeRange: { value: 1 },
    ffdStrength: { value: 1 }, ffdInvertWeights: { value: false }, ffdAxes: { value: new THREE.Matrix3() }, ffdFalloffDistance: { value: 1 },
  };
}

function shaderOf(lib: { vertexShader: string; fragmentShader: string; uniforms: Record<string, THREE.IUniform> }) {
  return { vertexShader: lib.vertexShader, fragmentShader: lib.fragmentShader, uniforms: THREE.UniformsUtils.clone(lib.uniforms) };
}

describe('material patcher', () => {
  it.each(['standard', 'physical', 'basic', 'lambert', 'phong', 'toon', 'normal', 'matcap', 'points', 'dashed', 'shadow', 'depth', 'distance'] as const)('patches ShaderLib.%s', (name) => {
    const shader = shaderOf(THREE.ShaderLib[name]);
    const u = uniforms();
    const variant = name === 'depth' ? 'depth' : name === 'distance' ? 'distance' : 'surface';
    patchShader(shader, glsl, u, variant);
    const vs = shader.vertexShader;
    expect(vs).toMatch(/void main\(\) \{\n {2}ffdRun\(\);/);
    expect(vs).not.toContain('#include <begin_vertex>');
    expect(vs).not.toContain('#include <beginnormal_vertex>');
    expect(vs).toContain('vec3 transformed = ffdPosition;');
    if (THREE.ShaderLib[name].vertexShader.includes('#include <beginnormal_vertex>')) expect(vs).toContain('vec3 objectNormal = ffdNormal;');
    expect(vs).toContain(variant === 'surface' ? 'ffdDeform(ffdLocal' : 'ffdDeformPosition(ffdLocal');
    expect(shader.uniforms.ffdDisplacements).toBe(u.ffdDisplacements); // shared objects: values set once reach every program
    if (variant === 'surface' && THREE.ShaderLib[name].fragmentShader.includes('#include <color_fragment>')) {
      expect(shader.fragmentShader).toContain('if ( ffdVolumeOn ) diffuseColor.rgb *= vFfdVolumeColor;');
    }
  });

  it('clones, keeps the source\'s own onBeforeCompile, and keys programs by shape and variant', () => {
    const source = new THREE.MeshStandardMaterial({ color: 0x336699 });
    const seen: string[] = [];
    source.onBeforeCompile = (s) => { seen.push('own'); s.vertexShader = `// own\n${s.vertexShader}`; };
    const patched = patchMaterial(source, glsl, key, uniforms(), 'surface');
    expect(patched).not.toBe(source);
    expect(patched.color.getHex()).toBe(0x336699);
    const shader = shaderOf(THREE.ShaderLib.standard);
    patched.onBeforeCompile(shader as never, undefined as never);
    expect(seen).toEqual(['own']);
    expect(shader.vertexShader).toContain('// own');
    expect(shader.vertexShader).toContain('ffdRun();');
    expect(patched.customProgramCacheKey()).toContain(key);
    const other = deformationGlsl(shapeOf(lattice.with({ counts: [5, 4, 4] })));
    expect(patchMaterial(source, other, programKey(shapeOf(lattice.with({ counts: [5, 4, 4] }))), uniforms(), 'surface').customProgramCacheKey())
      .not.toBe(patched.customProgramCacheKey());
    expect(patchMaterial(source, glsl, key, uniforms(), 'depth').customProgramCacheKey()).not.toBe(patched.customProgramCacheKey());
  });

  it('leaves raw shaders alone', () => {
    expect(canPatch(new THREE.RawShaderMaterial({ vertexShader: 'void main() {}', fragmentShader: 'void main() {}' }))).toBe(false);
    expect(canPatch(new THREE.ShaderMaterial({ vertexShader: 'void main() { gl_Position = vec4(0.0); }' }))).toBe(false);
    expect(canPatch(new THREE.MeshPhongMaterial())).toBe(true);
  });
});

describe('generated GLSL', () => {
  it('has one weight function per axis sized by its basis, and the shape in its key', () => {
    expect(glsl).toContain('void ffdAxisX(float s, out int first, out float w[4], out float dw[4])');
    expect(glsl).toContain('void ffdAxisY(float x, out int first, out float w[4], out float dw[4])');
    expect(glsl).toContain('const float FFD_CX[4] = float[4](1.0, 3.0, 3.0, 1.0);');
    expect(key).toBe('ffd:4x4x4:bernstein,bspline,catmull-rom:keep');
    expect(glsl).toContain('ivec2(j * 4 + k, i)');
    // keep mode passes the sentinel points through; extend mode has no such branch
    expect(glsl).toContain('if (v.x < ');
    expect(deformationGlsl(shapeOf(lattice.with({ outside: 'extend' })))).not.toContain('if (v.x < ');
  });
});
