import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, type Lattice } from '../../../src/core/index.js';
import { createSceneModel, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import type { DeformResult } from '../../../src/three/ObjectDeformer.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

async function setup() {
  const ref = { kind: 'builtin', name: 'box' } as const;
  const model = createSceneModel(ref, await loadModelContent(ref), 0, new CpuDeformBackend());
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4], basis: ['bspline', 'bspline', 'bspline'] });
  model.deformer.bind(lattice);
  const results: (DeformResult | undefined)[] = [];
  const scene = new THREE.Scene();
  const events = createEditorEvents();
  events.on('deformed', ({ result }) => results.push(result));
  const bound = new BoundModel(scene, events);
  bound.install(model, lattice);
  return { model, lattice, bound, results, scene };
}

function worstError(model: Awaited<ReturnType<typeof setup>>['model'], lattice: Lattice): number {
  const got = model.deformer.deformedPositionsInRoot();
  const rest = model.deformer.restPositionsInRoot();
  let worst = 0;
  for (let i = 0; i < rest.length; i += 3) {
    const e = lattice.evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]);
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[i + c]! - e[c]!));
  }
  return worst;
}

describe('BoundModel', () => {
  it('install puts the model in the scene and evaluates in full', async () => {
    const { model, bound, results, scene } = await setup();
    expect(model.root.parent).toBe(scene);
    expect(results).toHaveLength(1);
    expect(results[0]!.changed).toBe(-1);
    expect(bound.hasPending).toBe(false);
  });

  it('the edit path: what edits report moved is what the deformer is told, and the mesh matches the core', async () => {
    const { model, lattice, bound, results } = await setup();
    bound.moved(moveControlPoints(lattice, [lattice.index(3, 3, 3)], [0.3, 0.2, 0.1]));
    bound.moved(moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(0, 1, 2)], [0, 0.1, 0]));
    expect(bound.hasPending).toBe(true);
    bound.deformPending();
    expect(results.at(-1)!.changed).toBe(2); // two distinct points, the repeated one once
    expect(worstError(model, lattice)).toBeLessThan(1e-5);
    bound.deformPending(); // nothing pending: the deformer does nothing
    expect(results.at(-1)!.changed).toBe(0);
  });

  it('rebind to another structure evaluates in full and forgets what was pending', async () => {
    const { model, lattice, bound, results } = await setup();
    bound.moved([lattice.index(3, 3, 3)]);
    const coarser = fitLattice(model.deformer.restPositionsInRoot(), { counts: [2, 2, 2] });
    moveControlPoints(coarser, [7], [0.2, 0, 0]);
    bound.rebind(coarser);
    expect(bound.lattice).toBe(coarser);
    expect(results.at(-1)!.changed).toBe(-1);
    expect(bound.hasPending).toBe(false);
    expect(worstError(model, coarser)).toBeLessThan(1e-5);
    bound.dispose();
    expect(model.root.parent).toBeNull();
  });
});
