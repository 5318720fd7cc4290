// Full evaluation on Web Workers, for one-off evaluations in the browser (export, fitting, a 10M
// scan's first pose): the points are split into chunks, each worker binds its chunk with FfdBinding
// (its own kernel instance). In a cross-origin-isolated page (COOP/COEP headers) the workers write
// into SharedArrayBuffer views without a copy; elsewhere each chunk is copied in and its result
// transferred back. Bit-identical to one FfdBinding either way.
import * as Comlink from 'comlink';
import { FfdError, type BindWeights, type DeformTarget, type Lattice } from '../core/index.js';
import { chunksOrEvaluateHere, chunkWeightsOf, latticeOptionsOf, type ChunkTask } from '../parallel/chunkTask.js';
import { canShareMemory, copyBack, sharedCopy, sharedTargetFor, type FloatArray } from '../parallel/sharedArrays.js';
import type { EvaluateWorkerApi } from './evaluateWorker.js';

export interface WebParallelOptions {
  /** Workers; default navigator.hardwareConcurrency. 1 evaluates on the calling thread. */
  threads?: number;
  /** Points per chunk (default: about four chunks per worker, at least 16384 points each). */
  chunkSize?: number;
  /** Makes one worker running evaluateWorker (default: the module beside this one; bundlers may pass their own URL). */
  createWorker?: () => Worker;
}

function defaultWorker(): Worker {
  return new Worker(new URL('./evaluateWorker.js', import.meta.url), { type: 'module', name: 'latticework-evaluate' });
}

export class WebParallelEvaluator {
  readonly threads: number;
  /** True when results are written into shared memory (the page is cross-origin isolated). */
  readonly sharesMemory: boolean;
  private readonly chunkSize: number | undefined;
  private readonly createWorker: () => Worker;
  private workers: Array<{ worker: Worker; api: Comlink.Remote<EvaluateWorkerApi> }> = [];

  constructor(options: WebParallelOptions = {}) {
    const threads = options.threads ?? (globalThis.navigator?.hardwareConcurrency || 1);
    if (!Number.isInteger(threads) || threads < 1) throw new FfdError(`threads: expected a positive integer, got ${String(threads)}`);
    this.threads = threads;
    this.chunkSize = options.chunkSize;
    this.createWorker = options.createWorker ?? defaultWorker;
    this.sharesMemory = canShareMemory();
  }

  /** As FfdBinding.bind(lattice, positions, normals).evaluate(lattice, target), on the workers. */
  async evaluate(lattice: Lattice, positions: FloatArray, normals: FloatArray | undefined, target: DeformTarget, weights?: BindWeights): Promise<void> {
    const chunks = chunksOrEvaluateHere(lattice, positions, normals, target, this.threads, this.chunkSize, weights);
    if (!chunks) return;
    const options = latticeOptionsOf(lattice);
    const w = chunkWeightsOf(weights);
    const workers = this.ready();
    let next = 0;
    if (this.sharesMemory) {
      const shared = sharedTargetFor(target);
      const base = { lattice: options, positions: sharedCopy(positions), normals: normals && sharedCopy(normals), weights: w, target: shared };
      await Promise.all(workers.map(async ({ api }) => {
        while (next < chunks.length) {
          const [from, to] = chunks[next++];
          await api.evaluate({ ...base, from, to }, true);
        }
      }));
      copyBack(shared, target);
      return;
    }
    await Promise.all(workers.map(async ({ api }) => {
      while (next < chunks.length) {
        const [from, to] = chunks[next++];
        const task = chunkCopy(options, positions, normals, target, from, to);
        if (w) task.weights = { ...w, weights: w.weights?.slice(from, to) };
        const buffers = [task.positions.buffer, task.normals?.buffer, task.target.positions.buffer, task.target.normals?.buffer, task.target.detJ?.buffer]
          .filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
        const result = await api.evaluate(Comlink.transfer(task, buffers), false);
        target.positions.set(result!.positions, 3 * from);
        if (target.normals) target.normals.set(result!.normals!, 3 * from);
        if (target.detJ) target.detJ.set(result!.detJ!, from);
      }
    }));
  }

  /** Terminates the workers (the evaluator starts new ones if used again). */
  dispose(): void {
    for (const { worker, api } of this.workers) { api[Comlink.releaseProxy](); worker.terminate(); }
    this.workers = [];
  }

  private ready(): Array<{ worker: Worker; api: Comlink.Remote<EvaluateWorkerApi> }> {
    while (this.workers.length < this.threads) {
      const worker = this.createWorker();
      this.workers.push({ worker, api: Comlink.wrap<EvaluateWorkerApi>(worker) });
    }
    return this.workers;
  }
}

/** Copies of one chunk's inputs and fresh arrays for its outputs (the path without shared memory). */
function chunkCopy(lattice: ChunkTask['lattice'], positions: FloatArray, normals: FloatArray | undefined, target: DeformTarget, from: number, to: number): ChunkTask {
  const like = (a: FloatArray, n: number): FloatArray => (a instanceof Float32Array ? new Float32Array(n) : new Float64Array(n));
  const n = to - from;
  return {
    lattice,
    positions: positions.slice(3 * from, 3 * to),
    normals: normals?.slice(3 * from, 3 * to),
    target: { positions: like(target.positions, 3 * n), normals: target.normals && like(target.normals, 3 * n), detJ: target.detJ && like(target.detJ, n) },
    from: 0,
    to: n,
  };
}
