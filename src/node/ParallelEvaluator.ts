// Full evaluation on worker threads (piscina): the points are split into chunks, each worker binds
// its chunk with FfdBinding (its own kernel instance) and evaluates it into views of one
// SharedArrayBuffer, so results need no copy back when the caller's target is shared.
import { availableParallelism } from 'node:os';
import { FfdError, type BindWeights, type DeformTarget, type Lattice } from '../core/index.js';
import { chunksOrEvaluateHere, chunkWeightsOf, latticeOptionsOf, type ChunkTask } from '../parallel/chunkTask.js';
import { copyBack, sharedCopy, sharedTargetFor, type FloatArray } from '../parallel/sharedArrays.js';
import { GrowingPool } from './growingPool.js';

export interface ParallelOptions {
  /**
   * Most worker threads; default os.availableParallelism(). 1 evaluates on the calling thread (no
   * pool). No more workers are started than an evaluation has chunks.
   */
  threads?: number;
  /** Points per chunk (default: about four chunks per thread, at least 16384 points each). */
  chunkSize?: number;
}

export function defaultThreads(): number {
  return availableParallelism();
}

function checkThreads(threads: number): number {
  if (!Number.isInteger(threads) || threads < 1) throw new FfdError(`threads: expected a positive integer, got ${String(threads)}`);
  return threads;
}

/**
 * A pool of worker threads for full evaluations; reuse it across calls (starting workers costs tens
 * of ms) and `destroy()` it when done. Results are bit-identical to one FfdBinding of all the points.
 * When the workers fail (one does not start or dies, or the address-space limit has no room for
 * them, see addressSpace.ts) `evaluate` rejects with a WorkerPoolError and the target is not
 * written; evaluating on the calling thread then gives the same result.
 */
export class ParallelEvaluator {
  readonly threads: number;
  private readonly chunkSize: number | undefined;
  private readonly pool = new GrowingPool('evaluateWorker');

  constructor(options: ParallelOptions = {}) {
    this.threads = checkThreads(options.threads ?? defaultThreads());
    this.chunkSize = options.chunkSize;
  }

  /**
   * Binds `positions` (and rest `normals`) to the lattice and writes the full evaluation into
   * `target`, as FfdBinding.bind(lattice, positions, normals).evaluate(lattice, target) would.
   * Arrays over SharedArrayBuffer (see sharedFloat64/sharedFloat32) are used in place; others are
   * copied into shared memory once (inputs) and back once (outputs).
   */
  async evaluate(lattice: Lattice, positions: FloatArray, normals: FloatArray | undefined, target: DeformTarget, weights?: BindWeights): Promise<void> {
    const chunks = chunksOrEvaluateHere(lattice, positions, normals, target, this.threads, this.chunkSize, weights);
    if (!chunks) return;
    const shared = sharedTargetFor(target);
    const base = { lattice: latticeOptionsOf(lattice), positions: sharedCopy(positions), normals: normals && sharedCopy(normals), weights: chunkWeightsOf(weights), target: shared };
    const pool = this.pool.ensure(Math.min(this.threads, chunks.length));
    await Promise.all(chunks.map(([from, to]) => pool.run({ ...base, from, to } satisfies ChunkTask)));
    copyBack(shared, target);
  }

  /** Worker threads running now: none before an evaluation needs them, at most one per chunk. */
  get workers(): number {
    return this.pool.workers;
  }

  /** Stops the workers. The evaluator can still be used; it starts new ones. */
  destroy(): Promise<void> {
    return this.pool.destroy();
  }
}

/**
 * One full evaluation with `threads` workers (default: every core), pool started and stopped
 * around it. For repeated evaluations keep a ParallelEvaluator instead.
 */
export async function evaluateParallel(
  lattice: Lattice, positions: FloatArray, normals: FloatArray | undefined, target: DeformTarget, options: ParallelOptions = {}, weights?: BindWeights,
): Promise<void> {
  const evaluator = new ParallelEvaluator(options);
  try {
    await evaluator.evaluate(lattice, positions, normals, target, weights);
  } finally {
    await evaluator.destroy();
  }
}
