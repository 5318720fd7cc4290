import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding } from '../../src/core/binding.js';
import { fitLattice } from '../../src/core/fit.js';
import { deformMesh } from '../../src/io/deformMesh.js';
import { parseStl } from '../../src/io/stl.js';
import { unweld, weldPositions } from '../../src/io/weldPositions.js';

/** A binary STL of `triangles` (9 coordinates each). */
function binaryStl(triangles: number[][]): Uint8Array {
  const bytes = new Uint8Array(84 + 50 * triangles.length);
  const view = new DataView(bytes.buffer);
  view.setUint32(80, triangles.length, true);
  triangles.forEach((t, i) => t.forEach((x, c) => view.setFloat32(84 + 50 * i + 12 + 4 * c, x, true)));
  return bytes;
}

describe('weldPositions', () => {
  it('keeps each distinct triple once (bit for bit: 0 and -0 differ) and indexes every vertex to its own', () => {
    const value = fc.constantFrom(0, -0, 1, -1, 0.5, 1e-300, 2.5);
    fc.assert(fc.property(fc.array(fc.tuple(value, value, value), { minLength: 1, maxLength: 60 }), (triples) => {
      const positions = Float64Array.from(triples.flat());
      const weld = weldPositions(positions);
      const keys = triples.map((t) => t.map((x) => (Object.is(x, -0) ? '-0' : String(x))).join(' '));
      const distinct = [...new Set(keys)];
      if (distinct.length === triples.length) { expect(weld).toBeNull(); return; }
      expect(weld).not.toBeNull();
      const back = unweld(weld!, weld!.unique);
      expect([...back].every((x, i) => Object.is(x, positions[i]))).toBe(true);
      expect(weld!.unique.length).toBe(3 * distinct.length);
      // in order of first use
      expect(Array.from({ length: distinct.length }, (_, u) => [...weld!.unique.subarray(3 * u, 3 * u + 3)].map((x) => (Object.is(x, -0) ? '-0' : String(x))).join(' '))).toEqual(distinct);
    }));
  });

  it('an STL deformed with its corners welded gets every corner\'s own evaluation, bit for bit', () => {
    // a closed octahedron: each of its 6 points is a corner of 4 triangles
    const p = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
    const faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
    const document = parseStl(binaryStl(faces.map((f) => f.flatMap((v) => p[v].map((x) => x * 0.7 + 0.1)))));
    const rest = document.positions.slice();
    expect(weldPositions(rest)!.unique.length).toBe(18);
    const lattice = fitLattice(rest, { counts: [4, 4, 4] });
    lattice.points.forEach((_, i, points) => { points[i] += Math.sin(i) * 0.05; });
    const reference = new Float64Array(rest.length);
    FfdBinding.bind(lattice, rest).evaluate(lattice, { positions: reference });
    deformMesh(lattice, document);
    expect([...document.positions].every((x, i) => Object.is(x, Object.is(reference[i], rest[i]) ? rest[i] : reference[i]))).toBe(true);
    expect(document.positions).not.toEqual(rest);
  });
});
