import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { FfdError } from '../../../src/core/index.js';
import { CpuDeformBackend, GpuDeformBackend } from '../../../src/three/index.js';
import { LOCAL_ATTRIBUTE } from '../../../src/three/backends/gpu/materialPatcher.js';
import { randomLattice, rng } from '../../core/helpers.js';

function sphere(): THREE.Mesh {
  return new THREE.Mesh(new THREE.SphereGeometry(0.8, 24, 12), new THREE.MeshStandardMaterial({ color: 0xff8800 }));
}

function setup() {
  const random = rng(21);
  const mesh = sphere();
  const lattice = randomLattice(random, [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0);
  // a frame around the sphere: the helpers' random frame is not, so build one
  const boxed = lattice.with({ frame: { origin: [-1, -1, -1], axes: [[2, 0, 0], [0, 2, 0], [0, 0, 2]] } });
  const pos = mesh.geometry.getAttribute('position').array as Float32Array;
  const nor = mesh.geometry.getAttribute('normal').array as Float32Array;
  return { mesh, lattice: boxed, pos, nor };
}

describe('GpuDeformBackend', () => {
  it('evaluate() is the CPU backend\'s result (for exports); sync() only moves the lattice to the GPU', () => {
    const { lattice, pos, nor } = setup();
    lattice.setPoint(lattice.index(3, 3, 3), [1.5, 1.4, 1.2]);
    const gpu = new GpuDeformBackend().bind(lattice, pos, nor);
    const cpu = new CpuDeformBackend().bind(lattice, pos, nor);
    const a = { positions: new Float32Array(pos.length), normals: new Float32Array(pos.length), detJ: new Float32Array(pos.length / 3) };
    const b = { positions: new Float32Array(pos.length), normals: new Float32Array(pos.length), detJ: new Float32Array(pos.length / 3) };
    gpu.evaluate(lattice, a);
    cpu.evaluate(lattice, b);
    expect(a).toEqual(b);
    const untouched = { positions: new Float32Array(pos.length) };
    lattice.setPoint(lattice.index(0, 0, 0), [-1.2, -1.1, -1]);
    expect(gpu.sync(lattice, untouched)).toBe(1);
    expect(untouched.positions.every((v) => v === 0)).toBe(true);
    expect(gpu.sync(lattice, untouched)).toBe(0);
    expect(gpu.shader).toBe(gpu);
  });

  it('attach patches copies of the materials, adds the attribute and keeps the bounds; detach puts everything back', () => {
    const { mesh, lattice, pos, nor } = setup();
    const own = mesh.material as THREE.Material;
    const binding = new GpuDeformBackend().bind(lattice, pos, nor);
    binding.shader.attach(mesh);
    expect(mesh.material).not.toBe(own);
    expect((mesh.material as THREE.MeshStandardMaterial).color.getHex()).toBe(0xff8800);
    expect(mesh.customDepthMaterial).toBeInstanceOf(THREE.MeshDepthMaterial);
    expect(mesh.customDistanceMaterial).toBeInstanceOf(THREE.MeshDistanceMaterial);
    expect(mesh.geometry.getAttribute(LOCAL_ATTRIBUTE).count).toBe(pos.length / 3);
    expect(mesh.frustumCulled).toBe(true);
    const restBox = new THREE.Box3().setFromBufferAttribute(mesh.geometry.getAttribute('position') as THREE.BufferAttribute);
    expect(mesh.geometry.boundingBox!.equals(restBox)).toBe(true);
    // a drag: the bounds grow to hold the new shape, without touching the positions
    lattice.setPoint(lattice.index(3, 3, 3), [3, 3, 3]);
    binding.sync(lattice, { positions: new Float32Array(0) });
    const cpu = new Float32Array(pos.length);
    new CpuDeformBackend().bind(lattice, pos).evaluate(lattice, { positions: cpu });
    const v = new THREE.Vector3();
    for (let i = 0; i < cpu.length; i += 3) expect(mesh.geometry.boundingBox!.containsPoint(v.fromArray(cpu, i))).toBe(true);
    expect(mesh.geometry.boundingBox!.max.x).toBeGreaterThan(restBox.max.x + 1);
    expect(mesh.geometry.boundingSphere!.containsPoint(v.set(1.5, 1.5, 1.5).multiplyScalar(0.5))).toBe(true);
    binding.shader.setVolumeColors(true, 2);
    expect(binding.uniforms.ffdVolumeOn.value).toBe(true);
    binding.shader.detach(mesh);
    expect(mesh.material).toBe(own);
    expect(mesh.customDepthMaterial).toBeUndefined();
    expect(mesh.geometry.getAttribute(LOCAL_ATTRIBUTE)).toBeUndefined();
    expect(mesh.geometry.boundingBox!.equals(restBox)).toBe(true);
  });

  it('bounds in mesh space when the mesh has its own transform', () => {
    const { mesh, lattice, pos, nor } = setup();
    const toRoot = new THREE.Matrix4().makeTranslation(2, 0, 0);
    const root = new Float32Array(pos.length);
    for (let i = 0; i < pos.length; i += 3) { root[i] = pos[i]! + 2; root[i + 1] = pos[i + 1]!; root[i + 2] = pos[i + 2]!; }
    const boxed = lattice.with({ frame: { origin: [1, -1, -1], axes: [[2, 0, 0], [0, 2, 0], [0, 0, 2]] } });
    const binding = new GpuDeformBackend().bind(boxed, root, nor);
    binding.shader.attach(mesh, toRoot);
    expect(mesh.geometry.boundingBox!.min.x).toBeCloseTo(-0.8, 5);
    expect(binding.uniforms.ffdToLocal.value.elements).toEqual(new THREE.Matrix3().elements);
  });

  it('refuses a changed lattice shape, a mesh of another size, and use after dispose', () => {
    const { lattice, pos, nor } = setup();
    const binding = new GpuDeformBackend().bind(lattice, pos, nor);
    expect(() => binding.sync(lattice.with({ outside: 'extend' }), { positions: new Float32Array(0) })).toThrow(FfdError);
    expect(() => binding.shader.attach(new THREE.Mesh(new THREE.BoxGeometry()))).toThrow(/vertices/);
    binding.dispose();
    expect(() => binding.sync(lattice, { positions: new Float32Array(0) })).toThrow(/dispose/);
  });
});
