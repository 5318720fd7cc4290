import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { positions as bunnyPositions } from 'bunny';
import { BUILTIN_MODELS, createBuiltinModel } from '../../../src/app/assets/builtinModels.js';

function meshes(root: THREE.Object3D): THREE.Mesh[] {
  const out: THREE.Mesh[] = [];
  root.traverse((o) => { if ((o as THREE.Mesh).isMesh) out.push(o as THREE.Mesh); });
  return out;
}

describe('createBuiltinModel', () => {
  it.each(BUILTIN_MODELS.map((n) => [n]))('%s is centred, ~2 units, with normals and a standard material', (name) => {
    const group = createBuiltinModel(name);
    expect(group.name).toBe(name);
    const parts = meshes(group);
    expect(parts.length).toBeGreaterThanOrEqual(1);
    const box = new THREE.Box3().setFromObject(group);
    const size = box.getSize(new THREE.Vector3());
    expect(Math.max(size.x, size.y, size.z)).toBeCloseTo(2, 5);
    const centre = box.getCenter(new THREE.Vector3());
    expect(centre.length()).toBeLessThan(1e-5);
    for (const mesh of parts) {
      const g = mesh.geometry;
      const position = g.getAttribute('position');
      const normal = g.getAttribute('normal');
      expect(position.count).toBeGreaterThan(500); // enough tessellation to bend smoothly
      expect(normal.count).toBe(position.count);
      for (let i = 0; i < normal.count; i += 97) {
        const n = new THREE.Vector3().fromBufferAttribute(normal, i);
        expect(n.length()).toBeCloseTo(1, 3);
      }
      expect(mesh.material).toBeInstanceOf(THREE.MeshStandardMaterial);
      expect(mesh.matrix.equals(new THREE.Matrix4())).toBe(true);
    }
  });

  it('gives the meshes distinct colours across models', () => {
    const colours = new Set(BUILTIN_MODELS.flatMap((n) =>
      meshes(createBuiltinModel(n)).map((m) => (m.material as THREE.MeshStandardMaterial).color.getHex())));
    expect(colours.size).toBeGreaterThanOrEqual(BUILTIN_MODELS.length);
  });

  it('teapot has body and lid meshes; box bends (16 segments per side)', () => {
    expect(meshes(createBuiltinModel('teapot')).map((m) => m.name)).toEqual(['teapot-body', 'teapot-lid']);
    const box = meshes(createBuiltinModel('box'))[0].geometry;
    expect(box.getAttribute('position').count).toBe(6 * 17 * 17);
    expect(box.getAttribute('uv')).toBeDefined();
  });

  it('bunny comes from the npm package, indexed', () => {
    const g = meshes(createBuiltinModel('bunny'))[0].geometry;
    expect(g.index).not.toBeNull();
    expect(g.getAttribute('position').count).toBe(bunnyPositions.length); // the package's ~1.8k-vertex bunny
  });

  it.each([[1_000], [50_000], [1_000_000]])('sphere detail %i gives about that many vertices', (detail) => {
    const count = meshes(createBuiltinModel('sphere', { detail }))[0].geometry.getAttribute('position').count;
    expect(Math.abs(count - detail) / detail).toBeLessThan(0.05);
  });

  it('returns independent geometry each call', () => {
    const a = meshes(createBuiltinModel('box'))[0].geometry;
    const b = meshes(createBuiltinModel('box'))[0].geometry;
    expect(a).not.toBe(b);
  });

  it('rejects an unknown name', () => {
    expect(() => createBuiltinModel('dragon' as never)).toThrow(/unknown built-in model 'dragon'/);
  });
});
