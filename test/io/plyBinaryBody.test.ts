// readPlyBinaryBody against a plain property-by-property reader, on random layouts: fixed-size vertex
// records (the one-step path), records with lists (the walk), elements before and after the vertices,
// both byte orders; and the error for a non-finite coordinate (files that end early: ply.test.ts).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { readPlyBinaryBody } from '../../src/io/plyBinaryBody.js';
import { parsePlyHeader } from '../../src/io/plyHeader.js';
import { PLY_TYPE_SIZE, writePlyScalar, type PlyScalarType } from '../../src/io/plyTypes.js';
import { plyVertexLayout } from '../../src/io/plyVertexLayout.js';

const TYPES: PlyScalarType[] = ['int8', 'uint8', 'int16', 'uint16', 'int32', 'uint32', 'float32', 'float64'];
interface Prop { name: string; type: PlyScalarType; list: boolean }
interface Spec { little: boolean; vertex: Prop[]; count: number; before: boolean; after: boolean; seed: number }

const arbSpec: fc.Arbitrary<Spec> = fc.record({
  little: fc.boolean(),
  normals: fc.boolean(),
  extras: fc.array(fc.record({ type: fc.constantFrom(...TYPES), list: fc.boolean() }), { maxLength: 3 }),
  types: fc.array(fc.constantFrom(...TYPES), { minLength: 6, maxLength: 6 }),
  order: fc.array(fc.nat(), { minLength: 9, maxLength: 9 }),
  count: fc.integer({ min: 1, max: 40 }),
  before: fc.boolean(),
  after: fc.boolean(),
  seed: fc.nat(),
}).map(({ little, normals, extras, types, order, count, before, after, seed }) => {
  const names = normals ? ['x', 'y', 'z', 'nx', 'ny', 'nz'] : ['x', 'y', 'z'];
  const props: Prop[] = [
    ...names.map((name, i) => ({ name, type: types[i], list: false })),
    ...extras.map((e, i) => ({ name: `extra${i}`, ...e })),
  ];
  // a random order of the properties
  const keyed = props.map((p, i) => ({ p, k: order[i] ?? i }));
  keyed.sort((a, b) => a.k - b.k);
  return { little, vertex: keyed.map((k) => k.p), count, before, after, seed };
});

/** Bytes of a PLY with spec's elements; values from a seeded generator, each fitting its type. */
function build(spec: Spec): Uint8Array {
  const lines = ['ply', `format binary_${spec.little ? 'little' : 'big'}_endian 1.0`];
  if (spec.before) lines.push('element material 2', 'property uchar id', 'property float shine');
  lines.push(`element vertex ${spec.count}`);
  for (const p of spec.vertex) lines.push(p.list ? `property list uchar ${p.type} ${p.name}` : `property ${p.type} ${p.name}`);
  if (spec.after) lines.push('element face 2', 'property list uchar int vertex_indices');
  lines.push('end_header', '');
  const head = latin1ToBytes(lines.join('\n'));
  const body = new DataView(new ArrayBuffer(64 + spec.count * spec.vertex.length * 8 * 4));
  let o = 0, seed = spec.seed;
  const random = (): number => ((seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff);
  const put = (type: PlyScalarType, value: number): void => { writePlyScalar(body, o, type, spec.little, value); o += PLY_TYPE_SIZE[type]; };
  const value = (type: PlyScalarType): number => (type.startsWith('float') ? (random() - 0.5) * 1e3 : Math.floor(random() * 120));
  if (spec.before) for (let m = 0; m < 2; m++) { put('uint8', m); put('float32', 0.5); }
  for (let r = 0; r < spec.count; r++) {
    for (const p of spec.vertex) {
      if (!p.list) { put(p.type, value(p.type)); continue; }
      const items = Math.floor(random() * 3);
      put('uint8', items);
      for (let k = 0; k < items; k++) put(p.type, value(p.type));
    }
  }
  if (spec.after) for (let f = 0; f < 2; f++) { put('uint8', 3); for (let k = 0; k < 3; k++) put('int32', k); }
  const out = new Uint8Array(head.length + o);
  out.set(head);
  out.set(new Uint8Array(body.buffer, 0, o), head.length);
  return out;
}

/** The plain reader: every property of every record in file order. */
function reference(bytes: Uint8Array, spec: Spec, bodyStart: number) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const read = (type: PlyScalarType, at: number): number => {
    switch (type) {
      case 'int8': return view.getInt8(at);
      case 'uint8': return view.getUint8(at);
      case 'int16': return view.getInt16(at, spec.little);
      case 'uint16': return view.getUint16(at, spec.little);
      case 'int32': return view.getInt32(at, spec.little);
      case 'uint32': return view.getUint32(at, spec.little);
      case 'float32': return view.getFloat32(at, spec.little);
      case 'float64': return view.getFloat64(at, spec.little);
    }
  };
  const hasNormals = spec.vertex.some((p) => p.name === 'nx');
  const positions: number[] = [], normals: number[] = [], positionOffsets: number[] = [], normalOffsets: number[] = [];
  let o = bodyStart + (spec.before ? 2 * 5 : 0);
  for (let r = 0; r < spec.count; r++) {
    for (const p of spec.vertex) {
      if (p.list) { o += 1 + read('uint8', o) * PLY_TYPE_SIZE[p.type]; continue; }
      const axis = ['x', 'y', 'z', 'nx', 'ny', 'nz'].indexOf(p.name);
      if (axis >= 0) {
        const [values, offsets] = axis < 3 ? [positions, positionOffsets] : [normals, normalOffsets];
        values[3 * r + (axis % 3)] = read(p.type, o);
        offsets[3 * r + (axis % 3)] = o;
      }
      o += PLY_TYPE_SIZE[p.type];
    }
  }
  return { positions, normals: hasNormals ? normals : null, positionOffsets, normalOffsets: hasNormals ? normalOffsets : null };
}

function parse(bytes: Uint8Array) {
  const header = parsePlyHeader(bytes);
  return { header, body: readPlyBinaryBody(bytes, header, plyVertexLayout(header)) };
}

const plain = (a: Float64Array | null): number[] | null => (a ? Array.from(a) : null);

describe('readPlyBinaryBody', () => {
  it('reads what a plain property-by-property reader reads, for any layout and byte order', () => {
    fc.assert(fc.property(arbSpec, (spec) => {
      const bytes = build(spec);
      const { header, body } = parse(bytes);
      const expected = reference(bytes, spec, header.bodyStart);
      expect(plain(body.positions)).toEqual(expected.positions);
      expect(plain(body.positionOffsets)).toEqual(expected.positionOffsets);
      expect(plain(body.normals)).toEqual(expected.normals);
      expect(plain(body.normalOffsets)).toEqual(expected.normalOffsets);
    }), { numRuns: 300 });
  });

  it('names the first non-finite coordinate in file order, not in property order', () => {
    const spec: Spec = { little: false, vertex: ['x', 'y', 'z'].map((name) => ({ name, type: 'float32' as const, list: false })), count: 4, before: false, after: false, seed: 2 };
    const bytes = build(spec);
    const bodyStart = parsePlyHeader(bytes).bodyStart;
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    view.setFloat32(bodyStart + 1 * 12 + 8, Infinity); // vertex 2's z
    view.setFloat32(bodyStart + 2 * 12 + 0, NaN); // vertex 3's x
    expect(() => parse(bytes)).toThrow(`byte ${bodyStart + 20}: vertex 2 has a non-finite z Infinity`);
  });
});
