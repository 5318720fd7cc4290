// ObjectDeformer's weights API (setWeights, setWeightStrength) on both backends, against the core's weighted binding.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { FfdBinding, fitLattice, type BindWeights, type Lattice } from '../../src/core/index.js';
import { CpuDeformBackend, type DeformBackend } from '../../src/three/DeformBackend.js';
import { GpuDeformBackend } from '../../src/three/backends/gpu/GpuDeformBackend.js';
import { WEIGHT_ATTRIBUTE } from '../../src/three/backends/gpu/deformGlsl.js';
import { ObjectDeformer } from '../../src/three/ObjectDeformer.js';
import { moveControlPoints } from '../../src/app/shared/latticeEdits.js';
import { rng } from '../core/helpers.js';

/** Two meshes: one at the root's frame, one moved (mesh space ≠ root space). */
function model(): THREE.Group {
  const root = new THREE.Group();
  const a = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 40, 8), new THREE.MeshStandardMaterial({ color: 0xff0000 }));
  const b = new THREE.Mesh(new THREE.SphereGeometry(0.6, 16, 10), new THREE.MeshPhongMaterial({ color: 0x00ff00 }));
  b.position.set(0.3, 1, 0);
  b.rotation.set(0.2, 0.7, -0.1);
  root.add(a, b);
  return root;
}

function setup(backend: DeformBackend): { d: ObjectDeformer; lattice: Lattice } {
  const d = new ObjectDeformer(model(), backend);
  const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 4, 4], padding: 0.05 });
  d.bind(lattice);
  d.deform(lattice, true);
  d.update(lattice, moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(1, 2, 1)], [0.4, 0.2, -0.3]));
  return { d, lattice };
}

/** What the core makes of each mesh's rest points with its slice of the weights, in root space. */
function expected(d: ObjectDeformer, lattice: Lattice, weights: Float32Array | null, strength: number, invert: boolean): Float32Array {
  const out = new Float32Array(3 * d.vertexCount);
  let first = 0;
  for (const rest of d.restPositionArrays()) {
    const n = rest.length / 3;
    const w: BindWeights = weights ? { weights: weights.subarray(first, first + n), strength, invertWeights: invert } : { strength };
    const target = new Float32Array(3 * n);
    FfdBinding.bind(lattice, rest, undefined, w).evaluate(lattice, { positions: target });
    out.set(target, 3 * first);
    first += n;
  }
  return out;
}

function worst(a: Float32Array, b: Float32Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

describe.each([['cpu', () => new CpuDeformBackend()], ['gpu', () => new GpuDeformBackend()]] as const)('ObjectDeformer weights (%s backend)', (_name, backend) => {
  it('setWeights / setWeightStrength after bind: the core weighted result; weight 0 keeps the rest shape', () => {
    const { d, lattice } = setup(backend());
    const random = rng(5);
    const weights = Float32Array.from({ length: d.vertexCount }, (_, p) => (p % 7 === 0 ? 0 : random()));
    const rest = d.restPositionsInRoot();
    d.setWeights(weights);
    // mesh b goes through its transform and back: a float32 rounding or two of its coordinates
    expect(worst(d.deformedPositionsInRoot(), expected(d, lattice, weights, 1, false))).toBeLessThan(1e-5);
    d.setWeightStrength(0.5, true);
    expect(worst(d.deformedPositionsInRoot(), expected(d, lattice, weights, 0.5, true))).toBeLessThan(1e-5);
    d.setWeightStrength(1, false);
    const got = d.deformedPositionsInRoot();
    const first = d.restPositionArrays()[0]!.length / 3;
    // mesh a sits at the root's frame: its weight-0 vertices are the rest positions, bit for bit
    for (let p = 0; p < first; p += 7) for (let c = 0; c < 3; c++) expect(got[3 * p + c]).toBe(rest[3 * p + c]);
    // the next drag step honours the weights
    d.update(lattice, moveControlPoints(lattice, [lattice.index(0, 0, 0)], [-0.3, 0.1, 0.2]));
    expect(worst(d.deformedPositionsInRoot(), expected(d, lattice, weights, 1, false))).toBeLessThan(1e-5);
    d.setWeights(null);
    expect(d.weights).toEqual({ weights: null, strength: 1, invert: false });
    expect(worst(d.deformedPositionsInRoot(), expected(d, lattice, null, 1, false))).toBeLessThan(1e-5);
  });

  it('weights set before bind are bound with; a rebind keeps them', () => {
    const d = new ObjectDeformer(model(), backend());
    const weights = Float32Array.from({ length: d.vertexCount }, (_, p) => (p % 3) / 2);
    d.setWeights(weights);
    d.setWeightStrength(0.8);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 4, 3], padding: 0.05 });
    lattice.setPoint(lattice.index(2, 3, 2), [3, 3, 3]);
    d.bind(lattice);
    d.deform(lattice, true);
    expect(worst(d.deformedPositionsInRoot(), expected(d, lattice, weights, 0.8, false))).toBeLessThan(1e-5);
  });

  it('refuses weights of the wrong count or out of [0, 1], and a non-finite strength, changing nothing', () => {
    const { d } = setup(backend());
    expect(() => d.setWeights(new Float32Array(d.vertexCount - 1))).toThrow(`weights: expected ${d.vertexCount} weights (one per vertex), got ${d.vertexCount - 1}`);
    const bad = new Float32Array(d.vertexCount);
    bad[17] = -0.5;
    expect(() => d.setWeights(bad)).toThrow('weights: vertex 17 has weight -0.5, expected a number in [0, 1]');
    expect(() => d.setWeightStrength(Number.NaN)).toThrow('strength: expected a finite number, got NaN');
    expect(d.weights).toEqual({ weights: null, strength: 1, invert: false });
  });
});

describe('ObjectDeformer weights on the GPU backend', () => {
  it('painting (setWeights again) and the strength slider change the attribute and uniforms only: same materials, no rebind', () => {
    const { d } = setup(new GpuDeformBackend());
    const mesh = d.root.children[0] as THREE.Mesh;
    const xray = new THREE.MeshBasicMaterial({ wireframe: true });
    mesh.material = d.materialFor(mesh, xray); // a view style's material
    const weights = new Float32Array(d.vertexCount).fill(0.5);
    d.setWeights(weights); // plain program → weights program: bound again, the view style's material kept
    const patched = mesh.material as THREE.Material;
    expect(patched).toBe(d.materialFor(mesh, xray));
    const attribute = mesh.geometry.getAttribute(WEIGHT_ATTRIBUTE) as THREE.BufferAttribute;
    const version = attribute.version, evaluations = d.cpuShapeEvaluations;
    weights[3] = 1;
    d.setWeights(weights);
    d.setWeightStrength(0.3, true);
    expect(mesh.material).toBe(patched);
    expect(mesh.geometry.getAttribute(WEIGHT_ATTRIBUTE)).toBe(attribute);
    expect(attribute.array[3]).toBe(1);
    expect(attribute.version).toBeGreaterThan(version);
    // nothing evaluated on the CPU until something reads vertices
    expect(d.cpuShapeEvaluations).toBe(evaluations);
    expect(d.cpuShapeCurrent).toBe(false);
  });
});

describe('ObjectDeformer weights on the CPU backend', () => {
  it('a weights change re-weights the bindings in place (no new bind) and is bit for bit a fresh bind with them', () => {
    let binds = 0;
    const cpu = new CpuDeformBackend();
    const counting: DeformBackend = { name: 'cpu', bind: (...a) => { binds++; return cpu.bind(...a); } };
    const { d, lattice } = setup(counting);
    const bound = binds;
    const random = rng(11);
    const weights = Float32Array.from({ length: d.vertexCount }, (_, p) => (p % 5 === 0 ? 0 : random()));
    d.setWeights(weights);
    d.setWeightStrength(0.7, true);
    expect(binds).toBe(bound);
    const fresh = new ObjectDeformer(model(), new CpuDeformBackend());
    fresh.bind(lattice, undefined, { weights, strength: 0.7, invertWeights: true });
    fresh.deform(lattice, true);
    expect(Buffer.from(d.deformedPositionsInRoot().buffer)).toEqual(Buffer.from(fresh.deformedPositionsInRoot().buffer));
    // and the next drag step too
    const moved = moveControlPoints(lattice, [lattice.index(2, 1, 3)], [0.2, -0.1, 0.3]);
    d.update(lattice, moved);
    fresh.update(lattice, moved);
    expect(Buffer.from(d.deformedPositionsInRoot().buffer)).toEqual(Buffer.from(fresh.deformedPositionsInRoot().buffer));
  });
});
