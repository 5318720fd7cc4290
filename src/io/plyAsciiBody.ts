// Walks an ASCII PLY body token by token, recording the span of every vertex coordinate.
import { MeshFormatError } from './formatError.js';
import type { PlyHeader } from './plyHeader.js';
import { coordinateProblem } from './numberText.js';
import { TokenScanner } from './tokenScanner.js';
import { plySlotName, type PlyVertexLayout } from './plyVertexLayout.js';

export interface PlyAsciiCoordinates {
  positions: Float64Array;
  normals: Float64Array | null;
  /** Coordinate token spans in text order... */
  starts: Uint32Array;
  ends: Uint32Array;
  /** ...and which value each is: 0..3n-1 index positions, 3n.. index normals (minus 3n). */
  valueIndex: Uint32Array;
}

/** `source`: the whole file's bytes (or their latin1 string); spans index it. */
export function readPlyAsciiBody(source: Uint8Array | string, header: PlyHeader, layout: PlyVertexLayout): PlyAsciiCoordinates {
  const s = new TokenScanner(source, { start: header.bodyStart, line: header.lineCount + 1 });
  const n = layout.count;
  const positions = new Float64Array(3 * n);
  const normals = layout.hasNormals ? new Float64Array(3 * n) : null;
  const spanCount = layout.hasNormals ? 6 * n : 3 * n;
  const starts = new Uint32Array(spanCount), ends = new Uint32Array(spanCount), valueIndex = new Uint32Array(spanCount);
  let span = 0;

  header.elements.forEach((element, e) => {
    const isVertex = e === layout.element;
    const properties = element.properties;
    const endsInside = (r: number): MeshFormatError => new MeshFormatError(`line ${s.line}: PLY ends inside element ${element.name} ${r + 1} of ${element.count}`);
    for (let r = 0; r < element.count; r++) {
      for (let p = 0; p < properties.length; p++) {
        if (!s.next()) throw endsInside(r);
        if (properties[p].countType) {
          const items = s.count();
          if (!Number.isInteger(items) || items < 0) {
            throw new MeshFormatError(`line ${s.line}: element ${element.name} ${r + 1}: list length "${s.token()}" is not a count`);
          }
          for (let k = 0; k < items; k++) if (!s.next()) throw endsInside(r);
          continue;
        }
        const slot = isVertex ? layout.slotOfProperty[p] : -1;
        if (slot < 0) continue;
        const value = s.decimal();
        if (!Number.isFinite(value)) throw new MeshFormatError(`line ${s.line}: vertex ${r + 1} has a ${coordinateProblem(s.token(), value)} (${plySlotName(slot)})`);
        const i = 3 * r + (slot % 3);
        if (slot < 3) positions[i] = value;
        else normals![i] = value;
        starts[span] = s.start;
        ends[span] = s.end;
        valueIndex[span++] = slot < 3 ? i : 3 * n + i;
      }
    }
  });
  return { positions, normals, starts, ends, valueIndex };
}
