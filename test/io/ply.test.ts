import { describe, expect, it } from 'vitest';
import { bytesToLatin1, latin1ToBytes } from '../../src/io/latin1.js';
import { parsePly } from '../../src/io/ply.js';

const HEADER = (format: string) => [
  'ply',
  `format ${format} 1.0`,
  'comment made by a test',
  'obj_info generator: hand',
  'element material 1',
  'property uchar id',
  'element vertex 3',
  'property float x',
  'property float y',
  'property double z',
  'property float nx',
  'property float ny',
  'property float nz',
  'property uchar red',
  'property list uchar float uv',
  'element face 1',
  'property list uchar int vertex_indices',
  'end_header',
  '',
].join('\n');

const VERTS = [[0, 0, 0.1], [1, 0, 0.2], [0, 1, 1 / 3]];
const NORMS = [[0, 0, 1], [0, 0, 1], [0.6, 0, 0.8]];

const ASCII = HEADER('ascii') + [
  '7',
  '0 0 0.1 0 0 1 255 2 0.5 0.5',
  '1   0 0.2 0 0 1 128 0',
  '0 1 0.3333333333333333 0.6 0 0.8 0 1 0.25',
  '3 0 1 2',
  '',
].join('\n');

/** The same content as ASCII, written in binary with the given endianness. */
function binaryPly(little: boolean, trailing = true): Uint8Array {
  const head = latin1ToBytes(HEADER(little ? 'binary_little_endian' : 'binary_big_endian'));
  const body = new DataView(new ArrayBuffer(1024));
  let o = 0;
  body.setUint8(o, 7); o += 1;
  const uv = [[0.5, 0.5], [], [0.25]];
  VERTS.forEach((v, i) => {
    body.setFloat32(o, v[0], little); body.setFloat32(o + 4, v[1], little); body.setFloat64(o + 8, v[2], little); o += 16;
    NORMS[i].forEach((n) => { body.setFloat32(o, n, little); o += 4; });
    body.setUint8(o, [255, 128, 0][i]); o += 1;
    body.setUint8(o, uv[i].length); o += 1;
    uv[i].forEach((t) => { body.setFloat32(o, t, little); o += 4; });
  });
  body.setUint8(o, 3); o += 1;
  [0, 1, 2].forEach((k) => { body.setInt32(o, k, little); o += 4; });
  if (trailing) { body.setUint8(o, 0x42); o += 1; } // junk after the last element survives
  const out = new Uint8Array(head.length + o);
  out.set(head);
  out.set(new Uint8Array(body.buffer, 0, o), head.length);
  return out;
}

/** Body bytes of binaryPly(): material 1, vertices 38 + 30 + 34, face 13, trailing 1. */
function binaryBodyLength(): number {
  return 1 + 38 + 30 + 34 + 13 + 1;
}

describe('PLY ascii', () => {
  it('round-trips unchanged bytes identically and reads positions and normals', () => {
    const bytes = latin1ToBytes(ASCII);
    const doc = parsePly(bytes);
    expect(doc.encode()).toEqual(bytes);
    expect(Array.from(doc.positions)).toEqual(VERTS.flat());
    expect(Array.from(doc.normals!)).toEqual(NORMS.flat());
    expect(doc.normalRefs).toBeNull(); // one normal per vertex
  });

  it('rewrites x y z / nx ny nz in their own type and keeps every other token', () => {
    const doc = parsePly(latin1ToBytes(ASCII));
    const moved = [0.1, 2, 1 / 7, 1, 0, 0.2, -0.5, 1, 1e-20];
    doc.positions.set(moved);
    doc.normals![0] = 0.1;
    const text = bytesToLatin1(doc.encode());
    expect(text.startsWith(HEADER('ascii'))).toBe(true);
    // float x/y: shortest float32 text; double z: full float64.
    expect(text).toContain('\n0.1 2 0.14285714285714285 0.1 0 1 255 2 0.5 0.5\n');
    expect(text).toContain('\n1   0 0.2 0 0 1 128 0\n');
    const again = parsePly(latin1ToBytes(text));
    const stored = moved.map((x, i) => (i % 3 === 2 ? x : Math.fround(x)));
    expect(Array.from(again.positions, (x, i) => (i % 3 === 2 ? x : Math.fround(x)))).toEqual(stored);
    expect(again.positions[2]).toBe(1 / 7);
  });

  it('reports malformed input with line numbers', () => {
    expect(() => parsePly(latin1ToBytes(ASCII.replace('1   0 0.2', '1   zz 0.2')))).toThrow('line 21: vertex 2 has a non-numeric coordinate "zz" (y)');
    expect(() => parsePly(latin1ToBytes(ASCII.replace('0 1 0.333', 'nan 1 0.333')))).toThrow('vertex 3 has a non-finite coordinate "nan" (x)');
    expect(() => parsePly(latin1ToBytes(ASCII.slice(0, ASCII.length - 6)))).toThrow('PLY ends inside element face 1 of 1');
    expect(() => parsePly(latin1ToBytes(ASCII.replace('end_header', 'end_headr')))).toThrow('no "end_header"');
    expect(() => parsePly(latin1ToBytes(ASCII.replace('property float y', 'property flaot y')))).toThrow('line 9: unknown PLY property type "flaot"');
    expect(() => parsePly(latin1ToBytes(ASCII.replace('property float y', 'property float why')))).toThrow('no y property');
    expect(() => parsePly(latin1ToBytes(ASCII.replace('element vertex 3', 'element vertex 0')))).toThrow('no vertices');
    expect(() => parsePly(latin1ToBytes('solid x\n'))).toThrow('not a PLY file');
  });
});

describe.each([['binary_little_endian', true], ['binary_big_endian', false]] as const)('PLY %s', (_, little) => {
  it('round-trips unchanged bytes identically', () => {
    const bytes = binaryPly(little);
    const doc = parsePly(bytes);
    expect(doc.encode()).toEqual(bytes);
    expect(Array.from(doc.positions)).toEqual(VERTS.flat().map((x, i) => (i % 3 === 2 ? x : Math.fround(x))));
    expect(Array.from(doc.normals!)).toEqual(NORMS.flat().map(Math.fround));
  });

  it('writes float32 x/y and float64 z in place, keeping the other bytes', () => {
    const bytes = binaryPly(little);
    const doc = parsePly(bytes);
    const moved = [1 / 3, 2 / 3, 1 / 3, 4, 5, 6, 7, 8, Math.PI];
    doc.positions.set(moved);
    doc.normals!.set([0, 1, 0], 6);
    const written = doc.encode();
    expect(written.length).toBe(bytes.length);
    const again = parsePly(written);
    expect(Array.from(again.positions)).toEqual(moved.map((x, i) => (i % 3 === 2 ? x : Math.fround(x))));
    expect(Array.from(again.normals!.subarray(6))).toEqual([0, 1, 0]);
    // Only coordinate bytes changed: vertex records start at body bytes 1, 39, 69 and hold
    // x y z nx ny nz in their first 28 bytes; colour, uv lists, faces and the trailing byte stay.
    const head = bytes.length - binaryBodyLength();
    const diff = Array.from(written).flatMap((b, i) => (b !== bytes[i] ? [i - head] : []));
    expect(diff.length).toBeGreaterThan(0);
    expect(diff.filter((i) => ![1, 39, 69].some((start) => i >= start && i < start + 28))).toEqual([]);
  });

  it('reports a truncated body with its byte offset', () => {
    const bytes = binaryPly(little, false);
    expect(() => parsePly(bytes.subarray(0, bytes.length - 3))).toThrow(/byte \d+: binary PLY ends inside element face 1 of 1/);
    expect(() => parsePly(bytes.subarray(0, bytes.length - 30))).toThrow(/PLY body is too short: element vertex declares 3 records, which need at least \d+ bytes, but the body holds \d+/);
  });
});
