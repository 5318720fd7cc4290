import { describe, expect, it } from 'vitest';
import { fitLattice } from '../../../src/core/index.js';
import { EXPORT_FORMATS, exportMeshes, exportSceneObject } from '../../../src/app/export/exportSceneModel.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { createSceneOf, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { restPositionsOf } from '../../../src/app/scene/sceneObjects.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { createAnimation, stringifyLattice } from '../../../src/core/index.js';
import { exportAnimatedGlb } from '../../../src/app/export/animatedExport.js';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';
import { installNodeShims } from '../../assets/nodeShims.js';
import { meshWorldPositions, unmatched } from '../../assets/pointSets.js';

installNodeShims();

const box: SceneObjectEntry = { id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true };
const sphere: SceneObjectEntry = { id: 'o2', ref: { kind: 'builtin', name: 'sphere', detail: 400 }, visible: false, offset: [2.5, 0, 0] };

async function bentScene() {
  const model = createSceneOf([
    { entry: box, content: await loadModelContent(box.ref) },
    { entry: sphere, content: await loadModelContent(sphere.ref) },
  ], 0, new CpuDeformBackend());
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
  model.deformer.bind(lattice);
  moveControlPoints(lattice, [lattice.index(2, 3, 1)], [0.2, 0.6, -0.1]);
  model.deformer.deform(lattice, true);
  return { model, lattice };
}

/** The object's deformed root-space points, evaluated by the core from its rest points (the reference). */
function expectedPoints(rest: Float32Array, evaluate: (p: [number, number, number]) => number[]): number[] {
  const out: number[] = [];
  for (let i = 0; i < rest.length; i += 3) out.push(...evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]));
  return out;
}

describe('exporting one object of a scene', () => {
  it.each(EXPORT_FORMATS.map((f) => [f]))('%s: the selected object alone (hidden or not), deformed, in root space', async (format) => {
    const { model, lattice } = await bentScene();
    const blob = await exportSceneObject(model, 'o2', stringifyLattice(lattice), format);
    const back = await importModel(`sphere.${format}`, await blob.arrayBuffer());
    const actual = meshWorldPositions(back);
    const expected = expectedPoints(restPositionsOf(model, ['o2']), (p) => lattice.evaluate(p));
    expect(unmatched(expected, actual, 1e-4)).toBe(0);
    expect(unmatched(actual, expected, 1e-4)).toBe(0);
    expect(model.objects[1]!.holder.visible).toBe(false); // shown as it was
    await expect(exportSceneObject(model, 'nope', stringifyLattice(lattice), format)).rejects.toThrow(/no object 'nope'/);
  });

  it('the whole scene as GLB holds each object as a node of its own name, every mesh deformed', async () => {
    const { model, lattice } = await bentScene();
    model.objects[1]!.holder.visible = true;
    const blob = await model.deformer.withExportGeometry(() => exportMeshes(model.root, 'glb'));
    const back = await importModel('scene.glb', await blob.arrayBuffer());
    const names: string[] = [];
    back.traverse((o) => names.push(o.name));
    expect(names).toEqual(expect.arrayContaining(['box', 'sphere']));
    const expected = expectedPoints(model.deformer.restPositionsInRoot(), (p) => lattice.evaluate(p));
    expect(unmatched(expected, meshWorldPositions(back), 1e-4)).toBe(0);
  });

  it('the timeline\'s animated GLB bakes morph targets into every object\'s meshes', async () => {
    const { model, lattice } = await bentScene();
    const rest = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
    const animation = createAnimation({ lattice, keys: [{ time: 0, points: rest.points }, { time: 1, points: lattice.points, name: 'bend' }] });
    const { report } = await exportAnimatedGlb(model, animation);
    expect(model.sources.length).toBe(2);
    expect(report.primitives).toBe(2); // box and sphere: one primitive each, both with targets
    expect(report.vertices).toBe(model.deformer.vertexCount);
    expect(report.mostMoved).toBeGreaterThan(0);
  });
});
