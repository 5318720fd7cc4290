import type { DeformTarget, OutputArray } from '../deformTarget.js';
import { cellOf, type PointBuckets } from '../pointBuckets.js';
import type { CubicKind, TensorContractor } from '../wasm/tensorLayout.js';
import type { BoundPoints } from './boundPoints.js';
import { writeDerived, writeRest } from './derived.js';
import { scalePositions } from './pointScale.js';
import { GROUP_CHUNK, type PointRows } from './pointRows.js';

/**
 * Full evaluation of every bound point from the displacements `disp` (3 per control point). Points
 * are contracted in groups that share one node block (all points when every axis is Bernstein; one
 * bucket per group otherwise) by the tensor kernels, which hold the points as rows in group order
 * (PointRows): a chunk's coordinates are a row offset, and on float32 targets the positions are
 * finished in the kernel (scattered by index, or in row order and gathered once, for the bucket
 * order) and copied into the target once, from the float32 contraction (the result is rounded to
 * float32 anyway). `jacobians` (all-Bernstein or shaped lattices with normals or det J) receives J per point
 * for the drag path. `buckets` is needed unless every axis is Bernstein.
 */
export function evaluateAll(points: BoundPoints, rows: PointRows, buckets: PointBuckets | undefined,
  jacobians: Float32Array | undefined, disp: Float64Array, target: DeformTarget): void {
  const needJ = !!(target.normals || target.detJ);
  const K = rows.ready(points, buckets);
  const direct = target.positions instanceof Float32Array;
  const gathered = direct && !points.globalOnly;
  const still = rows.still;
  for (let e = 0; e < still.length; e++) writeRest(points, still[e], target, !direct, jacobians);
  if (points.globalOnly) {
    loadBlock(K, points, disp, -1, direct);
    contractRows(K, points, jacobians, target, 0, points.count - still.length, needJ, direct, false, direct, rows.scale);
  } else {
    const b = buckets!;
    for (let g = 0; g < b.bucketCount; g++) {
      const a = b.start[g], z = b.start[g + 1];
      // jacobians: a shaped lattice's drag path keeps J too (undefined for a box with a local axis)
      if (z > a) { loadBlock(K, points, disp, b.order[a], direct); contractRows(K, points, jacobians, target, a, z, needJ, direct, gathered, direct, rows.scale); }
    }
  }
  if (direct) {
    if (gathered) K.gather(points.count);
    const P32 = K.positions32, n = 3 * points.count;
    target.positions.set(P32.length === n ? P32 : P32.subarray(0, n));
  }
  // the kernels write X + D; a scaled binding moves each point by c·D instead (finishHere already did)
  if (points.scale && direct) scalePositions(points.rest, points.scale, K.pointIndex, 0, points.count - still.length, target.positions);
}

/**
 * Evaluation of rows from..to of the bucket order only (a local-support lattice's incremental
 * path), in float64, straight into the target; the range is split at bucket boundaries.
 */
export function evaluateRows(points: BoundPoints, rows: PointRows, buckets: PointBuckets, disp: Float64Array,
  target: DeformTarget, from: number, to: number): void {
  const needJ = !!(target.normals || target.detJ);
  const K = rows.ready(points, buckets);
  const order = buckets.order, bases = points.field.bases, dims = buckets.dims, local = points.local;
  let a = from;
  while (a < to) {
    const p0 = order[a];
    const bucket = cellOf(bases, dims, local, p0);
    let z = a + 1;
    while (z < to && cellOf(bases, dims, local, order[z]) === bucket) z++;
    loadBlock(K, points, disp, p0, false);
    contractRows(K, points, undefined, target, a, z, needJ, false, false, false, rows.scale);
    a = z;
  }
}

/**
 * Copies the node block of the group containing point `p` (or the whole grid, when every axis is
 * Bernstein and p is −1) into the kernel's block: block[((a·my + b)·mz + c)·3 + comp]
 * (into block32, rounded, when `f32`).
 */
function loadBlock(K: TensorContractor, points: BoundPoints, disp: Float64Array, p: number, f32: boolean): void {
  if (p < 0) { (f32 ? K.block32 : K.block).set(disp); return; }
  const f = points.field, local = points.local;
  const [bx, by, bz] = f.bases;
  bx.eval(local[3 * p], f.ix, f.wx, null);
  by.eval(local[3 * p + 1], f.iy, f.wy, null);
  bz.eval(local[3 * p + 2], f.iz, f.wz, null);
  const block = f32 ? K.block32 : K.block, ny = f.ny, nz = f.nz;
  let o = 0;
  for (let a = 0; a < bx.m; a++) for (let b = 0; b < by.m; b++) for (let c = 0; c < bz.m; c++) {
    const q = 3 * ((f.ix[a] * ny + f.iy[b]) * nz + f.iz[c]);
    block[o++] = disp[q]; block[o++] = disp[q + 1]; block[o++] = disp[q + 2];
  }
}

/**
 * Contracts point rows from..to (one group) against the loaded block, in chunks of GROUP_CHUNK:
 * cubic axes get their weights in the kernel from the rows' coordinates in place, others from
 * AxisBasis; positions are finished in the kernel (`direct`: scattered into its float32 copy of
 * the target, or, `gathered`, into float32 rows in row order) or here into the target. With
 * `f32` (direct) the weights are rounded into float32 rows and the contraction runs in float32
 * (8 points per SIMD iteration instead of 4).
 */
function contractRows(K: TensorContractor, points: BoundPoints, jacobians: Float32Array | undefined, target: DeformTarget,
  from: number, to: number, needJ: boolean, direct: boolean, gathered: boolean, f32: boolean, rowScale: Float64Array | undefined): void {
  const bases = points.field.bases, kinds = points.cubicKinds;
  const mx = bases[0].m, my = bases[1].m, mz = bases[2].m;
  for (let a = from; a < to; a += GROUP_CHUNK) {
    const P = Math.min(GROUP_CHUNK, to - a);
    for (let axis = 0; axis < 3; axis++) {
      const kind = kinds[axis], basis = bases[axis];
      if (kind >= 0) {
        if (f32) K.cubicWeightsFrom32(axis, kind as CubicKind, a, P, basis.scale, needJ);
        else K.cubicWeightsFrom(axis, kind as CubicKind, a, P, basis.scale, needJ);
        continue;
      }
      if (f32 && basis.kind === 'bernstein' && !needJ) { K.bernsteinWeightsFrom32(axis, a, P, basis.n); continue; }
      const W = axis === 0 ? K.wx : axis === 1 ? K.wy : K.wz;
      const D = needJ ? (axis === 0 ? K.dx : axis === 1 ? K.dy : K.dz) : null;
      const C = K.pointCoords, row = axis * K.pointStride + a, stride = K.stride;
      for (let e = 0; e < P; e++) basis.evalStrided(C[row + e], W, D, e, stride);
      if (f32) K.weightsTo32(axis, basis.m, P, needJ);
    }
    if (f32) {
      if (needJ) K.contractWithDerivatives32(P, mx, my, mz);
      else K.contract32(P, mx, my, mz);
      if (gathered) K.finishRows32(a, P);
      else K.finish32(a, P);
      if (needJ) writeDerived(points, K.out32, K.stride, K.pointIndex, a, P, jacobians, target, K.pointRest, K.pointStride);
      continue;
    }
    if (needJ) K.contractWithDerivatives(P, mx, my, mz);
    else K.contract(P, mx, my, mz);
    if (gathered) K.finishRows(a, P);
    else if (direct) K.finish(a, P);
    else finishHere(K, a, P, target.positions, rowScale);
    if (needJ) writeDerived(points, K.out, K.stride, K.pointIndex, a, P, jacobians, target, K.pointRest, K.pointStride);
  }
}

/**
 * The JS form of the kernel's `finish`, into any target (float64 targets, partial evaluations): X + D,
 * or X + c·D with a binding's scale c per row (here, in row order, rather than a second pass reading
 * the rest points and c again in scattered order: that made a B-spline drag at 1M 20–55 % slower).
 */
function finishHere(K: TensorContractor, from: number, P: number, pos: OutputArray, rowScale: Float64Array | undefined): void {
  const out = K.out, st = K.stride, R = K.pointRest, S = K.pointStride, I = K.pointIndex;
  if (rowScale) {
    for (let e = 0; e < P; e++) {
      const r = from + e, p3 = 3 * I[r], c = rowScale[r];
      pos[p3] = R[r] + c * out[e]; pos[p3 + 1] = R[S + r] + c * out[st + e]; pos[p3 + 2] = R[2 * S + r] + c * out[2 * st + e];
    }
    return;
  }
  for (let e = 0; e < P; e++) {
    const r = from + e, p3 = 3 * I[r];
    pos[p3] = R[r] + out[e]; pos[p3 + 1] = R[S + r] + out[st + e]; pos[p3 + 2] = R[2 * S + r] + out[2 * st + e];
  }
}
