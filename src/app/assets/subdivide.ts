import * as THREE from 'three';
import { LoopSubdivision } from 'three-subdivide';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';

export const MAX_SUBDIVISION_LEVEL = 3;

/**
 * Loop subdivision `level` times (0..3) via three-subdivide; level 0 returns a clone.
 * UVs and other attributes are carried through by three-subdivide; normals are ensured on the result.
 * The input geometry is not modified.
 */
export function subdivideGeometry(geometry: THREE.BufferGeometry, level: number): THREE.BufferGeometry {
  if (!Number.isInteger(level) || level < 0 || level > MAX_SUBDIVISION_LEVEL) {
    throw new RangeError(`subdivision level must be an integer 0..${MAX_SUBDIVISION_LEVEL}, got ${level}`);
  }
  if (level === 0) return geometry.clone();
  // split: pre-split coplanar faces so flat regions (box sides) do not pucker toward the corners.
  const soup = LoopSubdivision.modify(geometry, level, { split: true, uvSmooth: false, preserveEdges: false });
  // three-subdivide returns a triangle soup (3 vertices per face): weld it back into an indexed mesh,
  // so the deformer binds each surface point once and the shading is smooth across faces.
  soup.deleteAttribute('normal');
  const result = mergeVertices(soup, 1e-6);
  soup.dispose();
  result.computeVertexNormals();
  result.computeBoundingBox();
  result.computeBoundingSphere();
  return result;
}
