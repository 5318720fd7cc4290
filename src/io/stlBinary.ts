// Binary STL: 80-byte header, uint32 triangle count, then 50 bytes per triangle (float32 normal,
// 3 float32 corners, uint16 attribute). Writing copies the file and rewrites only the triangles
// that moved, so header and attribute bytes survive.
import { MeshFormatError } from './formatError.js';
import type { EncodableMeshDocument } from './meshDocument.js';
import { triangleNormal } from './triangleNormal.js';

export const STL_HEADER_BYTES = 84;
export const STL_TRIANGLE_BYTES = 50;

export class BinaryStlDocument implements EncodableMeshDocument {
  readonly flavour = 'binary' as const;
  readonly positions: Float64Array;
  readonly normals = null;
  readonly normalRefs = null;
  readonly repeatsPositions = true;

  /** @internal use parseBinaryStl */
  constructor(private readonly bytes: Uint8Array, private readonly restPositions: Float64Array) {
    this.positions = restPositions.slice();
  }

  get triangleCount(): number {
    return this.restPositions.length / 9;
  }

  encode(): Uint8Array {
    const out = this.bytes.slice();
    const view = new DataView(out.buffer, out.byteOffset, out.byteLength);
    const rounded = new Float64Array(9);
    const normal = new Float64Array(3);
    for (let t = 0; t < this.triangleCount; t++) {
      let moved = false;
      for (let c = 0; c < 9; c++) {
        rounded[c] = Math.fround(this.positions[t * 9 + c]);
        if (!Object.is(rounded[c], this.restPositions[t * 9 + c])) moved = true;
      }
      if (!moved) continue;
      // The facet normal is a property of the (stored, float32) triangle: recompute it.
      triangleNormal(rounded, 0, normal, 0);
      const base = STL_HEADER_BYTES + t * STL_TRIANGLE_BYTES;
      for (let c = 0; c < 3; c++) view.setFloat32(base + 4 * c, normal[c], true);
      for (let c = 0; c < 9; c++) view.setFloat32(base + 12 + 4 * c, rounded[c], true);
    }
    return out;
  }
}

/** The triangle count in the header, or null when the file is shorter than the 84-byte prefix. */
export function binaryStlDeclaredCount(bytes: Uint8Array): number | null {
  if (bytes.length < STL_HEADER_BYTES) return null;
  return new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
}

export function parseBinaryStl(bytes: Uint8Array): BinaryStlDocument {
  const declared = binaryStlDeclaredCount(bytes);
  if (declared === null) {
    throw new MeshFormatError(`binary STL is ${bytes.length} bytes, shorter than its 84-byte header`);
  }
  const held = Math.floor((bytes.length - STL_HEADER_BYTES) / STL_TRIANGLE_BYTES);
  if (held < declared) {
    throw new MeshFormatError(`binary STL says ${declared} triangles but the file holds ${held}`);
  }
  if (declared === 0) throw new MeshFormatError('binary STL has no triangles');
  // Bytes past the declared triangles (some exporters pad) are kept as they are.
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const positions = new Float64Array(declared * 9);
  for (let t = 0; t < declared; t++) {
    const base = STL_HEADER_BYTES + t * STL_TRIANGLE_BYTES + 12;
    for (let c = 0; c < 9; c++) {
      const value = view.getFloat32(base + 4 * c, true);
      if (!Number.isFinite(value)) {
        throw new MeshFormatError(`byte ${base + 4 * c}: triangle ${t + 1} corner ${Math.floor(c / 3) + 1} has a non-finite coordinate ${value}`);
      }
      positions[t * 9 + c] = value;
    }
  }
  return new BinaryStlDocument(bytes, positions);
}
