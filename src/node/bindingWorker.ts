// The worker behind ParallelBinding: it keeps the FfdBinding of its chunk, and the Lattice it was
// bound with, between evaluations. Each ParallelBinding talks to its own one-thread pools, so the
// registry here holds only the chunks that pool's owner bound (by id), and `dispose` empties it.
// An evaluation sends the control points only: the owner has checked the shape (shapeKey), so the
// worker writes them into its own lattice instead of rebuilding and revalidating one per call.
import { FfdBinding, Lattice, type DeformTarget, type LatticeOptions } from '../core/index.js';
import { weightsOfChunk, type ChunkWeights } from '../parallel/chunkTask.js';

export type BindingTask =
  | { op: 'bind'; id: number; lattice: LatticeOptions; positions: Float32Array | Float64Array; normals?: Float32Array | Float64Array; weights?: ChunkWeights; from: number; to: number }
  | { op: 'evaluate'; id: number; points: Float64Array; target: DeformTarget }
  | { op: 'dispose'; id: number };

interface Bound { binding: FfdBinding; lattice: Lattice; from: number; to: number }

/** The bindings of this worker, by id (per worker thread; the workers share nothing else). */
const bound = new Map<number, Bound>();

export default function run(task: BindingTask): void {
  if (task.op === 'dispose') { bound.delete(task.id); return; }
  if (task.op === 'bind') {
    const { from, to } = task;
    const lattice = new Lattice(task.lattice);
    const binding = FfdBinding.bind(lattice, task.positions.subarray(3 * from, 3 * to), task.normals?.subarray(3 * from, 3 * to), weightsOfChunk(task.weights, from, to));
    bound.set(task.id, { binding, lattice, from, to });
    return;
  }
  const entry = bound.get(task.id);
  if (!entry) throw new Error(`ParallelBinding: chunk ${task.id} is not bound in this worker`);
  const { binding, lattice, from, to } = entry, t = task.target;
  lattice.setPoints(task.points);
  binding.evaluate(lattice, {
    positions: t.positions.subarray(3 * from, 3 * to),
    normals: t.normals?.subarray(3 * from, 3 * to),
    detJ: t.detJ?.subarray(from, to),
  });
}
