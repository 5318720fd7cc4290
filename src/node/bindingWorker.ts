// The worker behind ParallelBinding: it keeps the FfdBinding of its chunk between evaluations.
// Each ParallelBinding talks to its own one-thread pools, so the registry here holds only the
// chunks that pool's owner bound (by id), and `dispose` empties it.
import { FfdBinding, Lattice, type DeformTarget, type LatticeOptions } from '../core/index.js';

export type BindingTask =
  | { op: 'bind'; id: number; lattice: LatticeOptions; positions: Float32Array | Float64Array; normals?: Float32Array | Float64Array; from: number; to: number }
  | { op: 'evaluate'; id: number; lattice: LatticeOptions; target: DeformTarget }
  | { op: 'dispose'; id: number };

interface Bound { binding: FfdBinding; from: number; to: number }

/** The bindings of this worker, by id (per worker thread; the workers share nothing else). */
const bound = new Map<number, Bound>();

export default function run(task: BindingTask): void {
  if (task.op === 'dispose') { bound.delete(task.id); return; }
  if (task.op === 'bind') {
    const { from, to } = task;
    const lattice = new Lattice(task.lattice);
    const binding = FfdBinding.bind(lattice, task.positions.subarray(3 * from, 3 * to), task.normals?.subarray(3 * from, 3 * to));
    bound.set(task.id, { binding, from, to });
    return;
  }
  const entry = bound.get(task.id);
  if (!entry) throw new Error(`ParallelBinding: chunk ${task.id} is not bound in this worker`);
  const { binding, from, to } = entry, t = task.target;
  binding.evaluate(new Lattice(task.lattice), {
    positions: t.positions.subarray(3 * from, 3 * to),
    normals: t.normals?.subarray(3 * from, 3 * to),
    detJ: t.detJ?.subarray(from, to),
  });
}
