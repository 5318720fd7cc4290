// Writing weights back (issue 18): PLY vertex property, glTF `_WEIGHT`, OBJ sidecar; write then read
// gives them back to the format's precision, and every other byte (PLY) or field (glTF) is kept.
import { Document, WebIO } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { gltfMeshDocument } from '../../src/io/gltf.js';
import { parseGltfContainer } from '../../src/io/gltfJson.js';
import { validateGlb } from './morphFixtures.js';
import { setGltfWeights } from '../../src/io/gltfWeights.js';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { deformMeshBytes } from '../../src/io/meshBytes.js';
import { parseObj } from '../../src/io/obj.js';
import { parsePly } from '../../src/io/ply.js';
import { readPlyWeights, writePlyWeights } from '../../src/io/plyWeights.js';
import { withWeights } from '../../src/io/weightsOutput.js';
import { parseWeightsText } from '../../src/io/weightsText.js';
import { Lattice } from '../../src/core/index.js';

type Format = 'ascii' | 'binary_little_endian' | 'binary_big_endian';
const VERTS = [[0, 0, 0.1], [1, 0, 0.2], [0, 1, 1 / 3]];
const UV = [[0.5, 0.5], [], [0.25]];

/**
 * A PLY with an element before the vertices, a list property among them, faces after and (binary)
 * a trailing byte; `weight` (type and values) is the vertex element's last property when given.
 * Built by hand: the reference a writer's output is compared with byte for byte.
 */
function ply(format: Format, weight?: { type: 'float' | 'uchar' | 'short'; values: number[]; text?: string[] }): Uint8Array {
  const header = ['ply', `format ${format} 1.0`, 'comment test', 'element material 1', 'property uchar id', 'element vertex 3',
    'property float x', 'property float y', 'property double z', 'property list uchar float uv', 'property uchar red',
    ...(weight ? [`property ${weight.type} weight`] : []), 'element face 1', 'property list uchar int vertex_indices', 'end_header', ''].join('\n');
  if (format === 'ascii') {
    const rows = VERTS.map((v, i) => [...v.map(String), String(UV[i].length), ...UV[i].map(String), '9',
      ...(weight ? [weight.text?.[i] ?? String(weight.values[i])] : [])].join(' '));
    return latin1ToBytes(`${header}7\n${rows.join('\n')}\n3 0 1 2\n`);
  }
  const little = format === 'binary_little_endian';
  const body = new DataView(new ArrayBuffer(1024));
  let o = 0;
  body.setUint8(o++, 7);
  VERTS.forEach((v, i) => {
    body.setFloat32(o, v[0], little); body.setFloat32(o + 4, v[1], little); body.setFloat64(o + 8, v[2], little); o += 16;
    body.setUint8(o++, UV[i].length);
    UV[i].forEach((t) => { body.setFloat32(o, t, little); o += 4; });
    body.setUint8(o++, 9);
    if (weight?.type === 'float') { body.setFloat32(o, weight.values[i], little); o += 4; }
    if (weight?.type === 'uchar') body.setUint8(o++, weight.values[i]);
    if (weight?.type === 'short') { body.setInt16(o, weight.values[i], little); o += 2; }
  });
  body.setUint8(o++, 3);
  [0, 1, 2].forEach((k) => { body.setInt32(o, k, little); o += 4; });
  body.setUint8(o++, 0x42);
  const head = latin1ToBytes(header);
  const out = new Uint8Array(head.length + o);
  out.set(head);
  out.set(new Uint8Array(body.buffer, 0, o), head.length);
  return out;
}

const FORMATS: Format[] = ['ascii', 'binary_little_endian', 'binary_big_endian'];

describe('PLY weights as a vertex property', () => {
  it.each(FORMATS)('%s: adds `property float weight` and a value per vertex: byte for byte the file made with it', (format) => {
    const weights = [0.25, 1, 0.1];
    const written = writePlyWeights(ply(format), weights);
    const f32 = weights.map(Math.fround);
    // ascii spells each value as the shortest float32 text, which for these is the plain decimal
    expect(Buffer.from(written).equals(Buffer.from(ply(format, { type: 'float', values: f32, text: ['0.25', '1', '0.1'] })))).toBe(true);
    const document = parsePly(written);
    expect([...document.positions]).toEqual([...parsePly(ply(format)).positions]);
    // float32 precision (ascii text reads as the double it spells, whose float32 is the weight's)
    expect([...readPlyWeights(document)].map(Math.fround)).toEqual(f32);
  });

  it('ascii: the longest float32 texts (0.0000011331584...) fit, and read back as float32', () => {
    const weights = [1.13315844e-6, 1 / 3, 1.17549435e-38];
    const written = writePlyWeights(ply('ascii'), weights);
    expect([...readPlyWeights(parsePly(written))].map(Math.fround)).toEqual(weights.map(Math.fround));
    expect(new TextDecoder().decode(written).endsWith('3 0 1 2\n')).toBe(true);
  });

  it.each(FORMATS)('%s: replaces an existing float property in place; equal values keep their bytes', (format) => {
    const before = ply(format, { type: 'float', values: [0.5, 0.5, 0.5], text: ['0.50', '0.5', '5e-1'] });
    const written = writePlyWeights(before, [0.5, 0, 0.75]);
    const want = ply(format, { type: 'float', values: [0.5, 0, 0.75], text: ['0.50', '0', '0.75'] });
    expect(Buffer.from(written).equals(Buffer.from(want))).toBe(true);
    expect([...readPlyWeights(parsePly(written))]).toEqual([0.5, 0, 0.75]);
  });

  it.each(FORMATS)('%s: an unsigned integer property keeps its type, normalised (uchar 255 is 1), to the nearest step', (format) => {
    const weights = [0, 0.5, 0.7];
    const written = writePlyWeights(ply(format, { type: 'uchar', values: [1, 2, 3] }), weights);
    const steps = weights.map((w) => Math.round(w * 255));
    expect(Buffer.from(written).equals(Buffer.from(ply(format, { type: 'uchar', values: steps })))).toBe(true);
    const back = readPlyWeights(parsePly(written));
    back.forEach((w, v) => expect(Math.abs(w - weights[v])).toBeLessThanOrEqual(0.5 / 255));
  });

  it('refuses what cannot hold weights, and bad weights, naming the vertex or property', () => {
    expect(() => writePlyWeights(ply('ascii', { type: 'short', values: [0, 0, 0] }), [0, 0, 0])).toThrow(/"weight" is int16: weights are float or unsigned integer/);
    expect(() => writePlyWeights(ply('ascii'), [0, 0, 0], 'uv')).toThrow(/"uv" is a list/);
    expect(() => writePlyWeights(ply('ascii'), [0, 0, 0], 'x')).toThrow(/"x" is a coordinate/);
    expect(() => writePlyWeights(ply('ascii'), [0, 0, 0], 'a b')).toThrow(/without spaces/);
    expect(() => writePlyWeights(ply('ascii'), [0, 0])).toThrow(/2 weights for the mesh's 3 vertices/);
    expect(() => writePlyWeights(ply('ascii'), [0, Number.NaN, 1])).toThrow(/weight of vertex 2 is NaN/);
    expect(() => writePlyWeights(ply('ascii'), [0, 1.5, 1])).toThrow(/weight of vertex 2 is 1\.5/);
  });
});

/** Two meshes (two vertex runs), one with NORMAL and indices; `weight`: an existing _WEIGHT on the first. */
function gltf(weight?: Float32Array | Uint8Array): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const a = doc.createAccessor('a').setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])).setBuffer(buffer);
  const n = doc.createAccessor('n').setType('VEC3').setArray(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1])).setBuffer(buffer);
  const i = doc.createAccessor('i').setType('SCALAR').setArray(new Uint16Array([0, 1, 2])).setBuffer(buffer);
  const first = doc.createPrimitive().setAttribute('POSITION', a).setAttribute('NORMAL', n).setIndices(i);
  if (weight) first.setAttribute('_WEIGHT', doc.createAccessor('w').setType('SCALAR').setArray(weight).setNormalized(weight instanceof Uint8Array).setBuffer(buffer));
  const b = doc.createAccessor('b').setType('VEC3').setArray(new Float32Array([5, 5, 5, 6, 5, 5])).setBuffer(buffer);
  const second = doc.createPrimitive().setAttribute('POSITION', b);
  doc.createScene().addChild(doc.createNode('one').setMesh(doc.createMesh('m1').addPrimitive(first)))
    .addChild(doc.createNode('two').setMesh(doc.createMesh('m2').addPrimitive(second)));
  return doc;
}

async function glb(doc: Document): Promise<Uint8Array> {
  return new WebIO().writeBinary(doc);
}

/** Every accessor but _WEIGHT, by name, as plain arrays. */
function otherAccessors(doc: Document): Record<string, number[]> {
  const weights = new Set(doc.getRoot().listMeshes().flatMap((m) => m.listPrimitives().map((p) => p.getAttribute('_WEIGHT'))));
  return Object.fromEntries(doc.getRoot().listAccessors().filter((a) => !weights.has(a)).map((a) => [a.getName(), [...a.getArray()!]]));
}

describe('glTF weights as _WEIGHT', () => {
  it('adds a float _WEIGHT per vertex run through GLB bytes; read back exactly as float32; every other accessor and the nodes unchanged', async () => {
    const weights = [0, 0.1, 1, 0.5, 1 / 3];
    const before = await new WebIO().readBinary(await glb(gltf()));
    const out = await withWeights('glb', await glb(gltf()), weights);
    expect(out.sidecar).toBeNull();
    expect((await validateGlb(out.bytes)).numErrors).toBe(0); // a custom SCALAR float attribute is valid glTF
    const after = await new WebIO().readBinary(out.bytes);
    expect([...gltfMeshDocument(after).vertexScalar('_WEIGHT')]).toEqual(weights.map(Math.fround));
    expect(otherAccessors(after)).toEqual(otherAccessors(before));
    expect(after.getRoot().listAccessors()).toHaveLength(before.getRoot().listAccessors().length + 2);
    expect(after.getRoot().listNodes().map((node) => [node.getName(), node.getMesh()?.getName()])).toEqual([['one', 'm1'], ['two', 'm2']]);
    // the JSON: everything but the accessor list (its order), its buffer views and the new attribute is as it was
    const json = (bytes: Uint8Array): Record<string, unknown> => {
      const { accessors, bufferViews, buffers, ...rest } = parseGltfContainer(bytes).json as Record<string, unknown>;
      void bufferViews; void buffers;
      const named = (index: unknown): unknown => (accessors as Array<{ name?: string }>)[index as number].name;
      for (const mesh of rest.meshes as Array<{ primitives: Array<{ attributes: Record<string, unknown>; indices?: unknown }> }>) {
        for (const p of mesh.primitives) {
          delete p.attributes._WEIGHT;
          for (const key of Object.keys(p.attributes)) p.attributes[key] = named(p.attributes[key]);
          if (p.indices !== undefined) p.indices = named(p.indices);
        }
      }
      return rest;
    };
    expect(json(out.bytes)).toEqual(json(await glb(gltf())));
    const primitive = after.getRoot().listMeshes()[0].listPrimitives()[0];
    expect(primitive.listSemantics().sort()).toEqual(['NORMAL', 'POSITION', '_WEIGHT']);
    expect([...primitive.getIndices()!.getArray()!]).toEqual([0, 1, 2]);
  });

  it('replaces an existing _WEIGHT in place, keeping a normalised unsigned byte type (nearest step)', async () => {
    for (const existing of [new Float32Array([1, 1, 1]), new Uint8Array([9, 9, 9])]) {
      const doc = gltf(existing);
      const count = doc.getRoot().listAccessors().length;
      const mesh = gltfMeshDocument(doc);
      setGltfWeights(mesh, [0.2, 0.5, 1, 0, 0.25]);
      const w = doc.getRoot().listMeshes()[0].listPrimitives()[0].getAttribute('_WEIGHT')!;
      expect(w.getName()).toBe('w');
      expect(w.getArray()!.constructor).toBe(existing.constructor);
      expect(doc.getRoot().listAccessors()).toHaveLength(count + 1); // the second mesh's new one
      const back = gltfMeshDocument(doc).vertexScalar('_WEIGHT');
      const step = existing instanceof Uint8Array ? 0.5 / 255 : 0;
      [0.2, 0.5, 1, 0, 0.25].forEach((want, v) => expect(Math.abs(back[v] - Math.fround(want))).toBeLessThanOrEqual(step));
    }
  });

  it('an accessor shared with another run is not written through: each run gets its own', () => {
    const doc = gltf(new Float32Array([1, 1, 1]));
    const [first, second] = doc.getRoot().listMeshes().map((m) => m.listPrimitives()[0]);
    second.setAttribute('POSITION', first.getAttribute('POSITION')!.clone());
    second.setAttribute('_WEIGHT', first.getAttribute('_WEIGHT'));
    setGltfWeights(gltfMeshDocument(doc), [0, 0, 0, 1, 1, 1]);
    expect([...gltfMeshDocument(doc).vertexScalar('_WEIGHT')]).toEqual([0, 0, 0, 1, 1, 1]);
    expect(first.getAttribute('_WEIGHT')).not.toBe(second.getAttribute('_WEIGHT'));
  });

  it('refuses a name without the underscore glTF asks of custom attributes, and a wrong count', () => {
    expect(() => setGltfWeights(gltfMeshDocument(gltf()), [0, 0, 0, 0, 0], 'WEIGHT')).toThrow(/starts with "_"/);
    expect(() => setGltfWeights(gltfMeshDocument(gltf()), [0, 0, 0])).toThrow(/3 weights for the mesh's 5 vertices/);
  });
});

describe('OBJ weights as a sidecar', () => {
  it('gives the sidecar (read back exactly, one per v line) and the OBJ bytes themselves', async () => {
    const obj = new TextEncoder().encode('# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    const weights = new Float32Array([0.1, 0, 1]);
    const out = await withWeights('obj', obj, weights);
    expect(out.bytes).toBe(obj);
    expect([...parseWeightsText(out.sidecar!, parseObj(obj).positions.length / 3)]).toEqual([...weights]);
    await expect(withWeights('obj', obj, [0, 1])).rejects.toThrow(/2 weights for the mesh's 3 vertices/);
    await expect(withWeights('obj', obj, weights, 'weight')).rejects.toThrow(/sidecar/);
  });
});

describe('deformMeshBytes with weights', () => {
  it('a weight-0 vertex keeps its bytes, a weight-1 vertex moves as without weights', async () => {
    const obj = new TextEncoder().encode('v 0.25 0.25 0.25\nv 0.75 0.5 0.5\n');
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2], basis: 'bernstein' });
    lattice.setPoint(lattice.count - 1, [1.5, 1.5, 1.5]);
    const plain = new TextDecoder().decode((await deformMeshBytes(lattice, 'obj', obj)).bytes).split('\n');
    const weighted = new TextDecoder().decode((await deformMeshBytes(lattice, 'obj', obj, 'obj', { weights: [0, 1] })).bytes).split('\n');
    expect(weighted[0]).toBe('v 0.25 0.25 0.25');
    expect(plain[0]).not.toBe(weighted[0]);
    expect(weighted[1]).toBe(plain[1]);
  });
});
