import type * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { createSceneOf, loadModelContent } from '../../../src/app/scene/loadModel.js';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { collectMeshes } from '../../../src/three/boundMesh.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

describe('copies of one built-in in a scene', () => {
  it('draw with the first copy\'s materials; another model or another detail keeps its own', async () => {
    const entries: SceneObjectEntry[] = [
      { id: 'o1', ref: { kind: 'builtin', name: 'sphere' }, visible: true },
      { id: 'o2', ref: { kind: 'builtin', name: 'teapot' }, visible: true, offset: [3, 0, 0] },
      { id: 'o3', ref: { kind: 'builtin', name: 'sphere' }, visible: true, offset: [6, 0, 0] },
      { id: 'o4', ref: { kind: 'builtin', name: 'sphere', detail: 400 }, visible: true, offset: [9, 0, 0] },
    ];
    const parts = await Promise.all(entries.map(async (entry) => ({ entry, content: await loadModelContent(entry.ref) })));
    const own = parts.map((p) => collectMeshes(p.content).map((m) => m.material as THREE.Material));
    const model = createSceneOf(parts, 0, new CpuDeformBackend());
    const drawn = model.objects.map((o) => collectMeshes(o.content).map((m) => m.material));
    expect(drawn[2]).toEqual(own[0]); // the second sphere: the first one's material objects
    expect(drawn[2]![0]).toBe(own[0]![0]);
    expect(drawn[0]![0]).toBe(own[0]![0]);
    expect(drawn[1]).toEqual(own[1]);
    expect(drawn[3]![0]).toBe(own[3]![0]);
    expect(drawn[3]![0]).not.toBe(own[0]![0]);
    // what the view style puts back is the shared material
    expect(model.materials.get(collectMeshes(model.objects[2]!.content)[0]!)).toBe(own[0]![0]);
  });
});
