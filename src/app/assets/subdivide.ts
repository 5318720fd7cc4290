import * as THREE from 'three';
import { geometryFromArrays, geometryToSubdivisionMesh } from './subdivision/geometryAdapter.js';
import { toGeometryArrays } from './subdivision/geometryArrays.js';
import { loopSubdivide } from './subdivision/loopSubdivide.js';
import { MAX_SUBDIVISION_LEVEL, type SubdivisionSettings } from './subdivision/types.js';

export { MAX_SUBDIVISION_LEVEL };

/**
 * Loop subdivision `level` times (0..3), synchronously on this thread; level 0 returns a clone.
 * Positions are welded first (seams do not crack), creases (dihedral > 60° by default) and borders follow
 * Loop's boundary rules, UVs and colours are subdivided per UV chart, normals are smooth within smoothing
 * groups. The input geometry is not modified. The editor uses `subdivideInWorker` (same result, off the
 * main thread); this is its fallback and the path for tests.
 */
export function subdivideGeometry(geometry: THREE.BufferGeometry, level: number, settings: SubdivisionSettings = {}): THREE.BufferGeometry {
  if (!Number.isInteger(level) || level < 0 || level > MAX_SUBDIVISION_LEVEL) {
    throw new RangeError(`subdivision level must be an integer 0..${MAX_SUBDIVISION_LEVEL}, got ${level}`);
  }
  if (level === 0) return geometry.clone();
  const { mesh, layout } = geometryToSubdivisionMesh(geometry);
  return geometryFromArrays(toGeometryArrays(loopSubdivide(mesh, level, settings), layout));
}
