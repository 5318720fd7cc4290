import type { DeformTarget } from '../core/index.js';
import { showOwnColors, writeLocal, type BoundMesh } from './boundMesh.js';
import { ExportSwaps } from './exportSwaps.js';
import type { MeshWriter } from './writers/MeshWriter.js';

/**
 * ObjectDeformer.withExportGeometry: runs `work` with the geometries holding what an exporter should read
 * (the model's own colours, a full evaluation of the lattice last told: `evaluated` when given, else the
 * writer's), and puts everything back afterwards.
 */
export async function withExportGeometry<T>(meshes: readonly BoundMesh[], writer: MeshWriter,
  work: () => Promise<T>, evaluated?: readonly DeformTarget[]): Promise<T> {
  if (evaluated && evaluated.length !== meshes.length) {
    throw new RangeError(`withExportGeometry: ${evaluated.length} evaluated targets for ${meshes.length} meshes`);
  }
  writer.beforeExport(!!evaluated);
  for (const m of meshes) showOwnColors(m);
  const swaps = new ExportSwaps();
  if (evaluated) {
    // a full evaluation made elsewhere (a worker, exportInputs): swapped in for the work, put back after
    meshes.forEach((m, i) => {
      const e = evaluated[i]!;
      const local = m.toLocal
        ? { positions: new Float32Array(3 * m.count), normals: e.normals && m.restNormals ? new Float32Array(3 * m.count) : undefined }
        : e;
      if (m.toLocal) writeLocal(m, e, local.positions as Float32Array, local.normals as Float32Array | undefined);
      swaps.setAttribute(m.geometry, 'position', local.positions);
      swaps.setAttribute(m.geometry, 'normal', local.normals);
    });
  }
  writer.exportSwaps(swaps, !!evaluated);
  try {
    return await work();
  } finally {
    swaps.restore();
    writer.afterExport();
  }
}
