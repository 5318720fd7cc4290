import * as THREE from 'three';
import type { AttributeLayout, GeometryArrays } from './geometryArrays.js';
import type { SubdivisionMesh } from './types.js';

export type { AttributeLayout };

/** Recomputed (normal), meaningless after refinement (tangent), or not interpolable (skinning). */
const NOT_CARRIED = new Set(['position', 'normal', 'tangent', 'skinIndex', 'skinWeight']);

/** Copies a BufferGeometry into plain arrays (the input is not touched). */
export function geometryToSubdivisionMesh(geometry: THREE.BufferGeometry): { mesh: SubdivisionMesh; layout: AttributeLayout[] } {
  const position = geometry.getAttribute('position');
  if (!position) throw new RangeError('geometry: no position attribute');
  const n = position.count;
  const positions = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    positions[3 * i] = position.getX(i);
    positions[3 * i + 1] = position.getY(i);
    positions[3 * i + 2] = position.getZ(i);
  }
  const index = geometry.index ? Uint32Array.from(geometry.index.array as ArrayLike<number>) : null;
  const layout: AttributeLayout[] = [];
  for (const [name, attribute] of Object.entries(geometry.attributes)) {
    if (NOT_CARRIED.has(name) || attribute.itemSize > 4 || attribute.count !== n) continue;
    layout.push({ name, itemSize: attribute.itemSize });
  }
  const attributeSize = layout.reduce((s, a) => s + a.itemSize, 0);
  let attributes: Float32Array | null = null;
  if (attributeSize > 0) {
    attributes = new Float32Array(attributeSize * n);
    let offset = 0;
    for (const { name, itemSize } of layout) {
      const a = geometry.getAttribute(name);
      for (let i = 0; i < n; i++) {
        // getX..getW undo the normalisation of integer attributes (colours in bytes)
        const o = i * attributeSize + offset;
        attributes[o] = a.getX(i);
        if (itemSize > 1) attributes[o + 1] = a.getY(i);
        if (itemSize > 2) attributes[o + 2] = a.getZ(i);
        if (itemSize > 3) attributes[o + 3] = a.getW(i);
      }
      offset += itemSize;
    }
  }
  const normal = geometry.getAttribute('normal');
  let normals: Float32Array | null = null;
  if (normal && normal.count === n && normal.itemSize === 3) {
    normals = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) {
      normals[3 * i] = normal.getX(i);
      normals[3 * i + 1] = normal.getY(i);
      normals[3 * i + 2] = normal.getZ(i);
    }
  }
  const groups = geometry.groups.map((g) => ({ start: g.start, count: g.count, materialIndex: g.materialIndex ?? 0 }));
  return { mesh: { positions, index, attributes, attributeSize, groups, normals }, layout };
}

/** Wraps the arrays (no copies, no loops: cheap on the main thread) into an indexed BufferGeometry. */
export function geometryFromArrays(arrays: GeometryArrays): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(arrays.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(arrays.normals, 3));
  for (const { name, itemSize, array } of arrays.attributes) geometry.setAttribute(name, new THREE.BufferAttribute(array, itemSize));
  geometry.setIndex(new THREE.BufferAttribute(arrays.index, 1));
  for (const g of arrays.groups) geometry.addGroup(g.start, g.count, g.materialIndex);
  const { min, max, center, radius } = arrays.bounds;
  geometry.boundingBox = new THREE.Box3(new THREE.Vector3(...min), new THREE.Vector3(...max));
  geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(...center), radius);
  return geometry;
}
