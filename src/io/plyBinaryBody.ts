// Walks a binary PLY body, finding the byte offset of every vertex coordinate and checking that
// every element fits in the file.
import { MeshFormatError } from './formatError.js';
import type { PlyHeader } from './plyHeader.js';
import { PLY_TYPE_SIZE, readPlyScalar } from './plyTypes.js';
import { plySlotName, type PlyVertexLayout } from './plyVertexLayout.js';

export interface PlyBinaryCoordinates {
  positions: Float64Array;
  normals: Float64Array | null;
  /** Byte offset of each value of positions / normals. */
  positionOffsets: Float64Array;
  normalOffsets: Float64Array | null;
}

export function readPlyBinaryBody(bytes: Uint8Array, header: PlyHeader, layout: PlyVertexLayout): PlyBinaryCoordinates {
  const little = header.format === 'binary_little_endian';
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const n = layout.count;
  const positions = new Float64Array(3 * n), positionOffsets = new Float64Array(3 * n);
  const normals = layout.hasNormals ? new Float64Array(3 * n) : null;
  const normalOffsets = layout.hasNormals ? new Float64Array(3 * n) : null;

  let offset = header.bodyStart;
  header.elements.forEach((element, e) => {
    const isVertex = e === layout.element;
    const ends = (record: number): MeshFormatError => new MeshFormatError(
      `byte ${offset}: binary PLY ends inside element ${element.name} ${record + 1} of ${element.count}`);
    for (let r = 0; r < element.count; r++) {
      for (let p = 0; p < element.properties.length; p++) {
        const property = element.properties[p];
        if (property.countType) {
          const countSize = PLY_TYPE_SIZE[property.countType];
          if (offset + countSize > bytes.length) throw ends(r);
          const items = readPlyScalar(view, offset, property.countType, little);
          offset += countSize + items * PLY_TYPE_SIZE[property.type];
          if (offset > bytes.length) throw ends(r);
          continue;
        }
        const size = PLY_TYPE_SIZE[property.type];
        if (offset + size > bytes.length) throw ends(r);
        const slot = isVertex ? layout.slotOfProperty[p] : -1;
        if (slot >= 0) {
          const value = readPlyScalar(view, offset, property.type, little);
          if (!Number.isFinite(value)) {
            throw new MeshFormatError(`byte ${offset}: vertex ${r + 1} has a non-finite ${plySlotName(slot)} ${value}`);
          }
          const i = 3 * r + (slot % 3);
          if (slot < 3) { positions[i] = value; positionOffsets[i] = offset; }
          else { normals![i] = value; normalOffsets![i] = offset; }
        }
        offset += size;
      }
    }
  });
  // Bytes after the last element are kept as they are.
  return { positions, normals, positionOffsets, normalOffsets };
}
