// Where weights come from: a PLY vertex property, a glTF vertex attribute (_WEIGHT), an OBJ sidecar.
import { Document } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { gltfMeshDocument } from '../../src/io/gltf.js';
import { parsePly } from '../../src/io/ply.js';
import { parseWeightsText, stringifyWeightsText } from '../../src/io/weightsText.js';

const ASCII = ['ply', 'format ascii 1.0', 'element vertex 3', 'property float x', 'property float y', 'property float z',
  'property float weight', 'property uchar red', 'element face 1', 'property list uchar int vertex_indices', 'end_header',
  '0 0 0 0.25 9', '1 0 0 1 9', '0 1 0 0 9', '3 0 1 2', ''].join('\n');

function binaryPly(little: boolean): Uint8Array {
  const head = new TextEncoder().encode(['ply', `format binary_${little ? 'little' : 'big'}_endian 1.0`, 'element vertex 2',
    'property double x', 'property double y', 'property double z', 'property float mask', 'end_header', ''].join('\n'));
  const body = new DataView(new ArrayBuffer(2 * 28));
  [[0, 0, 0, 0.5], [1, 2, 3, 0.75]].forEach((v, i) => {
    for (let c = 0; c < 3; c++) body.setFloat64(28 * i + 8 * c, v[c], little);
    body.setFloat32(28 * i + 24, v[3], little);
  });
  const out = new Uint8Array(head.length + body.byteLength);
  out.set(head); out.set(new Uint8Array(body.buffer), head.length);
  return out;
}

function gltfWith(weights: Float32Array | Uint8Array | Uint16Array | undefined, normalized = true): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])).setBuffer(buffer);
  const prim = doc.createPrimitive().setAttribute('POSITION', position);
  if (weights) prim.setAttribute('_WEIGHT', doc.createAccessor().setType('SCALAR').setArray(weights).setNormalized(normalized && !(weights instanceof Float32Array)).setBuffer(buffer));
  const mesh = doc.createMesh('m').addPrimitive(prim);
  doc.createScene().addChild(doc.createNode('n').setMesh(mesh));
  return doc;
}

describe('per-vertex weights in files', () => {
  it('PLY: a vertex property by name, ascii and binary (either byte order)', () => {
    expect([...parsePly(new TextEncoder().encode(ASCII)).vertexScalar('weight')]).toEqual([0.25, 1, 0]);
    expect([...parsePly(new TextEncoder().encode(ASCII)).vertexScalar('red')]).toEqual([9, 9, 9]);
    for (const little of [true, false]) expect([...parsePly(binaryPly(little)).vertexScalar('mask')]).toEqual([0.5, 0.75]);
    expect(() => parsePly(binaryPly(true)).vertexScalar('weight')).toThrow(/PLY vertex element has no property "weight" \(it has x, y, z, mask\)/);
  });

  it('glTF: _WEIGHT as float, normalized unsigned byte and short; refuses missing or non-normalized integers', () => {
    expect([...gltfMeshDocument(gltfWith(new Float32Array([0, 0.5, 1]))).vertexScalar('_WEIGHT')]).toEqual([0, 0.5, 1]);
    expect([...gltfMeshDocument(gltfWith(new Uint8Array([0, 51, 255]))).vertexScalar('_WEIGHT')]).toEqual([0, 0.2, 1]);
    expect([...gltfMeshDocument(gltfWith(new Uint16Array([0, 65535, 0]))).vertexScalar('_WEIGHT')]).toEqual([0, 1, 0]);
    expect(() => gltfMeshDocument(gltfWith(undefined)).vertexScalar('_WEIGHT')).toThrow(/mesh "m" primitive 0: no "_WEIGHT" vertex attribute/);
    expect(() => gltfMeshDocument(gltfWith(new Uint8Array([0, 1, 2]), false)).vertexScalar('_WEIGHT')).toThrow(/must be float or normalized/);
  });

  it('the sidecar round-trips exactly (one shortest number a line)', () => {
    const w = Float64Array.of(0, 1, 0.1, 1 / 3, 5e-324, 0.999999);
    expect([...parseWeightsText(stringifyWeightsText(w), w.length)]).toEqual([...w]);
    expect([...parseWeightsText('0.5\r\n\r\n# c\n 1 \n', 2)]).toEqual([0.5, 1]);
  });
});
