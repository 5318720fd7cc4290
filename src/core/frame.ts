import { FfdError } from './errors.js';
import type { Vec3 } from './types.js';

/** A parallelepiped: origin X0 and edge vectors S, T, U. */
export interface Frame {
  origin: Vec3;
  axes: [Vec3, Vec3, Vec3];
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function isVec3(v: unknown): v is Vec3 {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

/** Refuses frames that cannot give local coordinates: non-finite numbers, or (near) zero volume. */
export function validateFrame(frame: Frame): void {
  if (!frame || !isVec3(frame.origin)) throw new FfdError('lattice frame: origin must be three finite numbers');
  if (!Array.isArray(frame.axes) || frame.axes.length !== 3) throw new FfdError('lattice frame: axes must be three vectors');
  frame.axes.forEach((a, i) => {
    if (!isVec3(a)) throw new FfdError(`lattice frame: axis ${'STU'[i]} must be three finite numbers`);
  });
  // Relative test, on unit axes: the volume of |S|·|T|·|U| over- or underflows at scales such
  // as 1e150 or 1e-150 although the frame is fine there.
  const unit = frame.axes.map(normalized);
  if (unit.some((a) => a === null)) throw new FfdError('lattice frame: an axis has zero length; S, T and U must be independent');
  const [s, t, u] = unit as Vec3[];
  if (!(Math.abs(dot(cross(s, t), u)) > 1e-12)) {
    throw new FfdError('lattice frame: the axes are degenerate (zero volume); S, T and U must be independent');
  }
}

/** v / |v| (|v| by hypot, so it does not overflow), or null for a zero vector. */
function normalized(v: Vec3): Vec3 | null {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 0 && Number.isFinite(length) ? [v[0] / length, v[1] / length, v[2] / length] : null;
}

/**
 * The dual basis of the frame: rows (T×U)/((T×U)·S), (S×U)/((S×U)·T), (S×T)/((S×T)·U).
 * s = row0·(X−X0) and so on: the seed's cross-product formulas with the divisions done once.
 * Returned as a 3×3 row-major array; it is also ∂(s,t,u)/∂X, which the Jacobian needs.
 */
export function dualRows(frame: Frame): Float64Array {
  const [S, T, U] = frame.axes;
  const tu = cross(T, U);
  const su = cross(S, U);
  const st = cross(S, T);
  const a = dot(tu, S);
  const b = dot(su, T);
  const c = dot(st, U);
  return new Float64Array([tu[0] / a, tu[1] / a, tu[2] / a, su[0] / b, su[1] / b, su[2] / b, st[0] / c, st[1] / c, st[2] / c]);
}

export function worldToLocal(frame: Frame, p: Vec3): Vec3 {
  const m = dualRows(frame);
  const x = p[0] - frame.origin[0];
  const y = p[1] - frame.origin[1];
  const z = p[2] - frame.origin[2];
  return [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z];
}

export function localToWorld(frame: Frame, stu: Vec3): Vec3 {
  const [S, T, U] = frame.axes;
  const o = frame.origin;
  return [
    o[0] + stu[0] * S[0] + stu[1] * T[0] + stu[2] * U[0],
    o[1] + stu[0] * S[1] + stu[1] * T[1] + stu[2] * U[1],
    o[2] + stu[0] * S[2] + stu[1] * T[2] + stu[2] * U[2],
  ];
}

export function cloneFrame(frame: Frame): Frame {
  return { origin: [...frame.origin], axes: [[...frame.axes[0]], [...frame.axes[1]], [...frame.axes[2]]] };
}

/** Volume of the parallelepiped, (S×T)·U. */
export function frameVolume(frame: Frame): number {
  return dot(cross(frame.axes[0], frame.axes[1]), frame.axes[2]);
}
