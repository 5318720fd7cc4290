// Weights that come with a file are the model's from the import on: glTF's `_WEIGHT` attribute and a PLY
// `weight` vertex property; a GLB export writes them back as `_WEIGHT`.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { exportMeshes } from '../../../src/app/export/exportSceneModel.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { createSceneModel } from '../../../src/app/scene/loadModel.js';
import { WEIGHT_ATTRIBUTE } from '../../../src/app/weights/weightAttribute.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

async function modelOf(name: string, bytes: ArrayBuffer) {
  const content = await importModel(name, bytes, undefined, { synchronous: true });
  return createSceneModel({ kind: 'file', name, bytes }, content, 0, new CpuDeformBackend());
}

describe('imported weights', () => {
  it('a PLY weight property', async () => {
    const ply = ['ply', 'format ascii 1.0', 'element vertex 4', 'property float x', 'property float y', 'property float z',
      'property float weight', 'element face 2', 'property list uchar int vertex_indices', 'end_header',
      '0 0 0 0', '1 0 0 0.25', '1 1 0 0.5', '0 1 0 1', '3 0 1 2', '3 0 2 3', ''].join('\n');
    const model = await modelOf('quad.ply', new TextEncoder().encode(ply).buffer as ArrayBuffer);
    expect(Array.from(model.weights!.values)).toEqual([0, 0.25, 0.5, 1]);
  });

  it('a PLY without one has none (not NaN)', async () => {
    const ply = ['ply', 'format ascii 1.0', 'element vertex 3', 'property float x', 'property float y', 'property float z',
      'element face 1', 'property list uchar int vertex_indices', 'end_header', '0 0 0', '1 0 0', '1 1 0', '3 0 1 2', ''].join('\n');
    expect((await modelOf('tri.ply', new TextEncoder().encode(ply).buffer as ArrayBuffer)).weights).toBeUndefined();
  });

  it('glTF _WEIGHT, written back by a GLB export', async () => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 1, 1, 0], 3));
    g.setAttribute(WEIGHT_ATTRIBUTE, new THREE.Float32BufferAttribute([0.125, 0.5, 1], 1));
    const root = new THREE.Group();
    root.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial()));
    const glb = await (await exportMeshes(root, 'glb')).arrayBuffer();
    const json = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, new DataView(glb).getUint32(12, true))));
    expect(Object.keys(json.meshes[0].primitives[0].attributes)).toContain('_WEIGHT');
    const model = await modelOf('tri.glb', glb);
    expect(Array.from(model.weights!.values)).toEqual([0.125, 0.5, 1]);
  });
});
