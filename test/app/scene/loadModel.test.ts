import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice } from '../../../src/core/index.js';
import { disposeSceneModel } from '../../../src/app/model/sceneModel.js';
import { applySubdivision, createSceneModel, loadModelContent, prepareSubdivision, swapInSubdivision } from '../../../src/app/scene/loadModel.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';

describe('SceneModel', () => {
  it('wraps a built-in model, subdivides from the rest geometry and rebinds keeping lattice edits', async () => {
    const backend = new CpuDeformBackend();
    const content = await loadModelContent({ kind: 'builtin', name: 'box' });
    const model = createSceneModel({ kind: 'builtin', name: 'box' }, content, 0, backend);
    // the content sits in its object's holder under the root
    expect(model.root.children[0]!.children[0]).toBe(content);
    expect(model.objects.map((o) => [o.id, o.content])).toEqual([['o1', content]]);
    const v0 = model.deformer.vertexCount;
    expect(v0).toBeGreaterThan(0);
    const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
    model.deformer.bind(lattice);
    moveControlPoints(lattice, [lattice.index(3, 3, 3)], [0.5, 0.5, 0.5]);
    model.deformer.deform(lattice, true);
    const rest0 = model.sources.map((s) => s.rest.getAttribute('position').array.slice());

    const d1 = applySubdivision(model, 1, backend);
    expect(d1.vertexCount).toBeGreaterThan(v0);
    d1.bind(lattice);
    d1.deform(lattice, true);
    // subdivision starts from the untouched rest geometry, not the deformed one
    model.sources.forEach((s, i) => expect(s.rest.getAttribute('position').array).toEqual(rest0[i]));
    const got = d1.deformedPositionsInRoot();
    const rest = d1.restPositionsInRoot();
    for (let i = 0; i < rest.length; i += 3 * 97) {
      const e = lattice.evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]);
      for (let c = 0; c < 3; c++) expect(got[i + c]).toBeCloseTo(e[c]!, 4);
    }
    const d0 = applySubdivision(model, 0, backend);
    expect(d0.vertexCount).toBe(v0);
    disposeSceneModel(model);
    expect(model.root.parent).toBeNull();
  });

  it('rejects unknown built-in names', async () => {
    await expect(loadModelContent({ kind: 'builtin', name: 'nope' })).rejects.toThrow(/unknown built-in/);
    expect(new THREE.Group()).toBeTruthy();
  });
});

describe('prepareSceneModel and Cancel', () => {
  it('rejects with ImportCancelled when the signal is aborted, leaving nothing bound', async () => {
    const { prepareSceneModel } = await import('../../../src/app/scene/loadModel.js');
    const { ImportCancelled } = await import('../../../src/app/import/importModel.js');
    const controller = new AbortController();
    const texts: string[] = [];
    const status = (t: string) => {
      texts.push(t);
      // abort at the first bind step: the model was made, so it must be disposed, not returned
      if (t.startsWith('Fitting')) controller.abort();
    };
    await expect(prepareSceneModel({ kind: 'builtin', name: 'box' }, 0, null, { padding: 0.05, oriented: false }, new CpuDeformBackend(), status, controller.signal))
      .rejects.toBeInstanceOf(ImportCancelled);
    expect(texts.some((t) => t.startsWith('Fitting'))).toBe(true);
    expect(texts.some((t) => t.startsWith('Binding'))).toBe(false);
  });

  it('a prepared subdivision leaves the scene on the old geometry and bound deformer until it is swapped in', async () => {
    const backend = new CpuDeformBackend();
    const model = createSceneModel({ kind: 'builtin', name: 'box' }, await loadModelContent({ kind: 'builtin', name: 'box' }), 0, backend);
    const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
    model.deformer.bind(lattice);
    moveControlPoints(lattice, [lattice.index(2, 2, 2)], [0.3, 0.2, 0.1]);
    model.deformer.deform(lattice, true);
    const oldDeformer = model.deformer;
    const shown = model.sources.map((s) => s.mesh.geometry);
    const before = Array.from(oldDeformer.deformedPositionsInRoot());

    const prepared = prepareSubdivision(model, 1, backend);
    // nothing a reader sees changed: the same geometry objects, the same bound deformer, the same shape
    expect(model.sources.map((s) => s.mesh.geometry)).toEqual(shown);
    expect(model.deformer).toBe(oldDeformer);
    expect(model.subdivision).toBe(0);
    expect(Array.from(model.deformer.deformedPositionsInRoot())).toEqual(before);
    expect(prepared.deformer.vertexCount).toBeGreaterThan(oldDeformer.vertexCount);
    expect(prepared.geometries.every((g) => !shown.includes(g))).toBe(true);

    swapInSubdivision(model, prepared);
    expect(model.sources.map((s) => s.mesh.geometry)).toEqual(prepared.geometries);
    expect(model.deformer).toBe(prepared.deformer);
    expect(model.subdivision).toBe(1);
    model.deformer.bind(lattice);
    model.deformer.deform(lattice, true);
    const got = model.deformer.deformedPositionsInRoot();
    const rest = model.deformer.restPositionsInRoot();
    expect(got.length).toBe(3 * model.deformer.vertexCount);
    for (let i = 0; i < rest.length; i += 3 * 31) {
      const e = lattice.evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]);
      for (let c = 0; c < 3; c++) expect(got[i + c]).toBeCloseTo(e[c]!, 4);
    }
    disposeSceneModel(model);
  });
});
