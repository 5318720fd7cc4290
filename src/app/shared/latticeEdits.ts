import {
  Lattice, localToWorld, resampleLattice, worldToLocal,
  type BasisKind, type Frame, type OutsideMode, type Vec3,
} from '../../core/index.js';
import { mirrorIndex } from './selection.js';
import { legalBases } from './shapeChange.js';
import { selfMirrored, shapedMirrorIndex, shapedMirrorPoint } from './shapedMirror.js';

/**
 * Pure lattice edits: what the point editor, structure edits and undo do to a lattice. Each returns a new
 * Lattice or mutates the given live lattice in place (documented per function); none touches three.js
 * objects, so all are testable in node.
 */

export type Axis = 0 | 1 | 2;

/** Column-major 4x4 (three.js Matrix4.elements layout) applied to a point. */
export function applyMatrixToPoint(m: ArrayLike<number>, p: ArrayLike<number>, out: number[] | Float64Array, o = 0): void {
  const x = p[0]!, y = p[1]!, z = p[2]!;
  const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]! || 1;
  out[o] = (m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w;
  out[o + 1] = (m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w;
  out[o + 2] = (m[2]! * x + m[6]! * y + m[10]! * z + m[14]!) / w;
}

/** Points of `indices`, flat 3*n. */
export function gatherPoints(lattice: Lattice, indices: readonly number[]): Float64Array {
  const out = new Float64Array(3 * indices.length);
  indices.forEach((idx, n) => {
    out[3 * n] = lattice.points[3 * idx]!;
    out[3 * n + 1] = lattice.points[3 * idx + 1]!;
    out[3 * n + 2] = lattice.points[3 * idx + 2]!;
  });
  return out;
}

/** Mirror of a world point through the frame's middle plane on `axis` (local coordinate c -> 1 - c). */
export function mirrorPoint(frame: Frame, p: Vec3, axis: Axis): Vec3 {
  const stu = worldToLocal(frame, p);
  stu[axis] = 1 - stu[axis];
  return localToWorld(frame, stu);
}

/**
 * After the points in `indices` were edited, sets each counterpart (i <-> n-1-i on `axis`) to the mirror of
 * its edited partner. Counterparts that are themselves in `indices` are left as edited (the user moved both);
 * points on the middle plane are their own counterpart and are left as edited. On a cylinder or sphere the
 * mirror is θ ↦ −θ on the same ring and layer whatever `axis` says (shapedMirror.ts); the axis ring and the
 * poles lie in its plane and are left as edited. Mutates `lattice`. Returns the counterpart indices written.
 */
export function applyMirror(lattice: Lattice, indices: readonly number[], axis: Axis): number[] {
  const edited = new Set(indices);
  const written: number[] = [];
  const shaped = lattice.shape.kind !== 'box', inPlane = selfMirrored(lattice);
  for (const idx of indices) {
    if (inPlane.has(idx)) continue;
    const m = shaped ? shapedMirrorIndex(lattice, idx) : mirrorIndex(lattice.counts, idx, axis);
    if (m === idx || edited.has(m)) continue;
    const p = lattice.getPoint(idx);
    lattice.setPoint(m, shaped ? shapedMirrorPoint(lattice, p) : mirrorPoint(lattice.frame, p, axis));
    written.push(m);
  }
  return written;
}

/**
 * Sets the points `indices` to `start` (their positions when the drag began) transformed by `matrix`
 * (column-major 4x4), then mirrors if asked. Mutates `lattice`. Returns every index it wrote.
 */
export function transformPoints(
  lattice: Lattice, indices: readonly number[], start: ArrayLike<number>, matrix: ArrayLike<number>, mirrorAxis: Axis | null,
): number[] {
  const p: number[] = [0, 0, 0];
  const src: number[] = [0, 0, 0];
  indices.forEach((idx, n) => {
    src[0] = start[3 * n]!;
    src[1] = start[3 * n + 1]!;
    src[2] = start[3 * n + 2]!;
    applyMatrixToPoint(matrix, src, p);
    lattice.setPoint(idx, [p[0]!, p[1]!, p[2]!]);
  });
  const mirrored = mirrorAxis === null ? [] : applyMirror(lattice, indices, mirrorAxis);
  return [...indices, ...mirrored];
}

/** Sets the points `indices` to `positions` (flat 3*n), then mirrors if asked. Mutates `lattice`. Returns every index written. */
export function setPoints(lattice: Lattice, indices: readonly number[], positions: ArrayLike<number>, mirrorAxis: Axis | null = null): number[] {
  indices.forEach((idx, n) => lattice.setPoint(idx, [positions[3 * n]!, positions[3 * n + 1]!, positions[3 * n + 2]!]));
  const mirrored = mirrorAxis === null ? [] : applyMirror(lattice, indices, mirrorAxis);
  return [...indices, ...mirrored];
}

/** Moves `indices` by `delta` (world), then mirrors if asked. Mutates `lattice`. Returns every index written. */
export function moveControlPoints(lattice: Lattice, indices: readonly number[], delta: Vec3, mirrorAxis: Axis | null = null): number[] {
  for (const idx of indices) {
    const p = lattice.getPoint(idx);
    lattice.setPoint(idx, [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
  }
  const mirrored = mirrorAxis === null ? [] : applyMirror(lattice, indices, mirrorAxis);
  return [...indices, ...mirrored];
}

/** Centroid of the given points (world), or null for none. */
export function centroid(lattice: Lattice, indices: readonly number[]): Vec3 | null {
  if (indices.length === 0) return null;
  let x = 0, y = 0, z = 0;
  for (const idx of indices) {
    x += lattice.points[3 * idx]!;
    y += lattice.points[3 * idx + 1]!;
    z += lattice.points[3 * idx + 2]!;
  }
  const n = indices.length;
  return [x / n, y / n, z / n];
}

/** New lattice with other counts, same deformation (core resample). */
export function changeResolution(lattice: Lattice, counts: Vec3): Lattice {
  return resampleLattice(lattice, counts);
}

/** New lattice with another basis on one axis (or all), same deformation as far as the basis can express it. */
export function changeBasis(lattice: Lattice, basis: BasisKind, axis: Axis | 'all'): Lattice {
  let b: [BasisKind, BasisKind, BasisKind] = [...lattice.basis];
  // 'all' on a cylinder or sphere: the axes whose basis the shape fixes keep theirs
  if (axis === 'all') b = legalBases(lattice.shape, [basis, basis, basis], lattice.basis);
  else b[axis] = basis;
  return resampleLattice(lattice, [...lattice.counts], b);
}

export function changeOutside(lattice: Lattice, outside: OutsideMode): Lattice {
  if (outside !== 'falloff' || lattice.falloff) return lattice.with({ outside });
  return lattice.with({ outside, falloff: { distance: defaultFalloffDistance(lattice), curve: 'smooth' } });
}

/** The falloff distance a lattice switched to outside 'falloff' starts with: a quarter of its shortest edge. */
export function defaultFalloffDistance(lattice: Lattice): number {
  const edge = Math.min(...lattice.frame.axes.map((a) => Math.hypot(a[0], a[1], a[2])));
  return 0.25 * edge;
}

/** The box of `lattice` grown by `distance` along each axis (the falloff shell): origin and edge vectors. */
export function grownFrame(lattice: Lattice, distance: number): { origin: Vec3; axes: [Vec3, Vec3, Vec3] } {
  const axes = lattice.frame.axes.map((a) => {
    const k = 2 * distance / Math.hypot(a[0], a[1], a[2]);
    return [a[0] * (1 + k), a[1] * (1 + k), a[2] * (1 + k)] as Vec3;
  }) as [Vec3, Vec3, Vec3];
  const origin = [...lattice.frame.origin] as Vec3;
  lattice.frame.axes.forEach((a, i) => { for (let c = 0; c < 3; c++) origin[c]! -= (axes[i]![c]! - a[c]!) / 2; });
  return { origin, axes };
}

/** A copy with every point back on the regular rest grid. */
export function resetLattice(lattice: Lattice): Lattice {
  const l = lattice.clone();
  l.reset();
  return l;
}

/**
 * "Edit rest lattice" (3ds Max Set Volume): moves the whole lattice, frame and points, by an affine matrix
 * (column-major 4x4). The model is rebound to the result, so it stays where it is while the lattice moves.
 */
export function transformWholeLattice(lattice: Lattice, matrix: ArrayLike<number>): Lattice {
  const o: number[] = [0, 0, 0];
  applyMatrixToPoint(matrix, lattice.frame.origin, o);
  const axes = lattice.frame.axes.map((a) => {
    const m = matrix;
    return [
      m[0]! * a[0] + m[4]! * a[1] + m[8]! * a[2],
      m[1]! * a[0] + m[5]! * a[1] + m[9]! * a[2],
      m[2]! * a[0] + m[6]! * a[1] + m[10]! * a[2],
    ] as Vec3;
  }) as [Vec3, Vec3, Vec3];
  const points = new Float64Array(lattice.points.length);
  const src: number[] = [0, 0, 0];
  for (let i = 0; i < lattice.count; i++) {
    src[0] = lattice.points[3 * i]!;
    src[1] = lattice.points[3 * i + 1]!;
    src[2] = lattice.points[3 * i + 2]!;
    applyMatrixToPoint(matrix, src, points, 3 * i);
  }
  return lattice.with({ frame: { origin: [o[0]!, o[1]!, o[2]!], axes }, points });
}

/** Copies control points from `from` into `into` (same counts); returns the indices that differ. */
export function copyPoints(into: Lattice, from: Lattice): number[] {
  const changed: number[] = [];
  for (let i = 0; i < into.count; i++) {
    const a = 3 * i;
    if (into.points[a] !== from.points[a] || into.points[a + 1] !== from.points[a + 1] || into.points[a + 2] !== from.points[a + 2]) {
      into.setPoint(i, [from.points[a]!, from.points[a + 1]!, from.points[a + 2]!]);
      changed.push(i);
    }
  }
  return changed;
}

/**
 * The general point transform (modal, gizmo, drag): sets each of `indices` from `start` (flat xyz of ALL
 * points at the drag's start) to `start + w * (M(start) - start)`, w = `weights[idx]` (1 without weights;
 * w = 1 writes M(start) exactly). With `individualPivot` (the shared pivot M was built about) each point
 * instead gets the translation the pivot gets, i.e. M applied about the point itself: rotate/scale about
 * each point's own position (a no-op for single points), grab unchanged. Mutates `lattice`; returns every
 * index written (indices, then mirror counterparts).
 */
export function transformWeighted(
  lattice: Lattice, indices: readonly number[], start: ArrayLike<number>, matrix: ArrayLike<number>,
  options: {
    weights?: ArrayLike<number> | null; individualPivot?: Vec3 | null; mirrorAxis?: Axis | null;
    /** The transform at strength w (Blender's proportional rotate/scale); without it, a blend of start and M(start). */
    atWeight?: ((w: number) => ArrayLike<number>) | null;
  } = {},
): number[] {
  const { weights = null, individualPivot = null, mirrorAxis = null, atWeight = null } = options;
  const partial = new Map<number, ArrayLike<number>>();
  const src: number[] = [0, 0, 0];
  const p: number[] = [0, 0, 0];
  let tx = 0, ty = 0, tz = 0;
  if (individualPivot) {
    applyMatrixToPoint(matrix, individualPivot, p);
    tx = p[0]! - individualPivot[0]; ty = p[1]! - individualPivot[1]; tz = p[2]! - individualPivot[2];
  }
  for (const idx of indices) {
    src[0] = start[3 * idx]!;
    src[1] = start[3 * idx + 1]!;
    src[2] = start[3 * idx + 2]!;
    if (individualPivot) { p[0] = src[0] + tx; p[1] = src[1] + ty; p[2] = src[2] + tz; }
    else applyMatrixToPoint(matrix, src, p);
    const w = weights ? weights[idx]! : 1;
    if (w !== 1 && atWeight && !individualPivot) {
      let m = partial.get(w);
      if (!m) partial.set(w, m = atWeight(w));
      applyMatrixToPoint(m, src, p);
      lattice.setPoint(idx, [p[0]!, p[1]!, p[2]!]);
    } else if (w === 1) lattice.setPoint(idx, [p[0]!, p[1]!, p[2]!]);
    else lattice.setPoint(idx, [src[0] + w * (p[0]! - src[0]), src[1] + w * (p[1]! - src[1]), src[2] + w * (p[2]! - src[2])]);
  }
  const mirrored = mirrorAxis === null ? [] : applyMirror(lattice, indices, mirrorAxis);
  return [...indices, ...mirrored];
}

/** Largest coordinate difference between the lattice's points `indices` and `start` (flat xyz of all points). */
export function maxChange(lattice: Lattice, indices: readonly number[], start: ArrayLike<number>): number {
  let m = 0;
  for (const i of indices) {
    for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(lattice.points[3 * i + c]! - start[3 * i + c]!));
  }
  return m;
}

/** Rest positions of all points, flat xyz (proportional editing measures distances here). */
export function restPositions(lattice: Lattice): Float64Array {
  const out = new Float64Array(3 * lattice.count);
  for (let i = 0; i < lattice.count; i++) out.set(lattice.restPoint(i), 3 * i);
  return out;
}
