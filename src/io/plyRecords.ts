// Where each vertex record of a PLY body ends and where one of its properties is: what a writer
// needs to add a property to every vertex (insert after the record) or to replace one (its bytes or
// its token). Run on a file parsePly has read, so the body is known to hold every element.
import type { PlyElement, PlyHeader } from './plyHeader.js';
import { PLY_TYPE_SIZE, readPlyScalar } from './plyTypes.js';
import { TokenScanner } from './tokenScanner.js';

export interface PlyVertexRecords {
  /** Per vertex: the byte just after its record (binary), or after its last token (ascii). */
  readonly recordEnds: Float64Array;
  /** Per vertex, with a property asked for: where its value starts (binary: its offset)... */
  readonly valueStarts: Float64Array | null;
  /** ...and ends (ascii: the token's end; binary: start + the type's size). */
  readonly valueEnds: Float64Array | null;
}

/** Records of element `vertexElement`; `property` (an index into its properties, or -1): the one to locate. */
export function plyVertexRecords(bytes: Uint8Array, header: PlyHeader, vertexElement: number, property: number): PlyVertexRecords {
  const count = header.elements[vertexElement].count;
  const out = {
    recordEnds: new Float64Array(count),
    valueStarts: property >= 0 ? new Float64Array(count) : null,
    valueEnds: property >= 0 ? new Float64Array(count) : null,
  };
  if (header.format === 'ascii') asciiRecords(bytes, header, vertexElement, property, out);
  else binaryRecords(bytes, header, vertexElement, property, out);
  return out;
}

function asciiRecords(bytes: Uint8Array, header: PlyHeader, vertexElement: number, property: number, out: PlyVertexRecords): void {
  const s = new TokenScanner(bytes, { start: header.bodyStart, line: header.lineCount + 1 });
  for (let e = 0; e <= vertexElement; e++) {
    const element = header.elements[e], isVertex = e === vertexElement;
    for (let r = 0; r < element.count; r++) {
      element.properties.forEach((p, k) => {
        s.next();
        if (p.countType) {
          const items = s.count();
          for (let i = 0; i < items; i++) s.next();
        } else if (isVertex && k === property) {
          out.valueStarts![r] = s.start;
          out.valueEnds![r] = s.end;
        }
      });
      if (isVertex) out.recordEnds[r] = s.end;
    }
  }
}

function binaryRecords(bytes: Uint8Array, header: PlyHeader, vertexElement: number, property: number, out: PlyVertexRecords): void {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const little = header.format === 'binary_little_endian';
  let offset = header.bodyStart;
  for (let e = 0; e <= vertexElement; e++) {
    const element = header.elements[e], isVertex = e === vertexElement;
    const size = fixedSize(element);
    if (size !== null && !isVertex) { offset += element.count * size; continue; }
    for (let r = 0; r < element.count; r++) {
      element.properties.forEach((p, k) => {
        if (p.countType) {
          offset += PLY_TYPE_SIZE[p.countType] + readPlyScalar(view, offset, p.countType, little) * PLY_TYPE_SIZE[p.type];
          return;
        }
        if (isVertex && k === property) {
          out.valueStarts![r] = offset;
          out.valueEnds![r] = offset + PLY_TYPE_SIZE[p.type];
        }
        offset += PLY_TYPE_SIZE[p.type];
      });
      if (isVertex) out.recordEnds[r] = offset;
    }
  }
}

function fixedSize(element: PlyElement): number | null {
  let size = 0;
  for (const p of element.properties) {
    if (p.countType) return null;
    size += PLY_TYPE_SIZE[p.type];
  }
  return size;
}
