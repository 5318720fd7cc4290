// A point set bound once on worker threads, evaluated many times: one chunk per thread, each worker
// keeping its chunk's FfdBinding (and kernel) between calls, results written into shared memory.
// Each thread is a one-worker piscina pool, so a chunk always goes back to the worker that holds it.
import { FfdError, shapeKey, type BindWeights, type DeformTarget, type Lattice } from '../core/index.js';
import { weightScale } from '../core/evaluate/pointScale.js';
import { checkTarget, chunkWeightsOf, latticeOptionsOf } from '../parallel/chunkTask.js';
import { copyBack, sharedCopy, sharedTargetFor, type FloatArray } from '../parallel/sharedArrays.js';
import type { BindingTask } from './bindingWorker.js';
import { defaultThreads, type ParallelOptions } from './ParallelEvaluator.js';
import { checkAddressSpace } from './addressSpace.js';
import { WorkerPool } from './workerPool.js';

export class ParallelBinding {
  readonly count: number;
  readonly threads: number;
  private readonly pools: WorkerPool[];
  private readonly hasNormals: boolean;
  /** The bound lattice's shape: checked here, so the workers get only the control points. */
  private readonly key: string;
  private disposed = false;

  private constructor(count: number, pools: WorkerPool[], hasNormals: boolean, key: string) {
    this.count = count;
    this.threads = pools.length;
    this.pools = pools;
    this.hasNormals = hasNormals;
    this.key = key;
  }

  /**
   * Binds `positions` (and rest `normals`) in `threads` chunks (default: every core), each on its
   * own worker; as FfdBinding.bind, bit for bit. `dispose()` stops the workers.
   */
  static async bind(lattice: Lattice, positions: FloatArray, normals?: FloatArray, options: ParallelOptions = {}, weights?: BindWeights): Promise<ParallelBinding> {
    const threads = options.threads ?? defaultThreads();
    if (!Number.isInteger(threads) || threads < 1) throw new FfdError(`threads: expected a positive integer, got ${String(threads)}`);
    if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
    if (normals && normals.length !== positions.length) throw new FfdError(`normals: expected ${positions.length} numbers, got ${normals.length}`);
    for (let i = 0; i < positions.length; i++) {
      if (!Number.isFinite(positions[i])) throw new FfdError(`positions: point ${Math.floor(i / 3)} has a non-finite coordinate`);
    }
    const count = positions.length / 3;
    weightScale(count, weights); // the binding's refusals, with the whole set's point numbers
    const parts = Math.max(1, Math.min(threads, count));
    checkAddressSpace(parts);
    const pools = Array.from({ length: parts }, () => new WorkerPool('bindingWorker', 1, Number.POSITIVE_INFINITY));
    const binding = new ParallelBinding(count, pools, !!normals, shapeKey(lattice));
    const options_ = latticeOptionsOf(lattice), sharedPositions = sharedCopy(positions), sharedNormals = normals && sharedCopy(normals);
    const chunkWeights = chunkWeightsOf(weights);
    try {
      await Promise.all(pools.map((pool, c) => pool.run({
        op: 'bind', id: c, lattice: options_, positions: sharedPositions, normals: sharedNormals, weights: chunkWeights, ...binding.range(c),
      } satisfies BindingTask)));
    } catch (error) {
      await binding.dispose();
      throw error;
    }
    return binding;
  }

  /** Full evaluation into `target` (shared arrays are written in place; others get one copy back). */
  async evaluate(lattice: Lattice, target: DeformTarget): Promise<void> {
    if (this.disposed) throw new FfdError('ParallelBinding: evaluate after dispose');
    // the same refusal and message as FfdBinding.evaluate, before any worker is asked
    if (shapeKey(lattice) !== this.key) throw new FfdError('binding: the lattice frame, counts, bases or outside mode changed since bind; bind again');
    checkTarget(this.count, this.hasNormals, target);
    const shared = sharedTargetFor(target);
    const points = Float64Array.from(lattice.points);
    await Promise.all(this.pools.map((pool, c) => pool.run({ op: 'evaluate', id: c, points, target: shared } satisfies BindingTask)));
    copyBack(shared, target);
  }

  async dispose(): Promise<void> {
    if (this.disposed) return;
    this.disposed = true;
    await Promise.all(this.pools.map((pool) => pool.destroy()));
  }

  private range(c: number): { from: number; to: number } {
    const parts = this.pools.length;
    return { from: Math.floor((c * this.count) / parts), to: Math.floor(((c + 1) * this.count) / parts) };
  }
}
