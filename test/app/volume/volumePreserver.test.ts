import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { fitLattice, signedVolume } from '../../../src/core/index.js';
import { snapToGrid, type ModelTriangles } from '../../../src/app/volume/modelTriangles.js';
import { VolumePreserver } from '../../../src/app/volume/volumePreserver.js';

function sphereMesh(): ModelTriangles {
  const g = new THREE.SphereGeometry(1, 32, 16);
  const rest = new Float32Array(g.getAttribute('position').array as Float32Array);
  return { rest, index: Uint32Array.from(g.index!.array), vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
}

function volumeUnder(mesh: ModelTriangles, lattice: ReturnType<typeof fitLattice>): number {
  const out = new Float64Array(mesh.weldedRest.length);
  for (let i = 0; i < out.length; i += 3) out.set(lattice.evaluate([mesh.weldedRest[i]!, mesh.weldedRest[i + 1]!, mesh.weldedRest[i + 2]!]), i);
  return signedVolume(out, mesh.index);
}

describe('VolumePreserver (control-point edits)', () => {
  it('restores the volume from before the edit and leaves the points the user moved where they are', () => {
    const mesh = sphereMesh();
    const lattice = fitLattice(mesh.rest, { counts: [4, 4, 4] });
    const preserver = new VolumePreserver();
    preserver.begin(mesh, lattice);
    const v0 = volumeUnder(mesh, lattice);
    const moved = [lattice.index(1, 3, 1), lattice.index(2, 3, 2)];
    for (const i of moved) { const p = lattice.getPoint(i); lattice.setPoint(i, [p[0], p[1] + 0.6, p[2]]); }
    const at = moved.map((i) => lattice.getPoint(i));
    expect(Math.abs(volumeUnder(mesh, lattice) - v0) / v0).toBeGreaterThan(1e-2);
    const changed = preserver.correctAround(mesh, lattice, moved);
    expect(changed.length).toBeGreaterThan(0);
    for (const i of moved) expect(Array.from(changed)).not.toContain(i);
    expect(moved.map((i) => lattice.getPoint(i))).toEqual(at);
    expect(Math.abs(volumeUnder(mesh, lattice) - v0) / v0).toBeLessThan(1e-6);
  });

  it('on a cylinder, moving one point of the axis ring keeps the whole ring (it moves as one) out of the correction', () => {
    const mesh = sphereMesh();
    const lattice = fitLattice(mesh.rest, { shape: 'cylinder', counts: [3, 6, 4] });
    const preserver = new VolumePreserver();
    preserver.begin(mesh, lattice);
    const v0 = volumeUnder(mesh, lattice);
    const axis = lattice.index(0, 2, 1), ring = [0, 1, 2, 3, 4, 5].map((j) => lattice.index(0, j, 1));
    const p = lattice.getPoint(axis);
    lattice.setPoint(axis, [p[0] + 0.8, p[1] + 0.8, p[2]]);
    const at = ring.map((i) => lattice.getPoint(i));
    expect(Math.abs(volumeUnder(mesh, lattice) - v0) / v0).toBeGreaterThan(1e-3);
    const changed = preserver.correctAround(mesh, lattice, [axis]);
    expect(changed.length).toBeGreaterThan(0);
    for (const i of ring) expect(Array.from(changed)).not.toContain(i);
    expect(ring.map((i) => lattice.getPoint(i))).toEqual(at);
    expect(Math.abs(volumeUnder(mesh, lattice) - v0) / v0).toBeLessThan(1e-6);
  });

  it('with painted weights, restores the volume of the weighted deformation (new weights, a new keeper)', () => {
    const mesh = sphereMesh();
    const n = mesh.vertexCount;
    const values = Float32Array.from({ length: n }, (_, v) => (mesh.rest[3 * v + 1]! > 0 ? 0.3 : 1));
    let weights = { weights: values, strength: 0.9 };
    let key = {};
    const weighted: ModelTriangles = { ...mesh, weldedRest: mesh.weldedRest, weighting: () => ({ key, weights }) };
    // plainly: x = X + c·(L(X) − X), c = w·s
    const volume = (lattice: ReturnType<typeof fitLattice>) => {
      const X = weighted.weldedRest, out = new Float64Array(X.length);
      for (let v = 0; v < n; v++) {
        const x: [number, number, number] = [X[3 * v]!, X[3 * v + 1]!, X[3 * v + 2]!];
        const d = lattice.evaluate(x), c = weights.weights[v]! * weights.strength;
        for (let k = 0; k < 3; k++) out[3 * v + k] = x[k]! + c * (d[k]! - x[k]!);
      }
      return signedVolume(out, mesh.index);
    };
    const lattice = fitLattice(mesh.rest, { counts: [4, 4, 4] });
    const preserver = new VolumePreserver();
    for (const dy of [0.6, -0.4]) {
      preserver.begin(weighted, lattice);
      const v0 = volume(lattice);
      const moved = [lattice.index(1, 3, 1), lattice.index(2, 3, 2)];
      for (const i of moved) { const p = lattice.getPoint(i); lattice.setPoint(i, [p[0], p[1] + dy, p[2]]); }
      expect(Math.abs(volume(lattice) - v0) / v0).toBeGreaterThan(1e-2);
      preserver.correctAround(weighted, lattice, moved);
      expect(Math.abs(volume(lattice) - v0) / v0).toBeLessThan(1e-6);
      // the person paints again: other weights, the next edit keeps their volume
      weights = { weights: values.map((w) => 1.3 - w), strength: 0.9 };
      key = {};
    }
  });

  it('corrects every step up to 200k vertices, above that once at the end', () => {
    expect(VolumePreserver.everyStep(200_000)).toBe(true);
    expect(VolumePreserver.everyStep(200_001)).toBe(false);
  });
});
