// Per-vertex weights into a PLY (ascii or binary, either byte order) as a vertex property:
// - an existing scalar property of that name keeps its type and place; its values are replaced
//   (float32/float64 as they are, unsigned integers normalised: uchar 255 is weight 1), and a value
//   that is already what it would be written as keeps its bytes (ascii: its spelling);
// - otherwise `property float NAME` is added after the vertex element's last property, and each
//   vertex record gets its float32 value appended (ascii: " value" after its last token).
// Every other byte of the file stays as it was. readPlyWeights reads them back the same way.
import { bytesToLatin1, latin1ToBytes } from './latin1.js';
import { patchNumberSpanBytes } from './bytePatch.js';
import { parseDecimalBytes } from './decimalBytes.js';
import { MeshFormatError } from './formatError.js';
import { formatFloat32 } from './numberText.js';
import { parsePly, type PlyDocument } from './ply.js';
import type { PlyHeader, PlyProperty } from './plyHeader.js';
import { plyVertexRecords } from './plyRecords.js';
import { formatPlyScalar, readPlyScalar, writePlyScalar } from './plyTypes.js';
import { checkWeights, quantiseWeight, UNSIGNED_MAX } from './weightValues.js';

/** The property weights go to when no name is given. */
export const PLY_WEIGHT_PROPERTY = 'weight';

/** " " and the longest text formatFloat32 / formatFloat64 give (24, "-2.2250738585072014e-308"); weights need at most 17. */
const LONGEST_WEIGHT_TEXT = 25;

const COORDINATES = new Set(['x', 'y', 'z', 'nx', 'ny', 'nz']);

/** The PLY `bytes` with `weights` (one per vertex, in [0, 1]) in vertex property `name`. */
export function writePlyWeights(bytes: Uint8Array, weights: ArrayLike<number>, name = PLY_WEIGHT_PROPERTY): Uint8Array {
  if (!/^[\x21-\x7e]+$/.test(name)) throw new MeshFormatError(`PLY property name ${JSON.stringify(name)}: expected printable ASCII without spaces`);
  if (COORDINATES.has(name)) throw new MeshFormatError(`PLY property "${name}" is a coordinate; weights go in a property of their own`);
  const { header } = parsePly(bytes);
  const e = header.elements.findIndex((element) => element.name === 'vertex');
  const vertex = header.elements[e];
  checkWeights(weights, vertex.count);
  const p = vertex.properties.findIndex((property) => property.name === name);
  if (p < 0) return addProperty(bytes, header, e, weights, name);
  const property = vertex.properties[p];
  weightType(property);
  const records = plyVertexRecords(bytes, header, e, p);
  const stored = (w: number): number => storedWeight(w, property);
  if (header.format !== 'ascii') {
    const out = bytes.slice();
    const view = new DataView(out.buffer, out.byteOffset, out.byteLength);
    const little = header.format === 'binary_little_endian';
    for (let v = 0; v < vertex.count; v++) {
      const at = records.valueStarts![v], value = stored(weights[v]);
      if (!Object.is(readPlyScalar(view, at, property.type, little), value)) writePlyScalar(view, at, property.type, little, value);
    }
    return out;
  }
  const values = new Float64Array(vertex.count), rest = new Float64Array(vertex.count);
  for (let v = 0; v < vertex.count; v++) {
    values[v] = stored(weights[v]);
    rest[v] = property.type === 'float32' ? Math.fround(parseDecimalBytes(bytes, records.valueStarts![v], records.valueEnds![v]))
      : parseDecimalBytes(bytes, records.valueStarts![v], records.valueEnds![v]);
  }
  return patchNumberSpanBytes(bytes, [{
    starts: records.valueStarts!, ends: records.valueEnds!, values, rest, format: (value) => formatPlyScalar(value, property.type),
  }]);
}

/**
 * Vertex property `name` as weights: float properties as they are, unsigned integers normalised
 * (the inverse of writePlyWeights), signed integers refused.
 */
export function readPlyWeights(document: PlyDocument, name = PLY_WEIGHT_PROPERTY): Float64Array {
  const values = document.vertexScalar(name);
  const vertex = document.header.elements.find((element) => element.name === 'vertex')!;
  const max = weightType(vertex.properties.find((property) => property.name === name)!);
  if (max !== null) for (let v = 0; v < values.length; v++) values[v] /= max;
  return values;
}

/** null for float types, the largest value for unsigned ones; throws for signed integers and lists. */
function weightType(property: PlyProperty): number | null {
  if (property.countType) throw new MeshFormatError(`PLY vertex property "${property.name}" is a list, expected a number`);
  if (property.type === 'float32' || property.type === 'float64') return null;
  const max = UNSIGNED_MAX[property.type];
  if (max === undefined) throw new MeshFormatError(`PLY vertex property "${property.name}" is ${property.type}: weights are float or unsigned integer (normalised)`);
  return max;
}

function storedWeight(w: number, property: PlyProperty): number {
  const max = weightType(property);
  if (max !== null) return quantiseWeight(w, max);
  return property.type === 'float32' ? Math.fround(w) : w;
}

/** `property float NAME` after the vertex element's last property; each record's value after it. */
function addProperty(bytes: Uint8Array, header: PlyHeader, e: number, weights: ArrayLike<number>, name: string): Uint8Array {
  const head = latin1ToBytes(headerWithProperty(bytesToLatin1(bytes.subarray(0, header.bodyStart)), e, name));
  const { recordEnds } = plyVertexRecords(bytes, header, e, -1);
  const count = recordEnds.length;
  const ascii = header.format === 'ascii';
  // ascii: room for the longest float32 text of a weight, no string kept per vertex
  const out = new Uint8Array(head.length + bytes.length - header.bodyStart + (ascii ? LONGEST_WEIGHT_TEXT : 4) * count);
  out.set(head);
  const view = new DataView(out.buffer);
  const little = header.format === 'binary_little_endian';
  let from = header.bodyStart, at = head.length;
  for (let v = 0; v < count; v++) {
    const end = recordEnds[v];
    out.set(bytes.subarray(from, end), at);
    at += end - from;
    from = end;
    if (ascii) {
      const text = ` ${formatFloat32(weights[v])}`;
      for (let c = 0; c < text.length; c++) out[at + c] = text.charCodeAt(c);
      at += text.length;
    } else {
      view.setFloat32(at, weights[v], little);
      at += 4;
    }
  }
  out.set(bytes.subarray(from), at);
  return out.subarray(0, at + bytes.length - from);
}

/** The header text with `property float NAME` after element `e`'s last property line (that line's line ending). */
function headerWithProperty(text: string, e: number, name: string): string {
  const lines = text.match(/[^\n]*\n?/g)!.filter((line) => line !== '');
  let element = -1, insertAt = -1;
  lines.forEach((line, l) => {
    const word = line.trim().split(/\s+/)[0];
    if (word === 'element') element++;
    else if (word === 'property' && element === e) insertAt = l + 1;
  });
  const ending = /\r\n$/.test(lines[insertAt - 1]) ? '\r\n' : '\n';
  lines.splice(insertAt, 0, `property float ${name}${ending}`);
  return lines.join('');
}
