import { WebIO } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { fitLattice, type BasisKind, type Lattice, type OutsideMode } from '../../src/core/index.js';
import { deformMesh } from '../../src/io/deformMesh.js';
import { encodeGlb, readMeshBytes } from '../../src/io/meshBytes.js';
import { parseObj } from '../../src/io/obj.js';
import { realFiles, type RealFile } from './realFiles.js';

const files = await realFiles();

function restLattice(positions: Float64Array, basis: BasisKind, outside: OutsideMode): Lattice {
  return fitLattice(positions, { counts: [4, 4, 4], basis, outside, padding: 0.05 });
}

/** What the file is when read and written back with no deformation at all (glTF is re-encoded). */
async function untouched(file: RealFile): Promise<Uint8Array> {
  if (file.format === 'glb' || file.format === 'gltf') return (await readMeshBytes(file.format, file.bytes)).encode('glb');
  return file.bytes;
}

async function deformed(file: RealFile, lattice: (positions: Float64Array) => Lattice): Promise<{ bytes: Uint8Array; rest: Float64Array; restNormals: Float64Array | null; out: Float64Array; outNormals: Float64Array | null }> {
  const mesh = await readMeshBytes(file.format, file.bytes);
  const rest = mesh.document.positions.slice(), restNormals = mesh.document.normals?.slice() ?? null;
  deformMesh(lattice(rest), mesh.document);
  const out = mesh.document.positions.slice(), outNormals = mesh.document.normals?.slice() ?? null;
  return { bytes: await mesh.encode(file.format === 'gltf' ? 'glb' : file.format), rest, restNormals, out, outNormals };
}

const sameBits = (a: ArrayLike<number>, b: ArrayLike<number>, o: number): boolean =>
  Object.is(a[o], b[o]) && Object.is(a[o + 1], b[o + 1]) && Object.is(a[o + 2], b[o + 2]);

describe('deformMesh: unchanged means identical', () => {
  it('the real files have what the test is about (normals, Blender spellings)', () => {
    expect(files.filter((f) => f.normals).length).toBeGreaterThanOrEqual(9);
    const blender = new TextDecoder().decode(files.find((f) => f.name === 'Blender-style OBJ')!.bytes);
    expect(blender).toContain('vn 0.6040 -0.0000 0.7970');
    expect(blender).toMatch(/^v -?\d\.\d{6} /m);
  });

  for (const basis of ['bernstein', 'bspline', 'catmull-rom', 'linear'] as const) {
    for (const outside of ['keep', 'extend'] as const) {
      it.each(files.map((f) => [f.name, f]))(`a rest ${basis} lattice (${outside}) writes %s back byte for byte`, async (_, file) => {
        const result = await deformed(file as RealFile, (p) => restLattice(p, basis, outside));
        expect(result.bytes).toEqual(await untouched(file as RealFile));
        expect(Array.from(result.out)).toEqual(Array.from(result.rest));
        if (result.restNormals) expect(Array.from(result.outNormals!)).toEqual(Array.from(result.restNormals));
      });
    }
  }

  it.each(files.map((f) => [f.name, f]))('a bent keep lattice over half of %s leaves the other half bit for bit', async (_, f) => {
    const file = f as RealFile;
    let moved = 0;
    const result = await deformed(file, (p) => {
      // a lattice around the vertices with x below the median: the others are outside it
      const xs = Array.from({ length: p.length / 3 }, (_, v) => p[3 * v]).sort((a, b) => a - b);
      const median = xs[Math.floor(xs.length / 2)];
      const half = p.filter((_, i) => p[i - (i % 3)] < median);
      const lattice = fitLattice(half, { counts: [4, 4, 4], basis: 'bspline', outside: 'keep', padding: 0 });
      const q = lattice.index(1, 2, 1), [x, y, z] = lattice.getPoint(q);
      lattice.setPoint(q, [x + 0.2, y - 0.1, z + 0.15]);
      return lattice;
    });
    const text = file.format === 'obj' ? parseObj(new TextDecoder('latin1').decode(result.bytes)) : null;
    for (let o = 0; o < result.rest.length; o += 3) {
      const still = sameBits(result.out, result.rest, o);
      if (!still) { moved++; continue; }
      if (text) expect(sameBits(text.positions, result.rest, o)).toBe(true);
    }
    expect(moved).toBeGreaterThan(0);
    expect(moved).toBeLessThan(result.rest.length / 3);
    // per-vertex normals of vertices that did not move are the rest normals, exactly
    if (result.restNormals && result.restNormals.length === result.rest.length && file.format !== 'obj') {
      for (let o = 0; o < result.rest.length; o += 3) {
        if (sameBits(result.out, result.rest, o)) expect(sameBits(result.outNormals!, result.restNormals, o)).toBe(true);
      }
    }
    if (file.format === 'stl' || file.format === 'ply' || file.format === 'obj') {
      const back = await readMeshBytes(file.format, result.bytes);
      for (let o = 0; o < result.rest.length; o += 3) {
        if (sameBits(result.out, result.rest, o)) expect(sameBits(back.document.positions, result.rest, o)).toBe(true);
      }
    }
  });

  it('a Blender normal used only by unmoved vertices keeps its spelling; turned ones keep their length', async () => {
    const file = files.find((f) => f.name === 'Blender-style OBJ')!;
    const mesh = await readMeshBytes('obj', file.bytes);
    const rest = mesh.document.positions.slice(), restNormals = mesh.document.normals!.slice();
    // bend only the bottom (y < -0.5): the flat normal 0.6040 sits at vertices 1, 2, 10 on top
    const bottom = rest.filter((_, i) => rest[i - (i % 3) + 1] < -0.5);
    const lattice = fitLattice(bottom, { counts: [3, 3, 3], basis: 'linear', outside: 'keep', padding: 0.01 });
    lattice.setPoint(lattice.index(1, 1, 1), [0.3, -1, 0.2]);
    deformMesh(lattice, mesh.document);
    const text = new TextDecoder('latin1').decode(await mesh.encode('obj'));
    expect(text).toContain('vn 0.6040 -0.0000 0.7970');
    const normals = mesh.document.normals!;
    let turned = 0;
    for (let o = 0; o < normals.length; o += 3) {
      if (sameBits(normals, restNormals, o)) continue;
      turned++;
      expect(Math.hypot(normals[o], normals[o + 1], normals[o + 2])).toBeCloseTo(Math.hypot(restNormals[o], restNormals[o + 1], restNormals[o + 2]), 14);
    }
    expect(turned).toBeGreaterThan(0);
    const changedLines = text.split('\n').filter((line, i) => line !== new TextDecoder('latin1').decode(file.bytes).split('\n')[i]);
    expect(changedLines.filter((line) => !/^vn? /.test(line))).toEqual([]);
  });

  it('GLB normals of a rest lattice are the exporter\'s float32 values, bit for bit', async () => {
    const file = files.find((f) => f.name === 'three GLTFExporter glb')!;
    const result = await deformed(file, (p) => restLattice(p, 'bernstein', 'extend'));
    const io = new WebIO();
    const before = await io.readBinary(file.bytes), after = await io.readBinary(result.bytes);
    const arrays = (d: typeof before) => d.getRoot().listAccessors().map((a) => Array.from(a.getArray()!));
    expect(arrays(after)).toEqual(arrays(before));
    expect(before.getRoot().listMeshes()[0].listPrimitives()[0].getAttribute('NORMAL')).not.toBeNull();
    expect(result.bytes).toEqual(await encodeGlb(io, await io.readBinary(file.bytes)));
  });
});
