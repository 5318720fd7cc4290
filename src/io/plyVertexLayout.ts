// Which vertex properties are coordinates: x y z are required, nx ny nz are normals if all present.
import { MeshFormatError } from './formatError.js';
import type { PlyElement, PlyHeader } from './plyHeader.js';
import type { PlyScalarType } from './plyTypes.js';

export interface PlyVertexLayout {
  /** Index of the `vertex` element in the header. */
  readonly element: number;
  readonly count: number;
  /** Per property of the vertex element: 0..2 = x y z, 3..5 = nx ny nz, -1 = anything else. */
  readonly slotOfProperty: Int8Array;
  /** Types of x y z (and nx ny nz): a float32 x is written back as float32. */
  readonly slotType: readonly PlyScalarType[];
  readonly hasNormals: boolean;
}

const POSITION_NAMES = ['x', 'y', 'z'];
const NORMAL_NAMES = ['nx', 'ny', 'nz'];

export function plyVertexLayout(header: PlyHeader): PlyVertexLayout {
  const element = header.elements.findIndex((e) => e.name === 'vertex');
  if (element < 0) throw new MeshFormatError('PLY has no "vertex" element');
  const vertex: PlyElement = header.elements[element];
  if (vertex.count === 0) throw new MeshFormatError('PLY has no vertices (element vertex 0)');
  const find = (name: string): number => {
    const index = vertex.properties.findIndex((p) => p.name === name);
    if (index >= 0 && vertex.properties[index].countType) {
      throw new MeshFormatError(`PLY vertex property "${name}" is a list, expected a number`);
    }
    return index;
  };
  const positionIndex = POSITION_NAMES.map(find);
  const missing = POSITION_NAMES.filter((_, axis) => positionIndex[axis] < 0);
  if (missing.length > 0) throw new MeshFormatError(`PLY vertex element has no ${missing.join(', ')} propert${missing.length === 1 ? 'y' : 'ies'}`);
  const normalIndex = NORMAL_NAMES.map(find);
  const hasNormals = normalIndex.every((i) => i >= 0);

  const slotOfProperty = new Int8Array(vertex.properties.length).fill(-1);
  const slots = hasNormals ? [...positionIndex, ...normalIndex] : positionIndex;
  slots.forEach((property, slot) => { slotOfProperty[property] = slot; });
  return {
    element, count: vertex.count, slotOfProperty, hasNormals,
    slotType: slots.map((property) => vertex.properties[property].type),
  };
}

/** Name of a coordinate slot, for error messages. */
export function plySlotName(slot: number): string {
  return slot < 3 ? POSITION_NAMES[slot] : NORMAL_NAMES[slot - 3];
}
