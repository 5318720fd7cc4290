import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { fitLattice, type Lattice } from '../../../src/core/index.js';
import { GpuDeformBackend, type GpuDeformBinding } from '../../../src/three/backends/gpu/GpuDeformBackend.js';
import type { DeformBackend } from '../../../src/three/DeformBackend.js';
import { ObjectDeformer } from '../../../src/three/ObjectDeformer.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';

/** Ten spheres side by side (the editor's scene of several objects), each its own mesh under one root. */
function spheres(n: number): THREE.Group {
  const root = new THREE.Group();
  for (let i = 0; i < n; i++) {
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(0.4, 12, 8), new THREE.MeshStandardMaterial());
    mesh.position.set(i, 0, 0);
    root.add(mesh);
  }
  return root;
}

/** The GPU backend, recording every binding it makes. */
function recordingGpu(): { backend: DeformBackend; bindings: GpuDeformBinding[] } {
  const gpu = new GpuDeformBackend();
  const bindings: GpuDeformBinding[] = [];
  return {
    bindings,
    backend: { name: 'gpu', inShader: true, bind: (...a) => { const b = gpu.bind(...a); bindings.push(b); return b; } },
  };
}

/** P − P⁰ of every control point, as the texture holds it (RGBA, A = 0). */
function expectedTexels(lattice: Lattice): Float32Array {
  const d = lattice.displacements();
  const out = new Float32Array(4 * lattice.count);
  for (let q = 0; q < lattice.count; q++) for (let c = 0; c < 3; c++) out[4 * q + c] = d[3 * q + c]!;
  return out;
}

describe('one lattice driving several meshes on the GPU backend', () => {
  it('shares one displacement texture (and its uniform) between every mesh: a drag step uploads the changed points once', () => {
    const { backend, bindings } = recordingGpu();
    const root = spheres(10);
    const d = new ObjectDeformer(root, backend);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 4, 4] });
    d.bind(lattice);
    d.deform(lattice, true);
    expect(bindings).toHaveLength(10);
    const texture = bindings[0]!.displacements.texture;
    for (const b of bindings) {
      expect(b.displacements.texture).toBe(texture);
      expect(b.uniforms.ffdDisplacements).toBe(bindings[0]!.uniforms.ffdDisplacements);
    }
    const version = texture.version;
    const boxesBefore = root.children.map((m) => (m as THREE.Mesh).geometry.boundingBox!.clone());
    const moved = moveControlPoints(lattice, [lattice.index(3, 3, 3)], [0, 0.5, 0]);
    d.update(lattice, moved);
    // one texture, marked once for upload, holding one changed texel range
    expect(texture.version).toBe(version + 1);
    expect(texture.updateRanges.length).toBeLessThanOrEqual(1);
    expect(bindings[0]!.displacements.texels).toEqual(expectedTexels(lattice));
    // every mesh's bounds still follow the lattice (the culling volume of the deformed shape)
    const grown = root.children.filter((m, i) => (m as THREE.Mesh).geometry.boundingBox!.max.y > boxesBefore[i]!.max.y);
    expect(grown).toHaveLength(10);
    // a sync finds the same change for every mesh (the first sends it)
    moveControlPoints(lattice, [lattice.index(0, 0, 0)], [0.1, 0, 0]);
    expect(d.deform(lattice).changed).toBe(1);
    expect(bindings[0]!.displacements.texels).toEqual(expectedTexels(lattice));
    // a rebind makes a new shared texture; the old one goes with the old bindings
    d.bind(lattice);
    const fresh = bindings.slice(10);
    expect(fresh).toHaveLength(10);
    expect(new Set(fresh.map((b) => b.displacements.texture)).size).toBe(1);
    expect(fresh[0]!.displacements.texture).not.toBe(texture);
    d.dispose();
  });

  it('a binding of another lattice structure keeps its own texture', () => {
    const gpu = new GpuDeformBackend();
    const rest = new Float32Array([0, 0, 0, 1, 1, 1]);
    const a = gpu.bind(fitLattice(rest, { counts: [4, 4, 4] }), rest);
    const b = gpu.bind(fitLattice(rest, { counts: [3, 3, 3] }), rest, undefined, { share: a });
    expect(b.displacements).not.toBe(a.displacements);
    b.dispose();
    a.dispose();
  });
});
