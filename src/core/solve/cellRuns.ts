import type { FieldEvaluator } from '../fieldEvaluator.js';

/**
 * The moving vertices grouped by the lattice cell they fall in (AxisBasis.bucketOf per axis: one bucket
 * for a Bernstein axis), by a counting sort: every vertex of a run has the same control points.
 */
export function cellRuns(field: FieldEvaluator, local: Float64Array, moves: Uint8Array): { order: Int32Array; runs: Int32Array } {
  const [bx, by, bz] = field.bases, n = moves.length;
  const cx = bx.bucketCount, cy = by.bucketCount, cz = bz.bucketCount;
  // a periodic (full-turn) axis numbers its n buckets from 0; a clamped local axis from −2
  const ox = bx.bucketOffset, oy = by.bucketOffset, oz = bz.bucketOffset;
  const key = new Int32Array(n), counts = new Int32Array(cx * cy * cz + 1);
  let moving = 0;
  for (let v = 0; v < n; v++) {
    if (!moves[v]) { key[v] = -1; continue; }
    key[v] = ((bx.bucketOf(local[3 * v]) + ox) * cy + (by.bucketOf(local[3 * v + 1]) + oy)) * cz + (bz.bucketOf(local[3 * v + 2]) + oz);
    counts[key[v] + 1]++;
    moving++;
  }
  for (let k = 1; k < counts.length; k++) counts[k] += counts[k - 1];
  const starts = Int32Array.from(counts), order = new Int32Array(moving);
  for (let v = 0; v < n; v++) if (key[v] >= 0) order[starts[key[v]]++] = v;
  const runs: number[] = [];
  for (let k = 0; k + 1 < counts.length; k++) if (counts[k + 1] > counts[k]) runs.push(counts[k]);
  runs.push(moving);
  return { order, runs: Int32Array.from(runs) };
}
