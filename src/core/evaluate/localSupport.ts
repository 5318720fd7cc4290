import type { DeformTarget } from '../deformTarget.js';
import type { Lattice } from '../lattice.js';
import type { PointBuckets } from '../pointBuckets.js';
import type { BoundPoints } from './boundPoints.js';
import { evaluateRows } from './fullEvaluation.js';
import type { PointRows } from './pointRows.js';

/**
 * The incremental path of a lattice with a local-support axis: after the control points in `list`
 * changed, only the buckets those points can influence are evaluated again, exactly, from the
 * current displacements `disp`; every other point keeps its value bit for bit.
 */
export function updateSupport(points: BoundPoints, rows: PointRows, buckets: PointBuckets, lattice: Lattice,
  list: readonly number[], disp: Float64Array, target: DeformTarget): void {
  const nodes = new Int32Array(3 * list.length);
  list.forEach((q, e) => { const [i, j, k] = lattice.ijk(q); nodes[3 * e] = i; nodes[3 * e + 1] = j; nodes[3 * e + 2] = k; });
  const marked = new Uint8Array(buckets.bucketCount);
  buckets.markSupport(points.field.bases, nodes, list.length, marked);
  for (let b = 0; b < marked.length; b++) {
    if (!marked[b]) continue;
    const from = buckets.start[b], to = buckets.start[b + 1];
    if (to > from) evaluateRows(points, rows, buckets, disp, target, from, to);
  }
}
