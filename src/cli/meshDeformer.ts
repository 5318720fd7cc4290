// Deforms the documents of one `ffd deform` run, by a lattice or a cage: on the main thread, or on a
// pool of worker threads started on first need and kept for the run's other inputs (--out-dir), each
// count its own pool. If the workers fail (the document is then untouched), that input and every
// later one are evaluated on one thread, with one warning.
import type { BindWeights } from '../core/evaluate/pointScale.js';
import type { CageDocument } from '../core/cage/cageJson.js';
import type { Lattice } from '../core/lattice.js';
import { deformMesh, deformMeshWith } from '../io/deformMesh.js';
import type { MeshDocument } from '../io/meshDocument.js';
import type { ParallelCageEvaluator } from '../node/ParallelCageEvaluator.js';
import type { ParallelEvaluator } from '../node/ParallelEvaluator.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';

export class MeshDeformer {
  private readonly pools = new Map<number, ParallelEvaluator>();
  private readonly cagePools = new Map<number, ParallelCageEvaluator>();
  private failed = false;

  constructor(private readonly output: CliOutput) {}

  /** One thread: today's path. More: the same result, bit for bit, from the pool. */
  async deform(lattice: Lattice, document: MeshDocument, threads: number, weights: BindWeights | undefined): Promise<void> {
    if (threads === 1 || this.failed) { deformMesh(lattice, document, weights); return; }
    // loaded only here: a one-thread run never starts (or loads) the pool
    const { ParallelEvaluator } = await import('../node/ParallelEvaluator.js');
    let evaluator = this.pools.get(threads);
    if (!evaluator) this.pools.set(threads, evaluator = new ParallelEvaluator({ threads }));
    try {
      await deformMeshWith(lattice, document, (l, positions, normals, target, w) => evaluator.evaluate(l, positions, normals, target, w), weights);
    } catch (error) {
      await this.fallBack(error);
      deformMesh(lattice, document, weights);
    }
  }

  /** The cage's deformation of `document` (see cageDeform.ts), on `threads` threads; returns its warnings. */
  async deformByCage(cage: CageDocument, document: MeshDocument, threads: number): Promise<string[]> {
    const { deformByCage } = await import('./cageDeform.js');
    if (threads === 1 || this.failed) return deformByCage(cage, document);
    const { ParallelCageEvaluator } = await import('../node/ParallelCageEvaluator.js');
    let evaluator = this.cagePools.get(threads);
    if (!evaluator) this.cagePools.set(threads, evaluator = new ParallelCageEvaluator({ threads }));
    try {
      return await deformByCage(cage, document, (c, kind, points, posed, out) => evaluator.evaluate(c, kind, points, posed, out));
    } catch (error) {
      await this.fallBack(error);
      return deformByCage(cage, document);
    }
  }

  /** Stops every pool (call once the run is done, whatever happened). */
  async destroy(): Promise<void> {
    const pools = [...this.pools.values(), ...this.cagePools.values()];
    this.pools.clear();
    this.cagePools.clear();
    for (const pool of pools) await pool.destroy();
  }

  /** Rethrows what is not a worker failure; else warns once, stops the pools, and has every later input done on one thread. */
  private async fallBack(error: unknown): Promise<void> {
    const { WorkerPoolError } = await import('../node/workerPool.js');
    if (!(error instanceof WorkerPoolError)) throw error;
    this.output.stderr(`${oneLine(`ffd: warning: worker threads unavailable (${error.message}); evaluating on one thread`)}\n`);
    this.failed = true;
    await this.destroy();
  }
}
