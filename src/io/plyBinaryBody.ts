// Walks a binary PLY body, finding the byte offset of every vertex coordinate and checking that
// every element fits in the file. An element of fixed-size records (no list property) that fits
// whole is stepped over in one move, or, for the vertices, read slot by slot at fixed offsets in
// each record; anything else (lists, a file that ends early) goes property by property, which
// also finds the exact record and byte a truncated file ends in.
import { MeshFormatError } from './formatError.js';
import type { PlyElement, PlyHeader } from './plyHeader.js';
import { PLY_TYPE_SIZE, readPlyScalar, type PlyScalarType } from './plyTypes.js';
import { plySlotName, type PlyVertexLayout } from './plyVertexLayout.js';

export interface PlyBinaryCoordinates {
  positions: Float64Array;
  normals: Float64Array | null;
  /** Byte offset of each value of positions / normals. */
  positionOffsets: Float64Array;
  normalOffsets: Float64Array | null;
}

interface Body {
  readonly bytes: Uint8Array;
  readonly view: DataView;
  readonly little: boolean;
  readonly layout: PlyVertexLayout;
  readonly out: PlyBinaryCoordinates;
}

export function readPlyBinaryBody(bytes: Uint8Array, header: PlyHeader, layout: PlyVertexLayout): PlyBinaryCoordinates {
  const n = layout.count;
  const out: PlyBinaryCoordinates = {
    positions: new Float64Array(3 * n),
    normals: layout.hasNormals ? new Float64Array(3 * n) : null,
    positionOffsets: new Float64Array(3 * n),
    normalOffsets: layout.hasNormals ? new Float64Array(3 * n) : null,
  };
  const body: Body = {
    bytes, view: new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength), little: header.format === 'binary_little_endian', layout, out,
  };
  let offset = header.bodyStart;
  header.elements.forEach((element, e) => {
    const isVertex = e === layout.element;
    const size = recordSize(element);
    if (size !== null && offset + element.count * size <= bytes.length) {
      // a non-finite coordinate: the walk names the first one in file order
      if (isVertex && !readFixedVertices(body, element, offset, size)) walkElement(body, element, true, offset);
      offset += element.count * size;
    } else {
      offset = walkElement(body, element, isVertex, offset);
    }
  });
  // Bytes after the last element are kept as they are.
  return out;
}

/** Bytes per record of an element without list properties; null when a property is a list. */
function recordSize(element: PlyElement): number | null {
  let size = 0;
  for (const property of element.properties) {
    if (property.countType) return null;
    size += PLY_TYPE_SIZE[property.type];
  }
  return size;
}

/**
 * The vertex element's coordinates when its records have one size and all of them are in the file;
 * false when one is not finite.
 */
function readFixedVertices(body: Body, element: PlyElement, start: number, size: number): boolean {
  const { view, little, layout, out } = body;
  let at = 0, finite = true;
  for (let p = 0; p < element.properties.length; p++) {
    const type = element.properties[p].type, slot = layout.slotOfProperty[p];
    if (slot >= 0) {
      const values = slot < 3 ? out.positions : out.normals!, offsets = slot < 3 ? out.positionOffsets : out.normalOffsets!;
      finite = readColumn(view, type, little, start + at, size, element.count, values, offsets, slot % 3) && finite;
    }
    at += PLY_TYPE_SIZE[type];
  }
  return finite;
}

/**
 * One property of every record (`count` records of `size` bytes from `first`) into values[3r + axis]
 * and its byte offset into offsets[3r + axis]; false when a value is not finite. The float types get
 * their own loops (one DataView call per value, no per-value type switch).
 */
function readColumn(view: DataView, type: PlyScalarType, little: boolean, first: number, size: number, count: number,
  values: Float64Array, offsets: Float64Array, axis: number): boolean {
  let finite = true;
  if (type === 'float32') {
    for (let r = 0, o = first, i = axis; r < count; r++, o += size, i += 3) {
      const value = view.getFloat32(o, little);
      if (value - value !== 0) finite = false; // NaN or ±Infinity
      values[i] = value;
      offsets[i] = o;
    }
  } else if (type === 'float64') {
    for (let r = 0, o = first, i = axis; r < count; r++, o += size, i += 3) {
      const value = view.getFloat64(o, little);
      if (value - value !== 0) finite = false;
      values[i] = value;
      offsets[i] = o;
    }
  } else {
    for (let r = 0, o = first, i = axis; r < count; r++, o += size, i += 3) {
      values[i] = readPlyScalar(view, o, type, little); // integers: always finite
      offsets[i] = o;
    }
  }
  return finite;
}

function nonFinite(offset: number, record: number, slot: number, value: number): never {
  throw new MeshFormatError(`byte ${offset}: vertex ${record + 1} has a non-finite ${plySlotName(slot)} ${value}`);
}

/** Property by property through an element; returns the offset after it. */
function walkElement(body: Body, element: PlyElement, isVertex: boolean, start: number): number {
  const { bytes, view, little, layout, out } = body;
  let offset = start;
  const ends = (record: number): MeshFormatError => new MeshFormatError(
    `byte ${offset}: binary PLY ends inside element ${element.name} ${record + 1} of ${element.count}`);
  const properties = element.properties;
  for (let r = 0; r < element.count; r++) {
    for (let p = 0; p < properties.length; p++) {
      const property = properties[p];
      if (property.countType) {
        const countSize = PLY_TYPE_SIZE[property.countType];
        if (offset + countSize > bytes.length) throw ends(r);
        const items = property.countType === 'uint8' ? bytes[offset] : readPlyScalar(view, offset, property.countType, little);
        offset += countSize + items * PLY_TYPE_SIZE[property.type];
        if (offset > bytes.length) throw ends(r);
        continue;
      }
      const size = PLY_TYPE_SIZE[property.type];
      if (offset + size > bytes.length) throw ends(r);
      const slot = isVertex ? layout.slotOfProperty[p] : -1;
      if (slot >= 0) {
        const value = readPlyScalar(view, offset, property.type, little);
        if (!Number.isFinite(value)) nonFinite(offset, r, slot, value);
        const i = 3 * r + (slot % 3);
        if (slot < 3) { out.positions[i] = value; out.positionOffsets[i] = offset; }
        else { out.normals![i] = value; out.normalOffsets![i] = offset; }
      }
      offset += size;
    }
  }
  return offset;
}
