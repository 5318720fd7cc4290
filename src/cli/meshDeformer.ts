// Deforms the documents of one `ffd deform` run: on the main thread, or on a pool of worker threads
// started on first need and kept for the run's other inputs (--out-dir), each count its own pool.
// If the workers fail (the document is then untouched), that input and every later one are
// evaluated on one thread, with one warning.
import type { BindWeights, Lattice } from '../core/index.js';
import { deformMesh, deformMeshWith } from '../io/deformMesh.js';
import type { MeshDocument } from '../io/meshDocument.js';
import type { ParallelEvaluator } from '../node/ParallelEvaluator.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';

export class MeshDeformer {
  private readonly pools = new Map<number, ParallelEvaluator>();
  private failed = false;

  constructor(private readonly output: CliOutput) {}

  /** One thread: today's path. More: the same result, bit for bit, from the pool. */
  async deform(lattice: Lattice, document: MeshDocument, threads: number, weights: BindWeights | undefined): Promise<void> {
    if (threads === 1 || this.failed) { deformMesh(lattice, document, weights); return; }
    // loaded only here: a one-thread run never starts (or loads) the pool
    const [{ ParallelEvaluator }, { WorkerPoolError }] = await Promise.all([import('../node/ParallelEvaluator.js'), import('../node/workerPool.js')]);
    let evaluator = this.pools.get(threads);
    if (!evaluator) this.pools.set(threads, evaluator = new ParallelEvaluator({ threads }));
    try {
      await deformMeshWith(lattice, document, (l, positions, normals, target, w) => evaluator.evaluate(l, positions, normals, target, w), weights);
    } catch (error) {
      if (!(error instanceof WorkerPoolError)) throw error;
      this.output.stderr(`${oneLine(`ffd: warning: worker threads unavailable (${error.message}); evaluating on one thread`)}\n`);
      this.failed = true;
      await this.destroy();
      deformMesh(lattice, document, weights);
    }
  }

  /** Stops every pool (call once the run is done, whatever happened). */
  async destroy(): Promise<void> {
    const pools = [...this.pools.values()];
    this.pools.clear();
    for (const pool of pools) await pool.destroy();
  }
}
