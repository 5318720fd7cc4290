import { describe, expect, it } from 'vitest';
import { fitLattice } from '../../../src/core/index.js';
import { objectEntries, objectMeshRange } from '../../../src/app/model/sceneModel.js';
import { createSceneOf, loadModelContent, prepareScene } from '../../../src/app/scene/loadModel.js';
import { newObjectId, restPositionsOf, reuseContents } from '../../../src/app/scene/sceneObjects.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { ModelWeights } from '../../../src/app/weights/modelWeights.js';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';

const box: SceneObjectEntry = { id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true };
const sphere: SceneObjectEntry = { id: 'o2', ref: { kind: 'builtin', name: 'sphere' }, visible: false, offset: [3, 0, 0] };
const status = () => undefined;

/** Per-object bounds [minX..maxZ] of a flat root-space position array split by the objects' vertex counts. */
function boundsOf(positions: Float32Array, from: number, to: number): number[] {
  const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (let i = from; i < to; i += 3) for (let c = 0; c < 3; c++) { b[c] = Math.min(b[c]!, positions[i + c]!); b[c + 3] = Math.max(b[c + 3]!, positions[i + c]!); }
  return b;
}

describe('a scene of several objects', () => {
  it('holds each object in its holder (offset, visibility), one deformer over all meshes, and gives the entries back', async () => {
    const backend = new CpuDeformBackend();
    const model = createSceneOf([
      { entry: box, content: await loadModelContent(box.ref) },
      { entry: sphere, content: await loadModelContent(sphere.ref) },
    ], 0, backend);
    expect(model.objects.map((o) => [o.id, o.name, o.holder.visible])).toEqual([['o1', 'box', true], ['o2', 'sphere', false]]);
    expect(model.ref).toEqual(box.ref);
    expect(objectEntries(model)).toEqual([box, sphere]);
    const [s0, s1] = objectMeshRange(model, 'o2')!;
    expect(s1 - s0).toBe(model.objects[1]!.meshCount);
    expect(model.deformer.meshCount).toBe(model.sources.length);

    // the offset is in root space: the sphere's rest points sit 3 to the right of its own centre
    const spherePoints = restPositionsOf(model, ['o2']);
    const b = boundsOf(spherePoints, 0, spherePoints.length);
    expect((b[0]! + b[3]!) / 2).toBeCloseTo(3, 5);
    // fitting the selection reads only it; no selection (or an unknown id): the whole scene
    expect(restPositionsOf(model, ['o1']).length + spherePoints.length).toBe(3 * model.deformer.vertexCount);
    expect(restPositionsOf(model, [])).toEqual(model.deformer.restPositionsInRoot());

    // one lattice around both, one control point moved: both objects bend, each as the core evaluates it
    const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
    model.deformer.bind(lattice);
    moveControlPoints(lattice, [lattice.index(1, 3, 2)], [0, 0.5, 0]);
    model.deformer.deform(lattice, true);
    const rest = model.deformer.restPositionsInRoot();
    const got = model.deformer.deformedPositionsInRoot();
    const boxEnd = restPositionsOf(model, ['o1']).length;
    for (const [from, to] of [[0, boxEnd], [boxEnd, rest.length]] as const) {
      let most = 0;
      for (let i = from; i < to; i += 3) {
        const e = lattice.evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]);
        for (let c = 0; c < 3; c++) expect(got[i + c]).toBeCloseTo(e[c]!, 5);
        most = Math.max(most, Math.abs(got[i + 1]! - rest[i + 1]!));
      }
      expect(most).toBeGreaterThan(1e-3);
    }
    expect(newObjectId(model.objects)).toBe('o3');
    expect(newObjectId([{ id: 'o3' }])).toBe('o2');
  });

  it('a new scene takes the kept objects over from the live one (no reload) and restores their rest shape', async () => {
    const backend = new CpuDeformBackend();
    const live = createSceneOf([{ entry: box, content: await loadModelContent(box.ref) }], 0, backend);
    const lattice = fitLattice(live.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
    live.deformer.bind(lattice);
    const rest = live.deformer.restPositionsInRoot();
    moveControlPoints(lattice, [lattice.index(2, 2, 2)], [0.4, 0.4, 0.4]);
    live.deformer.deform(lattice, true); // the CPU backend writes the bent shape into the attributes
    const content = live.objects[0]!.content;
    const { model } = await prepareScene([box, { ...sphere, visible: true }], 0, null, { padding: 0.05, oriented: false }, backend, status, undefined,
      reuseContents(live, ['o1']));
    expect(model.objects[0]!.content).toBe(content); // moved over, not loaded again
    expect(live.objects).toEqual([]);
    expect(live.sources).toEqual([]);
    // the kept object's rest is its rest, not the shape the old lattice bent it to
    expect(restPositionsOf(model, ['o1'])).toEqual(rest);
    expect(model.deformer.vertexCount).toBeGreaterThan(rest.length / 3);
  });

  it('painted weights go with a kept object into the new scene; the added object starts at 1', async () => {
    const backend = new CpuDeformBackend();
    const live = createSceneOf([{ entry: box, content: await loadModelContent(box.ref) }], 0, backend);
    live.deformer.bind(fitLattice(live.deformer.restPositionsInRoot(), { counts: [3, 3, 3] }));
    const n = live.deformer.vertexCount;
    const painted = Float32Array.from({ length: n }, (_, v) => (v % 7) / 6);
    live.weights = new ModelWeights(painted.slice());
    const { model } = await prepareScene([box, { ...sphere, visible: true }], 0, null, { padding: 0.05, oriented: false }, backend, status, undefined,
      reuseContents(live, ['o1']));
    expect(model.weights).toBeDefined();
    expect(model.weights!.count).toBe(model.deformer.vertexCount);
    expect(model.weights!.values.slice(0, n)).toEqual(painted);
    expect(model.weights!.values.slice(n).every((w) => w === 1)).toBe(true);
  });

  it('a new scene that keeps none of the live objects leaves the live one whole (a replace that fails or is cancelled)', async () => {
    const live = createSceneOf([{ entry: box, content: await loadModelContent(box.ref) }], 0, new CpuDeformBackend());
    live.deformer.bind(fitLattice(live.deformer.restPositionsInRoot(), { counts: [3, 3, 3] }));
    const meshes = live.deformer.meshCount;
    expect(reuseContents(live, []).take().size).toBe(0);
    expect(reuseContents(live, ['o9']).take().size).toBe(0);
    expect(live.deformer.meshCount).toBe(meshes);
    expect(live.objects).toHaveLength(1);
    expect(live.sources.length).toBe(meshes);
  });
});
