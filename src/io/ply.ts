// PLY (ascii, binary_little_endian, binary_big_endian): x y z (and nx ny nz) are rewritten in
// place in their own property type; header, other properties and other elements are kept.
import { patchNumberSpanBytes } from './bytePatch.js';
import { writeFloat32 } from './float32Bytes.js';
import { Float64Writer } from './float64Bytes.js';
import { MeshFormatError } from './formatError.js';
import type { EncodableMeshDocument } from './meshDocument.js';
import { readPlyAsciiBody } from './plyAsciiBody.js';
import { readPlyBinaryBody } from './plyBinaryBody.js';
import { parsePlyHeader, type PlyHeader } from './plyHeader.js';
import { formatPlyScalar, writePlyScalar } from './plyTypes.js';
import { plyVertexLayout, type PlyVertexLayout } from './plyVertexLayout.js';

/** Where the coordinates live in the file: byte offsets (binary) or text spans (ascii). */
type Storage =
  | { kind: 'binary'; positionOffsets: Float64Array; normalOffsets: Float64Array | null }
  | { kind: 'ascii'; starts: Uint32Array; ends: Uint32Array; valueIndex: Uint32Array };

export class PlyDocument implements EncodableMeshDocument {
  readonly positions: Float64Array;
  readonly normals: Float64Array | null;
  readonly normalRefs = null;

  /** @internal use parsePly */
  constructor(
    private readonly bytes: Uint8Array,
    readonly header: PlyHeader,
    private readonly layout: PlyVertexLayout,
    private readonly restPositions: Float64Array,
    private readonly restNormals: Float64Array | null,
    private readonly storage: Storage,
  ) {
    this.positions = restPositions.slice();
    this.normals = restNormals ? restNormals.slice() : null;
  }

  /** Vertex property `name` as numbers, one per vertex (read as the coordinates are, in its own type). */
  vertexScalar(name: string): Float64Array {
    const vertex = this.header.elements[this.layout.element];
    const property = vertex.properties.findIndex((p) => p.name === name);
    if (property < 0) throw new MeshFormatError(`PLY vertex element has no property "${name}" (it has ${vertex.properties.map((p) => p.name).join(', ')})`);
    if (vertex.properties[property].countType) throw new MeshFormatError(`PLY vertex property "${name}" is a list, expected a number`);
    // the body readers with the property in slot x: its values land in positions[3v]
    const slotOfProperty = new Int8Array(vertex.properties.length).fill(-1);
    slotOfProperty[property] = 0;
    const type = vertex.properties[property].type;
    const layout: PlyVertexLayout = { element: this.layout.element, count: this.layout.count, slotOfProperty, slotType: [type, type, type], hasNormals: false };
    let values: Float64Array;
    try {
      values = this.header.format === 'ascii' ? readPlyAsciiBody(this.bytes, this.header, layout).positions : readPlyBinaryBody(this.bytes, this.header, layout).positions;
    } catch (error) {
      if (error instanceof MeshFormatError) throw new MeshFormatError(error.message.replace(/non-finite x |\(x\)/, (m) => (m === '(x)' ? `(${name})` : `non-finite ${name} `)));
      throw error;
    }
    const out = new Float64Array(this.layout.count);
    for (let v = 0; v < out.length; v++) out[v] = values[3 * v];
    return out;
  }

  encode(): Uint8Array {
    return this.storage.kind === 'binary' ? this.encodeBinary(this.storage) : this.encodeAscii(this.storage);
  }

  private encodeBinary(storage: Extract<Storage, { kind: 'binary' }>): Uint8Array {
    const out = this.bytes.slice();
    const view = new DataView(out.buffer, out.byteOffset, out.byteLength);
    const little = this.header.format === 'binary_little_endian';
    const write = (values: Float64Array, rest: Float64Array, offsets: Float64Array, firstSlot: number): void => {
      for (let i = 0; i < values.length; i++) {
        if (Object.is(values[i], rest[i])) continue; // unchanged bytes stay exactly as they were
        writePlyScalar(view, offsets[i], this.layout.slotType[firstSlot + (i % 3)], little, values[i]);
      }
    };
    write(this.positions, this.restPositions, storage.positionOffsets, 0);
    if (this.normals && this.restNormals && storage.normalOffsets) write(this.normals, this.restNormals, storage.normalOffsets, 3);
    return out;
  }

  private encodeAscii(storage: Extract<Storage, { kind: 'ascii' }>): Uint8Array {
    const n3 = this.positions.length;
    // Spans are in text order; gather the values they show into the same order.
    const count = storage.valueIndex.length;
    const values = new Float64Array(count), rest = new Float64Array(count);
    for (let k = 0; k < count; k++) {
      const c = storage.valueIndex[k];
      values[k] = c < n3 ? this.positions[c] : this.normals![c - n3];
      rest[k] = c < n3 ? this.restPositions[c] : this.restNormals![c - n3];
    }
    // on the bytes, not a string: an ASCII PLY may be larger than a JavaScript string can be
    const slotOf = (k: number): number => {
      const c = storage.valueIndex[k];
      return c < n3 ? c % 3 : 3 + (c % 3);
    };
    const writer = new Float64Writer();
    return patchNumberSpanBytes(this.bytes, [{
      starts: storage.starts, ends: storage.ends, values, rest,
      format: (value, k) => formatPlyScalar(value, this.layout.slotType[slotOf(k)]),
      // floats without a string per number; integer properties through their text
      write: (value, k, out, at) => {
        const type = this.layout.slotType[slotOf(k)];
        if (type === 'float32') return writeFloat32(value, out, at);
        if (type === 'float64') return writer.write(value, out, at);
        const text = formatPlyScalar(value, type);
        for (let c = 0; c < text.length; c++) out[at + c] = text.charCodeAt(c);
        return at + text.length;
      },
    }]);
  }
}

export function parsePly(bytes: Uint8Array): PlyDocument {
  const header = parsePlyHeader(bytes);
  const layout = plyVertexLayout(header);
  if (header.format === 'ascii') {
    const body = readPlyAsciiBody(bytes, header, layout);
    return new PlyDocument(bytes, header, layout, body.positions, body.normals,
      { kind: 'ascii', starts: body.starts, ends: body.ends, valueIndex: body.valueIndex });
  }
  const body = readPlyBinaryBody(bytes, header, layout);
  return new PlyDocument(bytes, header, layout, body.positions, body.normals,
    { kind: 'binary', positionOffsets: body.positionOffsets, normalOffsets: body.normalOffsets });
}

export function readPlyPositions(bytes: Uint8Array): Float64Array {
  return parsePly(bytes).positions;
}
