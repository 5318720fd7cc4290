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

  it('corrects every step up to 200k vertices, above that once at the end', () => {
    expect(VolumePreserver.everyStep(200_000)).toBe(true);
    expect(VolumePreserver.everyStep(200_001)).toBe(false);
  });
});
