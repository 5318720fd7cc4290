import { describe, expect, it } from 'vitest';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { detectStlFlavour, parseStl } from '../../src/io/stl.js';

const ASCII = `solid corner
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
  facet normal 0 0 -1
    outer loop
      vertex 0 0 0
      vertex 0 1 0
      vertex 1 0 0
    endloop
  endfacet
endsolid corner
solid second
facet normal 1.0e+00 0.0e+00 0.0e+00
outer loop
vertex 2 0 0
vertex 2 1 0
vertex 2 0 1
endloop
endfacet
endsolid second
`;

/** Binary STL with a header that starts with "solid" (as many exporters write) and attribute bytes. */
function binaryStl(triangles: number[][], header = 'solid but binary', attribute = 0xbeef): Uint8Array {
  const bytes = new Uint8Array(84 + 50 * triangles.length);
  bytes.set(latin1ToBytes(header));
  const view = new DataView(bytes.buffer);
  view.setUint32(80, triangles.length, true);
  triangles.forEach((t, i) => {
    const base = 84 + 50 * i;
    view.setFloat32(base + 8, 1, true); // normal (0, 0, 1)
    t.forEach((x, c) => view.setFloat32(base + 12 + 4 * c, x, true));
    view.setUint16(base + 48, attribute + i, true);
  });
  return bytes;
}

const TRIS = [[0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 0, 0.1, 1, 0, 0.1, 0, 1, 0.1]];

describe('STL ascii', () => {
  it('round-trips unchanged bytes identically', () => {
    const bytes = latin1ToBytes(ASCII);
    const doc = parseStl(bytes);
    expect(doc.flavour).toBe('ascii');
    expect(doc.positions.length).toBe(27);
    expect(doc.encode()).toEqual(bytes);
  });

  it('writes new positions exactly and recomputes the normals of moved facets only', () => {
    const doc = parseStl(latin1ToBytes(ASCII));
    // Lift vertex 2 of facet 1 out of the plane; facets 2 and 3 stay.
    doc.positions[5] = 1 / 3;
    const out = parseStl(doc.encode());
    expect(out.flavour).toBe('ascii');
    expect(Array.from(out.positions)).toEqual(Array.from(doc.positions));
    const text = new TextDecoder().decode(doc.encode());
    const n = [-1 / 3, 0, 1];
    const len = Math.hypot(...n);
    expect(text).toContain(`facet normal ${n[0] / len} 0 ${n[2] / len}\n`);
    expect(text).toContain('facet normal 0 0 -1\n');
    expect(text).toContain('facet normal 1.0e+00 0.0e+00 0.0e+00\n');
    expect(text.endsWith('endsolid second\n')).toBe(true);
  });

  it('names the problem and line of malformed input', () => {
    expect(() => parseStl(latin1ToBytes(ASCII.replace('vertex 1 0 0', 'vertex 1 zero 0')))).toThrow('line 5: facet 1 vertex 2 has a non-numeric coordinate "zero"');
    expect(() => parseStl(latin1ToBytes(ASCII.replace('      vertex 0 1 0\n    endloop', '    endloop')))).toThrow('line 6: expected "vertex" in facet 1');
    expect(() => parseStl(latin1ToBytes('solid empty\nendsolid empty\n'))).toThrow('no facets');
    expect(() => parseStl(latin1ToBytes(ASCII.slice(0, 200)))).toThrow(/file ends/);
    expect(() => parseStl(latin1ToBytes(ASCII.replace('vertex 0 0 0', 'vertex 0 0 NaN')))).toThrow('non-finite coordinate "NaN"');
  });
});

describe('STL binary', () => {
  it('is detected by size even when the header starts with "solid"', () => {
    expect(detectStlFlavour(binaryStl(TRIS))).toBe('binary');
    expect(detectStlFlavour(latin1ToBytes(ASCII))).toBe('ascii');
    expect(detectStlFlavour(latin1ToBytes('solid x\nendsolid x\n'))).toBe('ascii');
  });

  it('keeps padding after the last triangle, even under a "solid" header', () => {
    const padded = new Uint8Array([...binaryStl(TRIS), 0, 0, 7]);
    const doc = parseStl(padded);
    expect(doc.flavour).toBe('binary');
    doc.positions[0] = 0.5;
    const written = doc.encode();
    expect(written.length).toBe(padded.length);
    expect(Array.from(written.subarray(-3))).toEqual([0, 0, 7]);
  });

  it('round-trips unchanged bytes identically and reads float32 corners', () => {
    const bytes = binaryStl(TRIS);
    const doc = parseStl(bytes);
    expect(doc.flavour).toBe('binary');
    expect(Array.from(doc.positions)).toEqual(TRIS.flat().map(Math.fround));
    expect(doc.encode()).toEqual(bytes);
  });

  it('writes float32 positions, keeps header and attribute bytes, recomputes moved normals', () => {
    const bytes = binaryStl(TRIS);
    const doc = parseStl(bytes);
    doc.positions[0] = 0.123456789; // corner 1 of triangle 1
    const written = doc.encode();
    expect(written.subarray(0, 80)).toEqual(bytes.subarray(0, 80));
    const view = new DataView(written.buffer, written.byteOffset);
    expect(view.getUint16(84 + 48, true)).toBe(0xbeef);
    expect(view.getUint16(134 + 48, true)).toBe(0xbeef + 1);
    expect(written.subarray(134)).toEqual(bytes.subarray(134)); // triangle 2 untouched
    const again = parseStl(written);
    expect(again.positions[0]).toBe(Math.fround(0.123456789));
    // Still in the z = 0 plane, corners counter-clockwise: normal stays +z.
    expect([view.getFloat32(84, true), view.getFloat32(88, true), view.getFloat32(92, true)]).toEqual([0, 0, 1]);
    doc.positions[2] = 1; // now tilted
    const tilted = new DataView(doc.encode().buffer);
    expect(tilted.getFloat32(84, true)).toBeGreaterThan(0.1);
  });

  it('reports truncation, empty files and NaN corners', () => {
    const bytes = binaryStl(TRIS, 'binary header');
    new DataView(bytes.buffer).setUint32(80, 1000, true);
    expect(() => parseStl(bytes)).toThrow('binary STL says 1000 triangles but the file holds 2');
    expect(() => parseStl(binaryStl(TRIS, 'x').subarray(0, 150))).toThrow('binary STL says 2 triangles but the file holds 1');
    expect(() => parseStl(new Uint8Array(40))).toThrow('shorter than its 84-byte header');
    expect(() => parseStl(binaryStl([], 'x'))).toThrow('no triangles');
    expect(() => parseStl(binaryStl([[0, 0, 0, NaN, 0, 0, 0, 1, 0]], 'x'))).toThrow('triangle 1 corner 2 has a non-finite coordinate NaN');
  });
});
