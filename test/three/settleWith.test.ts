// ObjectDeformer.settleWith (the first CPU shape evaluated elsewhere, e.g. on Web Workers) and BindHints
// (work done ahead, taken by the GPU backend's bind): the same numbers as doing it all here.
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { FfdBinding, FfdError, fitLattice, parseLattice, stringifyLattice, type DeformTarget, type Lattice } from '../../src/core/index.js';
import { GpuDeformBackend } from '../../src/three/backends/gpu/GpuDeformBackend.js';
import { encodeLocalCoordinates } from '../../src/three/backends/gpu/localAttribute.js';
import { ObjectDeformer } from '../../src/three/ObjectDeformer.js';
import { moveControlPoints } from '../../src/app/shared/latticeEdits.js';
import { installNodeShims } from '../assets/nodeShims.js';

installNodeShims();

function group(): THREE.Group {
  const root = new THREE.Group();
  const a = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 40, 8), new THREE.MeshStandardMaterial());
  const b = new THREE.Mesh(new THREE.SphereGeometry(0.6, 16, 10), new THREE.MeshStandardMaterial());
  b.position.set(0.4, 1, 0);
  b.rotation.set(0.3, 0.5, 0);
  root.add(a, b);
  return root;
}

/** The core on this thread, behind settleWith's async evaluate (what WebParallelEvaluator computes). */
const coreEvaluate = async (lattice: Lattice, positions: Float32Array, normals: Float32Array | undefined, target: DeformTarget) => {
  // a worker gets the lattice as it was when asked (a copy), and answers later
  const asked = parseLattice(stringifyLattice(lattice));
  await new Promise((r) => setTimeout(r, 1));
  const b = FfdBinding.bind(asked, positions, normals);
  b.evaluate(asked, target);
  b.dispose();
};

describe('ObjectDeformer.settleWith', () => {
  it('gives the same CPU shape as settle(), and keeps it through the first deform after bind', async () => {
    const lattice = fitLattice(new ObjectDeformer(group(), new GpuDeformBackend()).restPositionsInRoot(), { counts: [4, 4, 4] });
    moveControlPoints(lattice, [lattice.index(3, 3, 3)], [0.2, 0.1, -0.3]);
    const here = new ObjectDeformer(group(), new GpuDeformBackend());
    here.bind(lattice);
    const expected = here.deformedPositionsInRoot();
    const there = new ObjectDeformer(group(), new GpuDeformBackend());
    there.bind(lattice);
    await there.settleWith(coreEvaluate);
    there.deform(lattice, true); // the editor's deformAll after install: nothing moved, nothing to redo
    expect(there.settle(), 'settle after settleWith + an unchanged deform has nothing to do').toBe(0);
    expect(there.deformedPositionsInRoot()).toEqual(expected);
  });

  it('leaves the shape out of date when the lattice moves while it runs', async () => {
    const d = new ObjectDeformer(group(), new GpuDeformBackend());
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 3, 3] });
    d.bind(lattice);
    const running = d.settleWith(coreEvaluate);
    d.update(lattice, moveControlPoints(lattice, [0], [0.5, 0, 0]));
    await running;
    const reference = new ObjectDeformer(group(), new GpuDeformBackend());
    reference.bind(lattice);
    // the stale shape is redone by the next read: it shows the moved lattice, not the one settleWith saw
    expect(d.deformedPositionsInRoot()).toEqual(reference.deformedPositionsInRoot());
  });
});

describe('ObjectDeformer.settleWith, asked twice', () => {
  it('a second call while one runs waits for it and evaluates nothing more', async () => {
    const d = new ObjectDeformer(group(), new GpuDeformBackend());
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 3, 3] });
    moveControlPoints(lattice, [4], [0.1, 0.2, 0]);
    d.bind(lattice);
    let calls = 0;
    const counted = (l: Lattice, p: Float32Array, n: Float32Array | undefined, t: DeformTarget) => { calls++; return coreEvaluate(l, p, n, t); };
    const first = d.settleWith(counted);
    const second = d.settleWith(counted);
    expect(second).toBe(first);
    await Promise.all([first, second]);
    expect(calls).toBe(2); // one per mesh of the group, once
    expect(d.cpuShapeCurrent).toBe(true);
    expect(d.cpuShapeEvaluations).toBe(1);
    // once it has ended, a new call may evaluate again (here nothing is out of date, so nothing runs)
    await d.settleWith(counted);
    expect(calls).toBe(2);
  });
});

describe('BindHints.local', () => {
  it('the GPU binding takes precomputed local coordinates as they are, and checks their length', () => {
    const d = new ObjectDeformer(group(), new GpuDeformBackend());
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 5, 3], basis: 'bspline' });
    const rest = d.restPositionArrays();
    const local = rest.map((p) => encodeLocalCoordinates(new Float32Array(p.length), lattice, p));
    const backend = new GpuDeformBackend();
    const hinted = backend.bind(lattice, rest[0]!, undefined, { local: local[0] });
    const plain = backend.bind(lattice, rest[0]!);
    expect(hinted.local).toBe(local[0]);
    expect(Array.from(hinted.local)).toEqual(Array.from(plain.local));
    expect(() => backend.bind(lattice, rest[0]!, undefined, { local: new Float32Array(3) })).toThrow(FfdError);
    expect(() => backend.bind(lattice, rest[0]!, undefined, { local: new Float32Array(3) })).toThrow(/hints\.local: expected/);
    d.bind(lattice, local.map((l) => ({ local: l })));
    const other = new ObjectDeformer(group(), new GpuDeformBackend());
    other.bind(lattice);
    expect(d.deformedPositionsInRoot()).toEqual(other.deformedPositionsInRoot());
  });
});
