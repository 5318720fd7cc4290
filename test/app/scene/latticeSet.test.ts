import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { createAnimation, fitLattice, parseLattice, poseAt, setKey, stringifyAnimation, stringifyLattice, type Lattice, type Vec3 } from '../../../src/core/index.js';
import { createSceneOf, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { restPositionsOf } from '../../../src/app/scene/sceneObjects.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { StackBackend } from '../../../src/app/scene/latticeStack.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { EditorDocument, SceneObjectEntry } from '../../../src/app/document/document.js';

const a: SceneObjectEntry = { id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true };
const b: SceneObjectEntry = { id: 'o2', ref: { kind: 'builtin', name: 'sphere' }, visible: true, offset: [1.5, 0, 0] };

async function scene() {
  const model = createSceneOf([
    { entry: a, content: await loadModelContent(a.ref) },
    { entry: b, content: await loadModelContent(b.ref) },
  ], 0, new StackBackend(new CpuDeformBackend()));
  const l1 = fitLattice(model.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
  model.deformer.bind(l1);
  const bound = new BoundModel(new THREE.Scene(), createEditorEvents());
  bound.install(model, l1);
  return { model, bound, l1 };
}

/** Worst distance between object `id`'s deformed vertices and `chain` applied in order by Lattice.evaluate. */
function error(bound: BoundModel, id: string, chain: readonly Lattice[]): number {
  const model = bound.model!;
  const all = model.deformer.deformedPositionsInRoot();
  let at = 0;
  for (const o of model.objects) {
    const rest = restPositionsOf(model, [o.id]);
    if (o.id === id) {
      let worst = 0;
      for (let i = 0; i < rest.length; i += 3) {
        let p: Vec3 = [rest[i]!, rest[i + 1]!, rest[i + 2]!];
        for (const l of chain) p = l.evaluate(p).map(Math.fround) as Vec3;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(all[at + i + c]! - p[c]!));
      }
      return worst;
    }
    at += rest.length;
  }
  throw new Error(`no object ${id}`);
}

const nudge = (l: Lattice, i: number, d: Vec3) => l.setPoint(i, l.getPoint(i).map((v, c) => v + d[c]!) as Vec3);

describe('LatticeSet in the bound model', () => {
  it('one lattice, every object bound: the capture adds nothing (the document as before several lattices)', async () => {
    const { bound } = await scene();
    expect(bound.stacked).toBe(false);
    const c = bound.lattices.capture([a, b]);
    expect(c).toEqual({ objects: [a, b] });
  });

  it('a second lattice in B\'s stack: A is lattice 1, B is 2 after 1; a drag of either follows; reordering gives 1 after 2', async () => {
    const { bound, l1, model } = await scene();
    nudge(l1, 13, [0.2, 0.1, -0.1]);
    const l2 = fitLattice(restPositionsOf(model, ['o2']), { counts: [3, 3, 3], padding: 0.2 });
    bound.lattices.add(l2, undefined, ['o1', 'o2'], ['o2']);
    bound.rebind(l2); // as installLattice does: the new one is the live (active) lattice
    expect(bound.stacked).toBe(true);
    expect([bound.lattices.stackOf('o1'), bound.lattices.stackOf('o2')]).toEqual([['L1'], ['L1', 'L2']]);
    expect(error(bound, 'o1', [l1])).toBeLessThan(1e-6);
    expect(error(bound, 'o2', [l1, l2])).toBeLessThan(1e-6);

    // the edit path: the active lattice (2) moves, only what holds it follows
    nudge(l2, 22, [0, 0.3, 0.1]);
    bound.moved([22]);
    bound.deformPending();
    expect(error(bound, 'o1', [l1])).toBeLessThan(1e-6);
    expect(error(bound, 'o2', [l1, l2])).toBeLessThan(1e-6);

    bound.lattices.setStack('o2', ['L2', 'L1']);
    bound.restack();
    expect(error(bound, 'o2', [l2, l1])).toBeLessThan(1e-6);
    expect(error(bound, 'o2', [l1, l2])).toBeGreaterThan(1e-4); // the order matters
  });

  it('capture and adopt round-trip the lattices, active one, animations and stacks (another bound model)', async () => {
    const { bound, model } = await scene();
    const l2 = fitLattice(restPositionsOf(model, ['o2']), { counts: [4, 3, 3] });
    bound.lattices.add(l2, 'ANIM-1', ['o1', 'o2'], ['o2']);
    bound.rebind(l2);
    bound.lattices.setStack('o1', []);
    const captured = bound.lattices.capture([a, b]);
    expect(captured.activeLattice).toBe('L2');
    expect(captured.lattices!.map((l) => [l.id, l.lattice !== undefined, l.animation])).toEqual([['L1', true, 'ANIM-1'], ['L2', false, undefined]]);
    expect(captured.objects.map((o) => o.stack)).toEqual([[], ['L1', 'L2']]);

    const other = await scene();
    const doc = { model: a.ref, lattice: stringifyLattice(l2), ...captured } as unknown as EditorDocument;
    other.bound.rebind(parseLattice(doc.lattice)); // the scene shows the document's (active) lattice
    other.bound.adoptLattices(doc);
    expect(other.bound.lattices.activeId).toBe('L2');
    expect(other.bound.lattices.stackOf('o1')).toEqual([]);
    // an empty stack leaves A at rest
    expect(error(other.bound, 'o1', [])).toBe(0);
    expect(error(other.bound, 'o2', [other.bound.lattices.latticeOf('L1')!, other.bound.lattice])).toBeLessThan(1e-6);
    expect(other.bound.lattices.capture([a, b])).toEqual(captured);
  });

  it('activating hands the live lattice over and keeps the parked one\'s text and animation', async () => {
    const { bound, l1, model } = await scene();
    const l2 = fitLattice(restPositionsOf(model, ['o2']), { counts: [3, 3, 3] });
    bound.lattices.add(l2, 'A1', ['o1', 'o2'], ['o2']);
    bound.rebind(l2);
    const back = bound.lattices.activate('L1', 'A2', ['o1', 'o2'])!;
    expect(back.lattice).toBe(l1);
    expect(back.animation).toBe('A1');
    bound.rebind(back.lattice);
    expect(bound.lattices.latticeOf('L2')).toBe(l2);
    expect(bound.lattices.capture([a, b]).lattices![1]).toEqual({ id: 'L2', name: 'Lattice 2', lattice: stringifyLattice(l2), animation: 'A2' });
    // deleting: the stacks drop it; the active one cannot be deleted from the set directly
    expect(bound.lattices.remove('L1', ['o1', 'o2'])).toBe(false);
    expect(bound.lattices.remove('L2', ['o1', 'o2'])).toBe(true);
    bound.restack();
    expect(bound.stacked).toBe(false); // one lattice, every object bound: the case from before
    expect(bound.lattices.capture([a, b])).toEqual({ objects: [a, b] });
  });

  it('the timeline poses the other lattices from their own keys: an object bound to an inactive lattice follows its animation', async () => {
    const { bound, l1, model } = await scene();
    // lattice 1 keyed at 0 s (rest) and 2 s (bent), then parked with that animation when lattice 2 comes in
    const rest1 = parseLattice(stringifyLattice(l1));
    const bent = parseLattice(stringifyLattice(l1));
    nudge(bent, 13, [0.3, -0.2, 0.1]);
    nudge(bent, 4, [0, 0.25, 0]);
    const keys1 = setKey(createAnimation({ lattice: l1, fps: 24, keys: [{ time: 0, points: l1.points }] }), 2, bent);
    const l2 = fitLattice(restPositionsOf(model, ['o2']), { counts: [3, 3, 3], padding: 0.2 });
    bound.lattices.add(l2, stringifyAnimation(keys1), ['o1', 'o2'], ['o2']);
    bound.rebind(l2);
    bound.lattices.setStack('o2', ['L2']);
    bound.restack();
    expect(bound.lattices.otherAnimations().map((x) => x.keys.map((k) => k.time))).toEqual([[0, 2]]);

    for (const t of [0.5, 1.25, 2]) {
      expect(bound.poseOthersAt(t)).toBe(true);
      expect(bound.hasPending).toBe(true);
      bound.deformPending();
      const byHand = poseAt(keys1, t);
      expect(Array.from(bound.lattices.latticeOf('L1')!.points)).toEqual(Array.from(byHand.points));
      expect(error(bound, 'o1', [byHand])).toBeLessThan(1e-6);
      expect(error(bound, 'o2', [l2])).toBeLessThan(1e-6); // the active lattice's object does not move
    }
    expect(error(bound, 'o1', [rest1])).toBeGreaterThan(1e-3); // it did bend (l1 is the live, posed copy)
    // the document keeps lattice 1's text and keys as they were (its pose comes from its keys)
    expect(bound.lattices.capture([a, b]).lattices![0]).toEqual({ id: 'L1', name: 'Lattice', lattice: stringifyLattice(rest1), animation: stringifyAnimation(keys1) });
  });

  it('an other lattice without keys or with keys of another shape is not posed', async () => {
    const { bound, model, l1 } = await scene();
    const l2 = fitLattice(restPositionsOf(model, ['o2']), { counts: [4, 3, 3] });
    const wrong = createAnimation({ lattice: l2, fps: 24, keys: [{ time: 0, points: l2.points }, { time: 1, points: l2.points }] });
    bound.lattices.add(l2, stringifyAnimation(wrong), ['o1', 'o2'], ['o2']); // lattice 1 parked with lattice 2's keys
    bound.rebind(l2);
    const before = Array.from(l1.points);
    expect(bound.poseOthersAt(0.5)).toBe(false);
    expect(bound.lattices.otherAnimations()).toEqual([]);
    expect(Array.from(l1.points)).toEqual(before);
  });
});
