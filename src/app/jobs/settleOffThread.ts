import type { ObjectDeformer } from '../../three/ObjectDeformer.js';
import { WebParallelEvaluator } from '../../web/WebParallelEvaluator.js';

/** Below this many vertices the core on this thread is quicker than starting workers. */
const WORKER_VERTICES = 50_000;

/**
 * A shader-backend model's first CPU shape (what the grid, the volume readout, picking and exports read)
 * evaluated on Web Workers (latticework/web, the same numbers as the core here), so binding a big model
 * does not end in one long main-thread evaluation. Nothing to do on the CPU backend (its attributes are
 * the shape) or for small models.
 */
export async function settleOffThread(deformer: ObjectDeformer): Promise<void> {
  if (!deformer.inShader || deformer.vertexCount < WORKER_VERTICES || typeof Worker === 'undefined') return;
  const evaluator = new WebParallelEvaluator({
    createWorker: () => new Worker(new URL('../../web/evaluateWorker.ts', import.meta.url), { type: 'module', name: 'latticework-evaluate' }),
  });
  try {
    await deformer.settleWith((lattice, positions, normals, target, weights) => evaluator.evaluate(lattice, positions, normals, target, weights));
  } finally {
    evaluator.dispose();
  }
}
