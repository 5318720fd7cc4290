// One worker's share of a parallel full evaluation, platform-free: the points from..to of arrays
// that every worker sees (SharedArrayBuffer views in Node and in cross-origin-isolated pages, or
// transferred copies of the chunk elsewhere), bound and evaluated by the core's public binding.
// Each point's result depends on that point and the lattice only, so chunks evaluated apart are
// bit-identical to one binding of all the points.
import { FfdBinding, FfdError, Lattice, type BindWeights, type DeformTarget, type LatticeOptions } from '../core/index.js';
import { weightScale } from '../core/evaluate/pointScale.js';

/** Per-point weights as they cross to a worker (an array of the whole set, or of the chunk's copy). */
export interface ChunkWeights {
  weights?: Float32Array | Float64Array;
  strength?: number;
  invertWeights?: boolean;
}

/** The weights of points from..to (a view; strength and invert as given). */
export function weightsOfChunk(w: ChunkWeights | undefined, from: number, to: number): BindWeights | undefined {
  return w && { weights: w.weights?.subarray(from, to), strength: w.strength, invertWeights: w.invertWeights };
}

/** Structured-clone-safe weights for the workers: the array copied into a typed array once. */
export function chunkWeightsOf(w: BindWeights | undefined): ChunkWeights | undefined {
  if (!w) return undefined;
  const weights = w.weights === undefined || w.weights instanceof Float32Array || w.weights instanceof Float64Array ? w.weights : Float64Array.from(w.weights);
  return { weights, strength: w.strength, invertWeights: w.invertWeights };
}

/** What crosses to a worker for one chunk (structured-clone safe; the arrays may share memory). */
export interface ChunkTask {
  /** The lattice's options, cloned exactly (control points as a Float64Array, -0 kept). */
  lattice: LatticeOptions;
  /** 3·count rest positions: the whole set (shared), or a copy of just the chunk with from = 0. */
  positions: Float64Array | Float32Array;
  normals?: Float64Array | Float32Array;
  /** Per-point weights, over the same points as `positions`. */
  weights?: ChunkWeights;
  target: DeformTarget;
  /** Points from..to of the arrays (indices into the arrays as they are sent). */
  from: number;
  to: number;
}

/** The options a worker needs to rebuild `lattice` exactly. */
export function latticeOptionsOf(lattice: Lattice): LatticeOptions {
  return {
    frame: { origin: [...lattice.frame.origin], axes: [[...lattice.frame.axes[0]], [...lattice.frame.axes[1]], [...lattice.frame.axes[2]]] },
    counts: [...lattice.counts],
    basis: [...lattice.basis],
    outside: lattice.outside,
    falloff: lattice.falloff && { ...lattice.falloff },
    points: Float64Array.from(lattice.points),
    ...(lattice.shape.kind !== 'box' ? { shape: { ...lattice.shape } } : {}),
  };
}

/** Binds points from..to with their own binding (and so their own kernel instance) and evaluates them into views of the target. */
export function evaluateChunk(task: ChunkTask): void {
  const lattice = new Lattice(task.lattice);
  const { from, to, target } = task;
  const view = <T extends Float32Array | Float64Array>(a: T, width: number): T => a.subarray(width * from, width * to) as T;
  const binding = FfdBinding.bind(lattice, view(task.positions, 3), task.normals ? view(task.normals, 3) : undefined, weightsOfChunk(task.weights, from, to));
  binding.evaluate(lattice, {
    positions: view(target.positions, 3),
    normals: target.normals ? view(target.normals, 3) : undefined,
    detJ: target.detJ ? view(target.detJ, 1) : undefined,
  });
}

/** Fewest points in a chunk: below this the per-chunk bind costs more than a thread saves. */
export const MIN_CHUNK = 16384;

/**
 * Point ranges for `threads` workers: a few chunks per thread (a busy or slower core then takes
 * fewer), none under MIN_CHUNK points, as even as possible; or about `chunkSize` points each.
 */
export function splitIntoChunks(count: number, threads: number, chunkSize?: number): Array<[number, number]> {
  if (!Number.isInteger(threads) || threads < 1) throw new FfdError(`threads: expected a positive integer, got ${String(threads)}`);
  if (chunkSize !== undefined && (!Number.isInteger(chunkSize) || chunkSize < 1)) throw new FfdError(`chunkSize: expected a positive integer, got ${String(chunkSize)}`);
  const chunks = chunkSize !== undefined ? Math.max(1, Math.ceil(count / chunkSize))
    : Math.max(1, Math.min(threads * 4, Math.floor(count / MIN_CHUNK)));
  const ranges: Array<[number, number]> = [];
  for (let c = 0; c < chunks; c++) {
    const from = Math.floor((c * count) / chunks), to = Math.floor(((c + 1) * count) / chunks);
    if (to > from) ranges.push([from, to]);
  }
  return ranges;
}

/** Checks the target against the point count before any worker writes into it. */
export function checkTarget(count: number, hasNormals: boolean, target: DeformTarget): void {
  if (target.positions.length !== 3 * count) throw new FfdError(`target.positions: expected ${3 * count} numbers, got ${target.positions.length}`);
  if (target.normals) {
    if (!hasNormals) throw new FfdError('target.normals: pass rest normals to get deformed normals');
    if (target.normals.length !== 3 * count) throw new FfdError(`target.normals: expected ${3 * count} numbers, got ${target.normals.length}`);
  }
  if (target.detJ && target.detJ.length !== count) throw new FfdError(`target.detJ: expected ${count} numbers, got ${target.detJ.length}`);
}

/**
 * The checks a single binding makes, done before any worker starts (the same FfdError messages):
 * positions in triples, normals matching, the target's sizes. Returns the point count.
 */
export function checkInputs(positions: ArrayLike<number>, normals: ArrayLike<number> | undefined, target: DeformTarget): number {
  if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
  const count = positions.length / 3;
  if (normals && normals.length !== positions.length) throw new FfdError(`normals: expected ${positions.length} numbers, got ${normals.length}`);
  checkTarget(count, !!normals, target);
  return count;
}

/** The binding's refusal of non-finite coordinates, before the points are split among workers. */
export function checkFinitePositions(positions: ArrayLike<number>): void {
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) throw new FfdError(`positions: point ${Math.floor(i / 3)} has a non-finite coordinate`);
  }
}

/**
 * The chunks to hand to workers, or null after evaluating on the calling thread (one thread, or too
 * few points for two chunks): the start both parallel evaluators share, inputs checked first.
 */
export function chunksOrEvaluateHere(lattice: Lattice, positions: Float32Array | Float64Array, normals: Float32Array | Float64Array | undefined,
  target: DeformTarget, threads: number, chunkSize: number | undefined, weights?: BindWeights): Array<[number, number]> | null {
  const count = checkInputs(positions, normals, target);
  const chunks = splitIntoChunks(count, threads, chunkSize);
  if (threads === 1 || chunks.length < 2) {
    FfdBinding.bind(lattice, positions, normals, weights).evaluate(lattice, target);
    return null;
  }
  weightScale(count, weights); // the binding's refusals (count, range), with the whole set's point numbers
  checkFinitePositions(positions); // the same refusal one binding gives, before any worker starts
  return chunks;
}
