import type { FaceGroup, SubdivisionResult } from './types.js';

/** Which per-vertex attributes travel through subdivision (packed side by side in this order). */
export interface AttributeLayout { name: string; itemSize: number }

/**
 * Everything a BufferGeometry needs, as plain arrays: built where the subdivision ran (the worker), so the
 * page only wraps them. Bounds are three.js's: the box, and a sphere about the box centre.
 */
export interface GeometryArrays {
  positions: Float32Array;
  normals: Float32Array;
  index: Uint32Array;
  attributes: { name: string; itemSize: number; array: Float32Array }[];
  groups: FaceGroup[];
  bounds: { min: [number, number, number]; max: [number, number, number]; center: [number, number, number]; radius: number };
}

export function toGeometryArrays(result: SubdivisionResult, layout: readonly AttributeLayout[]): GeometryArrays {
  const n = result.positions.length / 3;
  const attributes: GeometryArrays['attributes'] = [];
  if (result.attributes && result.attributeSize > 0) {
    let offset = 0;
    for (const { name, itemSize } of layout) {
      const array = new Float32Array(itemSize * n);
      const stride = result.attributeSize;
      for (let i = 0; i < n; i++) {
        for (let k = 0; k < itemSize; k++) array[i * itemSize + k] = result.attributes[i * stride + offset + k];
      }
      attributes.push({ name, itemSize, array });
      offset += itemSize;
    }
  }
  return {
    positions: result.positions, normals: result.normals, index: result.index, attributes, groups: result.groups,
    bounds: boundsOf(result.positions),
  };
}

function boundsOf(p: Float32Array): GeometryArrays['bounds'] {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      if (p[i + k] < min[k]) min[k] = p[i + k];
      if (p[i + k] > max[k]) max[k] = p[i + k];
    }
  }
  if (p.length === 0) return { min: [0, 0, 0], max: [0, 0, 0], center: [0, 0, 0], radius: -1 };
  const center: [number, number, number] = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  let r2 = 0;
  for (let i = 0; i < p.length; i += 3) {
    const dx = p[i] - center[0], dy = p[i + 1] - center[1], dz = p[i + 2] - center[2];
    const d = dx * dx + dy * dy + dz * dz;
    if (d > r2) r2 = d;
  }
  return { min, max, center, radius: Math.sqrt(r2) };
}

/** The buffers of some arrays, for postMessage's transfer list. */
export function transferablesOf(arrays: (ArrayBufferView | null | undefined)[]): ArrayBuffer[] {
  const out = new Set<ArrayBuffer>();
  for (const a of arrays) if (a && a.buffer instanceof ArrayBuffer) out.add(a.buffer);
  return [...out];
}

export function geometryArrayBuffers(g: GeometryArrays): ArrayBuffer[] {
  return transferablesOf([g.positions, g.normals, g.index, ...g.attributes.map((a) => a.array)]);
}
