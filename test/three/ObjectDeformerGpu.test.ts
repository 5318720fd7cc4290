import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, type DeformTarget, type Lattice } from '../../src/core/index.js';
import { CpuDeformBackend, type DeformBackend, type DeformBinding } from '../../src/three/DeformBackend.js';
import { GpuDeformBackend } from '../../src/three/backends/gpu/GpuDeformBackend.js';
import { LOCAL_ATTRIBUTE } from '../../src/three/backends/gpu/materialPatcher.js';
import { ObjectDeformer } from '../../src/three/ObjectDeformer.js';
import { exportMeshes, EXPORT_FORMATS } from '../../src/app/export/exportSceneModel.js';
import { moveControlPoints } from '../../src/app/shared/latticeEdits.js';
import { installNodeShims } from '../assets/nodeShims.js';

installNodeShims();

/** A transformed multi-mesh group (one mesh with the identity, one rotated and scaled, one sharing a geometry). */
function model(): THREE.Group {
  const root = new THREE.Group();
  const red = new THREE.MeshStandardMaterial({ color: 0xff0000, name: 'red' });
  const a = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 40, 8), red);
  a.name = 'a';
  const parent = new THREE.Group();
  parent.position.set(0.3, 1, 0);
  parent.rotation.set(0.2, 0.7, -0.1);
  parent.scale.set(1.5, 1, 0.8);
  const b = new THREE.Mesh(new THREE.SphereGeometry(0.6, 16, 10), new THREE.MeshPhongMaterial({ color: 0x00ff00, name: 'green' }));
  b.name = 'b';
  parent.add(b);
  const c = new THREE.Mesh(a.geometry, red);
  c.name = 'c';
  c.position.set(-1, -0.5, 0.2);
  root.add(a, parent, c);
  return root;
}

/** The same edits as an editor session: a full evaluation after bind, then drag steps with known points. */
function edit(d: ObjectDeformer, lattice: Lattice): void {
  d.deform(lattice, true);
  for (let step = 0; step < 3; step++) {
    const moved = moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(1, 2, 1)], [0.1, 0.08 * step, -0.05]);
    d.update(lattice, moved);
  }
  d.update(lattice, moveControlPoints(lattice, [lattice.index(0, 0, 0)], [-0.2, 0.1, 0]));
}

function setup(backend: DeformBackend): { root: THREE.Group; d: ObjectDeformer; lattice: Lattice; own: Map<THREE.Mesh, THREE.Material> } {
  const root = model();
  const own = new Map<THREE.Mesh, THREE.Material>();
  root.traverse((o) => { if ((o as THREE.Mesh).isMesh) own.set(o as THREE.Mesh, (o as THREE.Mesh).material as THREE.Material); });
  const d = new ObjectDeformer(root, backend);
  const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 4, 4], padding: 0.05 });
  d.bind(lattice);
  return { root, d, lattice, own };
}

/** A GPU backend that counts its CPU evaluations. */
function countingGpu(): { backend: DeformBackend; evaluations: () => number } {
  const gpu = new GpuDeformBackend();
  let n = 0;
  const backend: DeformBackend = {
    name: 'gpu', inShader: true,
    bind(lattice, positions, normals) {
      const b = gpu.bind(lattice, positions, normals);
      const evaluate = b.evaluate.bind(b);
      b.evaluate = (l: Lattice, t: DeformTarget) => { n++; evaluate(l, t); };
      return b as DeformBinding;
    },
  };
  return { backend, evaluations: () => n };
}

describe('ObjectDeformer with the GPU backend', () => {
  it('keeps the rest shape in the attributes and draws with patched copies of the materials', () => {
    const { d, lattice, own: owned } = setup(new GpuDeformBackend());
    const meshes = [...owned.keys()];
    const rest = meshes.map((m) => Float32Array.from(m.geometry.getAttribute('position').array as Float32Array));
    const restNormals = meshes.map((m) => Float32Array.from(m.geometry.getAttribute('normal').array as Float32Array));
    const own = meshes.map((m) => owned.get(m)!);
    edit(d, lattice);
    meshes.forEach((m, i) => {
      expect(m.geometry.getAttribute('position').array).toEqual(rest[i]);
      expect(m.geometry.getAttribute('normal').array).toEqual(restNormals[i]);
      expect(m.geometry.getAttribute(LOCAL_ATTRIBUTE)).toBeDefined();
      expect(m.material).not.toBe(own[i]);
      expect(d.materialFor(m, own[i]!)).toBe(m.material); // the view style gets the same copy back
      expect(m.frustumCulled).toBe(true); // the binding keeps the bounds
    });
    // a material set later (x-ray, the volume-colour material) gets its own patched copy, made once
    const other = new THREE.MeshStandardMaterial();
    const copy = d.materialFor(meshes[0]!, other);
    expect(copy).not.toBe(other);
    expect(d.materialFor(meshes[0]!, other)).toBe(copy);
    expect(d.materialFor(meshes[0]!, [other, own[0]!])).toEqual([copy, meshes[0]!.material]);
    d.dispose();
    meshes.forEach((m, i) => expect(m.material).toBe(own[i]));
  });

  it('computes the CPU shape once per edit, only when read, and it is the CPU backend\'s full evaluation bit for bit', () => {
    const counting = countingGpu();
    const gpu = setup(counting.backend);
    const cpu = setup(new CpuDeformBackend());
    edit(gpu.d, gpu.lattice);
    edit(cpu.d, cpu.lattice);
    expect(counting.evaluations()).toBe(0); // drag steps never evaluate on the CPU
    const got = gpu.d.deformedPositionsInRoot();
    expect(counting.evaluations()).toBe(gpu.d.meshCount); // one evaluation per mesh
    // (the CPU backend's incremental drag steps round differently in the last bit; exports evaluate in full)
    cpu.d.deform(cpu.lattice, true);
    expect(got).toEqual(cpu.d.deformedPositionsInRoot());
    gpu.d.deformedPositionsInRoot();
    expect(counting.evaluations()).toBe(gpu.d.meshCount); // nothing moved: nothing recomputed
    gpu.d.update(gpu.lattice, moveControlPoints(gpu.lattice, [5], [0.1, 0, 0]));
    moveControlPoints(cpu.lattice, [5], [0.1, 0, 0]);
    cpu.d.deform(cpu.lattice, true);
    expect(gpu.d.deformedPositionsInRoot()).toEqual(cpu.d.deformedPositionsInRoot());
    expect(counting.evaluations()).toBe(2 * gpu.d.meshCount);
    // the core's own reference: evaluate each rest point
    const restArrays = gpu.d.restPositionArrays();
    const deformed = gpu.d.deformedPositionsInRoot();
    let o = 0;
    let worst = 0;
    for (const arr of restArrays) {
      for (let i = 0; i < arr.length; i += 3, o += 3) {
        const e = gpu.lattice.evaluate([arr[i]!, arr[i + 1]!, arr[i + 2]!]);
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(e[c]! - deformed[o + c]!));
      }
    }
    expect(worst).toBeLessThan(1e-5);
  });

  it.each(EXPORT_FORMATS.map((f) => [f]))('%s export bytes equal the CPU backend\'s after the same edits', async (format) => {
    const gpu = setup(new GpuDeformBackend());
    const cpu = setup(new CpuDeformBackend());
    edit(gpu.d, gpu.lattice);
    edit(cpu.d, cpu.lattice);
    gpu.d.setVolumeColors(true, 0.5); // volume colours on: exports carry the model's own colours (none)
    cpu.d.setVolumeColors(true, 0.5);
    gpu.d.deform(gpu.lattice, true);
    cpu.d.deform(cpu.lattice, true);
    const bytes = async (d: ObjectDeformer, root: THREE.Object3D) =>
      new Uint8Array(await (await d.withExportGeometry(() => exportMeshes(root, format))).arrayBuffer());
    const a = await bytes(gpu.d, gpu.root);
    const b = await bytes(cpu.d, cpu.root);
    expect(a.length).toBeGreaterThan(1000);
    expect(a).toEqual(b);
    // and the scene is put back: rest attributes, the local coordinates, patched materials
    const mesh = gpu.root.children[0] as THREE.Mesh;
    expect(mesh.geometry.getAttribute(LOCAL_ATTRIBUTE)).toBeDefined();
    expect((mesh.material as THREE.Material).name).toBe('red');
    expect(gpu.d.materialFor(mesh, (cpu.root.children[0] as THREE.Mesh).material as THREE.Material)).not.toBe(mesh.material);
  });
});
