// Cage deformation (bind + full evaluation) on worker threads: the points are split into chunks,
// each worker binds its chunk with its own CageBinding and writes it into a view of one shared
// output. Bit-identical to CageBinding.bind(cage, points, kind, posed, out) on one thread.
import { CAGE_COORDINATES, CageBinding, FfdError, checkPosed, validateCage, type Cage, type CageCoordinates } from '../core/index.js';
import { splitIntoChunks } from '../parallel/chunkTask.js';
import { isShared, sharedCopy, sharedFloat64 } from '../parallel/sharedArrays.js';
import type { CageChunkTask } from './cageWorker.js';
import { defaultThreads, type ParallelOptions } from './ParallelEvaluator.js';
import { GrowingPool } from './growingPool.js';

/**
 * Fewest points in a default chunk. A cage point costs about a hundred lattice points (every face,
 * for every point: ~5 µs at a 320-triangle cage), so chunks far smaller than the lattice's 16384
 * already outweigh sending the task; the bench (npm run bench:cage) has the thread rows.
 */
export const MIN_CAGE_CHUNK = 2048;

/** Point ranges for `threads` workers: about four chunks per thread, none under MIN_CAGE_CHUNK points; or about `chunkSize` each. */
export function splitCageChunks(count: number, threads: number, chunkSize?: number): Array<[number, number]> {
  if (chunkSize !== undefined) return splitIntoChunks(count, threads, chunkSize);
  const chunks = Math.max(1, Math.min(4 * threads, Math.floor(count / MIN_CAGE_CHUNK)));
  return splitIntoChunks(count, threads, Math.max(1, Math.ceil(count / chunks)));
}

/**
 * A pool of worker threads for cage deformations; reuse it across calls and `destroy()` it when
 * done. When the workers fail (one does not start or dies, or the address-space limit has no room
 * for them) `evaluate` rejects with a WorkerPoolError and an `out` that is not shared memory is not
 * written; CageBinding on the calling thread then gives the same result.
 */
export class ParallelCageEvaluator {
  readonly threads: number;
  private readonly chunkSize: number | undefined;
  private readonly pool = new GrowingPool('cageWorker');

  constructor(options: ParallelOptions = {}) {
    const threads = options.threads ?? defaultThreads();
    if (!Number.isInteger(threads) || threads < 1) throw new FfdError(`threads: expected a positive integer, got ${String(threads)}`);
    this.threads = threads;
    this.chunkSize = options.chunkSize;
  }

  /**
   * out = `points` deformed by `cage` posed at `posed` with `kind` coordinates, as
   * CageBinding.bind(cage, points, kind, posed, out) writes it, bit for bit. Shared arrays (see
   * sharedFloat64) are used in place; others are copied into shared memory once and back once.
   */
  async evaluate(cage: Cage, kind: CageCoordinates, points: Float64Array, posed: Float64Array, out: Float64Array): Promise<void> {
    if (!(CAGE_COORDINATES as readonly string[]).includes(kind)) throw new FfdError(`unknown cage coordinates "${kind}" (expected ${CAGE_COORDINATES.join(' or ')})`);
    if (points.length % 3 !== 0) throw new FfdError(`points: ${points.length} numbers is not a whole number of xyz triples`);
    const chunks = splitCageChunks(points.length / 3, this.threads, this.chunkSize);
    if (this.threads === 1 || chunks.length < 2) {
      CageBinding.bind(cage, points, kind, posed, out);
      return;
    }
    // CageBinding's own refusals (the same messages), before any worker starts
    validateCage(cage);
    checkPosed(cage, posed);
    if (out.length !== points.length) throw new FfdError(`out: ${out.length} numbers, expected ${points.length} (3 per point)`);
    if (out.buffer === points.buffer) throw new FfdError('out: must not share memory with the bound points (the binding reads them as the rest positions)');
    const sharedOut = isShared(out) ? out : sharedFloat64(out.length);
    const base = { vertices: cage.vertices, triangles: cage.triangles, kind, posed, points: sharedCopy(points), out: sharedOut };
    const pool = this.pool.ensure(Math.min(this.threads, chunks.length));
    await Promise.all(chunks.map(([from, to]) => pool.run({ ...base, from, to } satisfies CageChunkTask)));
    if (sharedOut !== out) out.set(sharedOut);
  }

  /** Worker threads running now: none before an evaluation needs them. */
  get workers(): number {
    return this.pool.workers;
  }

  /** Stops the workers. The evaluator can still be used; it starts new ones. */
  destroy(): Promise<void> {
    return this.pool.destroy();
  }
}
