// The import worker's hand-off: a parsed model as plain arrays and back, with nothing lost that the
// editor uses (hierarchy, names, transforms, attributes, index, groups, bounds, materials).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { importModelFile } from '../../../../src/app/assets/importModel.js';
import { sceneBuffers, sceneFromArrays, sceneToArrays } from '../../../../src/app/assets/import/sceneArrays.js';
import { installNodeShims } from '../../../assets/nodeShims.js';

installNodeShims();

const fixture = (name: string): ArrayBuffer => {
  const b = readFileSync(new URL(`../../../fixtures/${name}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};

interface Flat { name: string; type: string; matrix: number[]; parent: string | null; attributes?: Record<string, number[]>; index?: number[];
  groups?: unknown[]; box?: number[]; materials?: unknown[] }

function flatten(root: THREE.Object3D): Flat[] {
  const out: Flat[] = [];
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    const f: Flat = { name: o.name, type: o.type, matrix: o.matrix.toArray().map((x) => Math.fround(x)), parent: o.parent ? o.parent.name : null };
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh) {
      const g = mesh.geometry;
      f.attributes = Object.fromEntries(Object.entries(g.attributes).map(([k, a]) => [k, Array.from({ length: a.count * a.itemSize }, (_, i) => a.getComponent(Math.floor(i / a.itemSize), i % a.itemSize))]));
      f.index = g.index ? Array.from(g.index.array) : undefined;
      f.groups = g.groups;
      f.box = g.boundingBox ? [...g.boundingBox.min.toArray(), ...g.boundingBox.max.toArray()] : undefined;
      const ms = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      f.materials = ms.map((m) => ({ type: m.type, name: m.name, color: (m as THREE.MeshStandardMaterial).color?.getHex(),
        vertexColors: m.vertexColors, side: m.side, flatShading: (m as THREE.MeshStandardMaterial).flatShading }));
    }
    out.push(f);
  });
  return out;
}

describe('sceneToArrays / sceneFromArrays', () => {
  it.each(['two-meshes.glb', 'icosphere.obj', 'cylinder.ply', 'cone-binary.stl'])('%s comes back the same', async (name) => {
    const original = await importModelFile(name, fixture(name), undefined, { synchronous: true });
    const expected = flatten(original);
    const arrays = sceneToArrays(original);
    // what the worker transfers: every typed array's buffer once
    expect(sceneBuffers(arrays).length).toBeGreaterThan(0);
    expect(new Set(sceneBuffers(arrays)).size).toBe(sceneBuffers(arrays).length);
    const rebuilt = sceneFromArrays(structuredClone(arrays));
    expect(flatten(rebuilt)).toEqual(expected);
  });

  it('keeps shared geometries and materials shared', () => {
    const g = new THREE.BoxGeometry();
    const m = new THREE.MeshStandardMaterial({ color: 0x123456 });
    const root = new THREE.Group();
    root.add(new THREE.Mesh(g, m), new THREE.Mesh(g, [m, new THREE.MeshPhongMaterial()]));
    const arrays = sceneToArrays(root);
    expect(arrays.geometries).toHaveLength(1);
    expect(arrays.materials).toHaveLength(2);
    const back = sceneFromArrays(arrays);
    const [a, b] = back.children as THREE.Mesh[];
    expect(a!.geometry).toBe(b!.geometry);
    expect((b!.material as THREE.Material[])[0]).toBe(a!.material);
  });
});

describe('interleaved attributes', () => {
  it('unpack to float32 values (normalisation undone), so values read the same', () => {
    const data = new THREE.InterleavedBuffer(new Uint8Array([0, 255, 128, 9, 64, 32, 16, 8]), 4);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0]), 3));
    g.setAttribute('color', new THREE.InterleavedBufferAttribute(data, 3, 0, true));
    const root = new THREE.Group();
    root.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial({ vertexColors: true })));
    const back = sceneFromArrays(sceneToArrays(root));
    const color = (back.children[0] as THREE.Mesh).geometry.getAttribute('color');
    expect(color.array).toBeInstanceOf(Float32Array);
    expect(color.normalized).toBe(false);
    const own = g.getAttribute('color');
    expect([color.getX(1), color.getY(1), color.getZ(1)]).toEqual([own.getX(1), own.getY(1), own.getZ(1)].map(Math.fround));
  });
});

describe('gltfParsesInWorker', () => {
  it('takes a plain GLB, and leaves textured, morphing or unreadable ones to the page', async () => {
    const { gltfParsesInWorker } = await import('../../../../src/app/assets/import/parseModel.js');
    expect(gltfParsesInWorker('glb', fixture('two-meshes.glb'))).toBe(true);
    const gltf = (json: object) => new TextEncoder().encode(JSON.stringify(json)).buffer as ArrayBuffer;
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, meshes: [{ primitives: [{}] }] }))).toBe(true);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, images: [{ uri: 'data:' }] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, meshes: [{ primitives: [{ targets: [{}] }] }] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, extensionsUsed: ['KHR_lights_punctual'] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', new TextEncoder().encode('{ not json').buffer as ArrayBuffer)).toBe(false);
  });
});
