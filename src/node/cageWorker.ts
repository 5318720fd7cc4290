// The worker behind ParallelCageEvaluator: one chunk of points per task, bound and evaluated by the
// core's CageBinding (bind and first evaluation in one pass) into a view of the shared output. Each
// point's result depends on that point and the cage only, so chunks done apart are bit-identical to
// one binding of all the points. No state kept between tasks: any worker can take any chunk.
import { CageBinding, type CageCoordinates } from '../core/index.js';

/** What crosses to a worker for one chunk (structured-clone safe; points and out share memory). */
export interface CageChunkTask {
  /** The rest cage (a few hundred vertices: cloned per task). */
  vertices: Float64Array;
  triangles: Uint32Array;
  kind: CageCoordinates;
  posed: Float64Array;
  /** The whole set's rest points and output (SharedArrayBuffer views); this task does points from..to. */
  points: Float64Array;
  out: Float64Array;
  from: number;
  to: number;
}

export default function run(task: CageChunkTask): void {
  const { from, to } = task;
  CageBinding.bind({ vertices: task.vertices, triangles: task.triangles }, task.points.subarray(3 * from, 3 * to), task.kind, task.posed, task.out.subarray(3 * from, 3 * to));
}
