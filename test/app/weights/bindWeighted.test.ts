import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { fitLattice } from '../../../src/core/index.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { createSceneModel, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { ModelWeights } from '../../../src/app/weights/modelWeights.js';
import { CpuDeformBackend, type DeformBackend } from '../../../src/three/DeformBackend.js';

async function setup(backend: DeformBackend = new CpuDeformBackend()) {
  const ref = { kind: 'builtin', name: 'box' } as const;
  const model = createSceneModel(ref, await loadModelContent(ref), 0, backend);
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
  model.deformer.bind(lattice);
  const events = createEditorEvents();
  const warnings: string[] = [];
  events.on('warning', (w) => warnings.push(w));
  const bound = new BoundModel(new THREE.Scene(), events);
  bound.install(model, lattice);
  return { model, lattice, bound, warnings };
}

describe('BoundModel with weights', () => {
  it('deforms each vertex by w·s of the full displacement; weight 0 keeps the rest bits', async () => {
    const { model, lattice, bound } = await setup();
    const n = model.deformer.vertexCount;
    const weights = new Float32Array(n).map((_, i) => (i % 4) / 3 * (i % 5 === 0 ? 0 : 1));
    model.weights = new ModelWeights(weights);
    model.weights.strength = 0.8;
    bound.moved(moveControlPoints(lattice, [lattice.index(2, 2, 2), lattice.index(0, 1, 2)], [0.3, -0.2, 0.1]));
    bound.rebindWeights();
    const rest = model.deformer.restPositionsInRoot();
    const got = model.deformer.deformedPositionsInRoot();
    for (let v = 0; v < n; v++) {
      const x: [number, number, number] = [rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!];
      const full = lattice.evaluate(x);
      const c = weights[v]! * 0.8;
      for (let k = 0; k < 3; k++) {
        if (c === 0) expect(got[3 * v + k]).toBe(rest[3 * v + k]);
        else expect(got[3 * v + k]).toBeCloseTo(x[k]! + c * (full[k]! - x[k]!), 5);
      }
    }
    // invert: 1 − w
    model.weights.invert = true;
    bound.rebindWeights();
    const inv = model.deformer.deformedPositionsInRoot();
    const v = 1; // weight 1/3
    const x: [number, number, number] = [rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!];
    const full = lattice.evaluate(x);
    for (let k = 0; k < 3; k++) expect(inv[3 * v + k]).toBeCloseTo(x[k]! + (2 / 3) * 0.8 * (full[k]! - x[k]!), 5);
  });

  it('weights back at 1 everywhere (an undo) deform fully again, on a rebind and a weights-only change', async () => {
    const { model, lattice, bound } = await setup();
    const n = model.deformer.vertexCount;
    model.weights = new ModelWeights(new Float32Array(n).fill(0.25));
    bound.moved(moveControlPoints(lattice, [lattice.index(2, 2, 2)], [0.3, -0.2, 0.1]));
    bound.rebindWeights();
    const rest = model.deformer.restPositionsInRoot();
    const full = (v: number) => lattice.evaluate([rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!]);
    const v = n - 1;
    expect(model.deformer.deformedPositionsInRoot()[3 * v]).toBeCloseTo(rest[3 * v]! + 0.25 * (full(v)[0] - rest[3 * v]!), 5);
    model.weights = new ModelWeights(new Float32Array(n).fill(1));
    bound.rebindWeights();
    expect(model.deformer.weights.weights).toBeNull();
    expect(model.deformer.deformedPositionsInRoot()[3 * v]).toBeCloseTo(full(v)[0], 5);
    model.weights = new ModelWeights(new Float32Array(n).fill(0.25));
    bound.rebindWeights();
    model.weights = new ModelWeights(new Float32Array(n).fill(1));
    bound.rebind(lattice);
    expect(model.deformer.deformedPositionsInRoot()[3 * v]).toBeCloseTo(full(v)[0], 5);
  });
});
