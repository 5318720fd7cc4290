import type { DeformTarget, LatticeOptions } from '../../core/index.js';
import { evaluateChunk } from '../../parallel/chunkTask.js';

/** Points per evaluation chunk: a progress step every few tens of milliseconds. */
export const EXPORT_CHUNK = 65_536;

/**
 * The full evaluation an export needs (ObjectDeformer.exportInputs): each mesh's rest positions and
 * normals (root space) through the lattice, into fresh root-space targets, chunk by chunk with
 * `onProgress(fraction)` after each. Each chunk binds its own points, bit-identical to one binding of
 * the whole mesh (src/parallel/chunkTask.ts). The export worker runs this.
 */
export function evaluateMeshes(lattice: LatticeOptions, meshes: readonly { positions: Float32Array; normals: Float32Array | null }[],
  onProgress: (fraction: number) => void = () => {}, chunk = EXPORT_CHUNK): DeformTarget[] {
  const total = meshes.reduce((s, m) => s + m.positions.length / 3, 0) || 1;
  let done = 0;
  return meshes.map((m) => {
    const n = m.positions.length / 3;
    const target: DeformTarget = { positions: new Float32Array(3 * n), normals: m.normals ? new Float32Array(3 * n) : undefined };
    for (let from = 0; from < n; from += chunk) {
      const to = Math.min(n, from + chunk);
      evaluateChunk({ lattice, positions: m.positions, normals: m.normals ?? undefined, target, from, to });
      done += to - from;
      onProgress(done / total);
    }
    return target;
  });
}
