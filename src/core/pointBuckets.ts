import type { AxisBasis } from './basis.js';

/**
 * The bucket (lattice cell along the local-support axes, one bucket per Bernstein axis) of the point
 * with local coordinates local[3p..3p+2], in a grid of `dims` buckets.
 */
export function cellOf(bases: readonly AxisBasis[], dims: readonly number[], local: Float64Array, p: number): number {
  const [bx, by, bz] = bases;
  const a = bx.bucketOf(local[3 * p]) + bx.bucketOffset;
  const b = by.bucketOf(local[3 * p + 1]) + by.bucketOffset;
  const c = bz.bucketOf(local[3 * p + 2]) + bz.bucketOffset;
  return (a * dims[1] + b) * dims[2] + c;
}

/**
 * Moving points sorted by lattice cell along the local-support axes (counting sort), so an edit of a
 * few control points visits only the points inside their support. Bernstein axes have one bucket.
 */
export class PointBuckets {
  readonly dims: [number, number, number];
  /** Bucket b holds order[start[b] .. start[b+1]). */
  readonly start: Int32Array;
  readonly order: Int32Array;

  constructor(bases: readonly AxisBasis[], local: Float64Array, moving: Uint8Array) {
    const [bx, by, bz] = bases;
    const dims: [number, number, number] = this.dims = [bx.bucketCount, by.bucketCount, bz.bucketCount];
    const n = moving.length;
    const bucketOf = new Int32Array(n);
    const counts = new Int32Array(dims[0] * dims[1] * dims[2] + 1);
    let total = 0;
    for (let p = 0; p < n; p++) {
      if (!moving[p]) { bucketOf[p] = -1; continue; }
      const id = cellOf(bases, dims, local, p);
      bucketOf[p] = id;
      counts[id + 1]++;
      total++;
    }
    for (let i = 1; i < counts.length; i++) counts[i] += counts[i - 1];
    this.start = counts.slice();
    const fill = counts;
    this.order = new Int32Array(total);
    for (let p = 0; p < n; p++) {
      const id = bucketOf[p];
      if (id >= 0) this.order[fill[id]++] = p;
    }
  }

  /**
   * Marks, in `marked` (one byte per bucket), the buckets whose points any of the given control
   * points (as i,j,k triples) can influence.
   */
  markSupport(bases: readonly AxisBasis[], nodes: ArrayLike<number>, nodeCount: number, marked: Uint8Array): void {
    const [, dy, dz] = this.dims;
    const ranges = bases.map((basis, axis) => {
      const offset = -basis.bucketOffset;
      const lists: number[][] = [];
      for (let q = 0; q < basis.n; q++) lists.push([]);
      for (let b = 0; b < this.dims[axis]; b++) {
        for (const q of basis.nodesOfBucket(b + offset)) lists[q].push(b);
      }
      return lists;
    });
    for (let e = 0; e < nodeCount; e++) {
      const xs = ranges[0][nodes[3 * e]], ys = ranges[1][nodes[3 * e + 1]], zs = ranges[2][nodes[3 * e + 2]];
      for (const a of xs) for (const b of ys) for (const c of zs) marked[(a * dy + b) * dz + c] = 1;
    }
  }

  get bucketCount(): number {
    return this.dims[0] * this.dims[1] * this.dims[2];
  }
}
