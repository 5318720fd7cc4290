import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { subdivideGeometry } from '../../../../src/app/assets/subdivide.js';
import {
  SubdivisionCancelled, subdivideGeometriesInWorker, subdivideInWorker, subdivideSourcesInWorker,
} from '../../../../src/app/assets/subdivision/subdivideInWorker.js';
import type { SubdivisionProgress } from '../../../../src/app/assets/subdivision/types.js';

describe('subdivideInWorker (Node: the synchronous fallback)', () => {
  it('gives the same geometry as subdivideGeometry', async () => {
    const source = new THREE.SphereGeometry(1, 12, 8);
    const viaJob = await subdivideInWorker(source, 2);
    const direct = subdivideGeometry(source, 2);
    expect(Array.from(viaJob.getAttribute('position').array)).toEqual(Array.from(direct.getAttribute('position').array));
    expect(Array.from(viaJob.index!.array)).toEqual(Array.from(direct.index!.array));
    expect(Array.from(viaJob.getAttribute('uv').array)).toEqual(Array.from(direct.getAttribute('uv').array));
  });

  it('reports progress per level and within a level, rising to 1 over all geometries', async () => {
    const seen: SubdivisionProgress[] = [];
    await subdivideGeometriesInWorker([new THREE.TorusGeometry(1, 0.3, 8, 16), new THREE.BoxGeometry()], 3,
      { onProgress: (p) => seen.push({ ...p }) });
    const fractions = seen.map((p) => p.fraction);
    for (let i = 1; i < fractions.length; i++) expect(fractions[i]).toBeGreaterThanOrEqual(fractions[i - 1]);
    expect(fractions.at(-1)).toBeCloseTo(1, 12);
    // several reports inside each level of each geometry, not one per job
    for (const level of [1, 2, 3]) expect(seen.filter((p) => p.level === level).length).toBeGreaterThanOrEqual(2 * 3);
  });

  it('an aborted signal rejects with SubdivisionCancelled and computes nothing', async () => {
    const controller = new AbortController();
    controller.abort();
    await expect(subdivideInWorker(new THREE.BoxGeometry(), 1, { signal: controller.signal })).rejects.toBeInstanceOf(SubdivisionCancelled);
  });

  it('aborting between geometries stops after the current one', async () => {
    const controller = new AbortController();
    let calls = 0;
    const job = subdivideGeometriesInWorker([new THREE.BoxGeometry(), new THREE.BoxGeometry()], 1, {
      signal: controller.signal,
      onProgress: (p) => { calls++; if (p.fraction >= 0.5) controller.abort(); },
    });
    await expect(job).rejects.toBeInstanceOf(SubdivisionCancelled);
    expect(calls).toBeGreaterThan(0);
  });

  it('subdivides each shared rest geometry once for the editor', async () => {
    const rest = new THREE.BoxGeometry();
    const other = new THREE.IcosahedronGeometry();
    const map = await subdivideSourcesInWorker([{ rest }, { rest }, { rest: other }], 1);
    expect([...map.keys()]).toEqual([rest, other]);
    expect(map.get(rest)!.index!.count).toBe(rest.index!.count * 4);
  });

  it('rejects a bad level before doing anything', async () => {
    await expect(subdivideInWorker(new THREE.BoxGeometry(), 4)).rejects.toThrow(/integer 0\.\.3/);
  });
});

describe('the editor path: worker results installed by applySubdivision', () => {
  it('puts each precomputed geometry on its meshes instead of subdividing again', async () => {
    const { applySubdivision, createSceneModel, loadModelContent } = await import('../../../../src/app/scene/loadModel.js');
    const { disposeSceneModel } = await import('../../../../src/app/model/sceneModel.js');
    const { CpuDeformBackend } = await import('../../../../src/three/DeformBackend.js');
    const backend = new CpuDeformBackend();
    const ref = { kind: 'builtin' as const, name: 'teapot' };
    const model = createSceneModel(ref, await loadModelContent(ref), 0, backend);
    const ready = await subdivideSourcesInWorker(model.sources, 1);
    const expected = model.sources.map((s) => ready.get(s.rest)!);
    applySubdivision(model, 1, backend, ready);
    model.sources.forEach((s, i) => {
      expect(s.mesh.geometry.getAttribute('position').array).toBe(expected[i].getAttribute('position').array);
    });
    expect(ready.size).toBe(0); // each used once
    expect(model.subdivision).toBe(1);
    disposeSceneModel(model);
  });
});
