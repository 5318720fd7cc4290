// Export GLB (animated) of a scene with lattice stacks: one morph target per frame, each the mesh through
// its stack with every lattice posed from its own keys; read back and checked against composing
// Lattice.evaluate of poseAt by hand.
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { NodeIO } from '@gltf-transform/core';
import { createAnimation, fitLattice, parseLattice, poseAt, setKey, stringifyAnimation, stringifyLattice, type Lattice, type Vec3 } from '../../../src/core/index.js';
import { createSceneOf, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { restPositionsOf } from '../../../src/app/scene/sceneObjects.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { StackBackend } from '../../../src/app/scene/latticeStack.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import { bakeTimes, exportStackedAnimatedGlb } from '../../../src/app/export/stackedAnimated.js';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

const a: SceneObjectEntry = { id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true };
const b: SceneObjectEntry = { id: 'o2', ref: { kind: 'builtin', name: 'sphere' }, visible: true, offset: [1.5, 0, 0] };
const copy = (l: Lattice) => parseLattice(stringifyLattice(l));
const nudged = (l: Lattice, i: number, d: Vec3) => { const c = copy(l); c.setPoint(i, c.getPoint(i).map((v, k) => v + d[k]!) as Vec3); return c; };

describe('Export GLB (animated) of a stacked scene', () => {
  it('bakes each frame through each object\'s stack, every lattice posed from its own keys', async () => {
    const model = createSceneOf([
      { entry: a, content: await loadModelContent(a.ref) },
      { entry: b, content: await loadModelContent(b.ref) },
    ], 0, new StackBackend(new CpuDeformBackend()));
    const l1 = fitLattice(model.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
    model.deformer.bind(l1);
    const bound = new BoundModel(new THREE.Scene(), createEditorEvents());
    bound.install(model, l1);
    // lattice 1 keyed 0 s -> 0.5 s; lattice 2 (active, on o1 after lattice 1, and alone on o2) keyed 0.25 s -> 0.75 s
    const anim1 = setKey(createAnimation({ lattice: l1, fps: 8, keys: [{ time: 0, points: l1.points }] }), 0.5, nudged(l1, 13, [0.3, -0.2, 0.1]));
    const l2 = fitLattice(restPositionsOf(model, ['o1', 'o2']), { counts: [3, 3, 3], padding: 0.3 });
    bound.lattices.add(l2, stringifyAnimation(anim1), ['o1', 'o2'], ['o1', 'o2']);
    bound.rebind(l2);
    bound.lattices.setStack('o2', ['L2']);
    bound.restack();
    expect(model.stacked).toBe(true);
    const anim2 = setKey(createAnimation({ lattice: l2, fps: 8, keys: [{ time: 0.25, points: l2.points }] }), 0.75, nudged(l2, 4, [0, 0.35, 0.2]));

    const lattices = bound.lattices.animated(anim2);
    const before = [Array.from(l1.points), Array.from(l2.points)];
    const glb = await exportStackedAnimatedGlb(model, lattices, (id) => bound.lattices.stackOf(id), 8);
    expect([Array.from(l1.points), Array.from(l2.points)]).toEqual(before); // the live lattices are not posed
    const times = bakeTimes([anim1, anim2], 8);
    expect(times).toEqual([0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75]);

    const doc = await new NodeIO().readBinary(glb.bytes);
    const prims = doc.getRoot().listMeshes().flatMap((m) => m.listPrimitives());
    const [firstMesh, lastMesh] = [0, prims.length - 1];
    expect(prims.length).toBe(model.deformer.restPositionArrays().length);
    const channels = doc.getRoot().listAnimations()[0]!.listChannels();
    expect(channels).toHaveLength(prims.length);
    expect(Array.from(channels[0]!.getSampler()!.getInput()!.getArray()!)).toEqual(times.map(Math.fround));
    // mesh 0 is o1's (box: stack L1 then L2), the last is o2's (sphere: L2 alone)
    const stacks = [[anim1, anim2], [anim2]];
    let worst = 0, moved = 0;
    for (const [p, chain] of [[prims[firstMesh]!, stacks[0]!], [prims[lastMesh]!, stacks[1]!]] as const) {
      const rest = p.getAttribute('POSITION')!.getArray() as Float32Array;
      const targets = p.listTargets();
      expect(targets).toHaveLength(times.length);
      times.forEach((t, f) => {
        const d = targets[f]!.getAttribute('POSITION')!.getArray() as Float32Array;
        const posed = chain.map((anim) => poseAt(anim, t));
        for (let i = 0; i < rest.length; i += 3) {
          let q: Vec3 = [rest[i]!, rest[i + 1]!, rest[i + 2]!];
          for (const l of posed) q = l.evaluate(q).map(Math.fround) as Vec3;
          for (let c = 0; c < 3; c++) {
            worst = Math.max(worst, Math.abs(rest[i + c]! + d[i + c]! - q[c]!));
            moved = Math.max(moved, Math.abs(d[i + c]!));
          }
        }
      });
    }
    expect(worst).toBeLessThan(1e-5);
    expect(moved).toBeGreaterThan(0.01); // the frames did bend
  });

  it('a scene spanning more frames than a bake takes is refused with its count', () => {
    const l = fitLattice([0, 0, 0, 1, 1, 1], { counts: [2, 2, 2] });
    const long = setKey(createAnimation({ lattice: l, fps: 24, keys: [{ time: 0, points: l.points }] }), 100, l);
    expect(() => bakeTimes([long], 24)).toThrow(/spans 2401 frames at 24 fps; .* at most 1024/);
    expect(bakeTimes([long], 1)).toHaveLength(101);
  });
});
