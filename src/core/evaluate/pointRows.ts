import type { PointBuckets } from '../pointBuckets.js';
import type { TensorContractor } from '../wasm/tensorLayout.js';
import type { BoundPoints } from './boundPoints.js';

/** Points per kernel call: big enough to amortise the call, small enough to stay in cache. */
export const GROUP_CHUNK = 1024;

/**
 * The tensor kernels (wasm or twin), holding a bound point set as point rows: loaded once, on the
 * first evaluation, and kept in the kernels' memory (copied there: nothing here refers to the
 * binding's arrays). Row r holds the r-th moving point of the group order — index order when every
 * axis is Bernstein, the bucket order otherwise — with its local coordinates, rest position and
 * index; the float32 positions hold the rest positions of the points the lattice does not move
 * (finish never writes those), and so do the rows32 triples after the rows (for the gather, with
 * pointMap = the inverse of the order).
 */
export class PointRows {
  private stillPoints = new Int32Array(0);
  private scaleRows: Float64Array | undefined;
  private loaded = false;

  constructor(private kernels: TensorContractor | null) {}

  /** The kernels with room for a group of the bound shape (and the rows loaded, once). */
  ready(points: BoundPoints, buckets: PointBuckets | undefined): TensorContractor {
    const K = this.group(points);
    if (this.loaded) return K;
    const N = points.count, moving = points.moving;
    let order: Int32Array;
    if (points.globalOnly) {
      let n = 0;
      for (let p = 0; p < N; p++) n += moving[p];
      order = new Int32Array(n);
      for (let p = 0, r = 0; p < N; p++) if (moving[p]) order[r++] = p;
    } else {
      order = buckets!.order;
    }
    const still = this.stillPoints = new Int32Array(N - order.length);
    for (let p = 0, e = 0; p < N; p++) if (!moving[p]) still[e++] = p;
    K.reservePoints(order.length, N);
    this.group(points);
    const S = K.pointStride, C = K.pointCoords, R = K.pointRest, I = K.pointIndex, P32 = K.positions32;
    const local = points.local, rest = points.rest;
    for (let r = 0; r < order.length; r++) {
      const p = order[r], p3 = 3 * p;
      C[r] = local[p3]; C[S + r] = local[p3 + 1]; C[2 * S + r] = local[p3 + 2];
      R[r] = rest[p3]; R[S + r] = rest[p3 + 1]; R[2 * S + r] = rest[p3 + 2];
      I[r] = p;
    }
    for (let e = 0; e < still.length; e++) {
      const p3 = 3 * still[e];
      P32[p3] = rest[p3]; P32[p3 + 1] = rest[p3 + 1]; P32[p3 + 2] = rest[p3 + 2];
    }
    const scale = points.scale;
    this.scaleRows = scale && Float64Array.from(order, (p) => scale[p]);
    // for the gather: target i reads rows32 triple map[i]; the still points' triples follow the rows
    const map = K.pointMap, R32 = K.rows32, moved = order.length;
    for (let r = 0; r < moved; r++) map[order[r]] = r;
    for (let e = 0; e < still.length; e++) {
      const p = still[e], p3 = 3 * p, o = 3 * (moved + e);
      map[p] = moved + e;
      R32[o] = rest[p3]; R32[o + 1] = rest[p3 + 1]; R32[o + 2] = rest[p3 + 2];
    }
    this.loaded = true;
    return K;
  }

  /** A scaled binding's c per row (row order: read in sequence, not scattered), set with the rows. */
  get scale(): Float64Array | undefined {
    return this.scaleRows;
  }

  /** Points the lattice does not move (in no group), set with the rows. */
  get still(): Int32Array {
    return this.stillPoints;
  }

  /** The kernels with room for one group (views may have moved: callers re-read them). */
  group(points: BoundPoints): TensorContractor {
    if (!this.kernels) throw new RangeError('PointRows: used after dispose()');
    const [bx, by, bz] = points.field.bases;
    return this.kernels.reserve(GROUP_CHUNK, bx.m, by.m, bz.m, true);
  }

  /** Frees the kernels' memory. */
  dispose(): void {
    this.kernels?.dispose();
    this.kernels = null;
    this.stillPoints = new Int32Array(0);
    this.loaded = false;
  }
}
