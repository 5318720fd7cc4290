import { FfdError } from './errors.js';
import { determinant, fromColumns, invert, transformVec3 } from './mat3.js';
import type { Vec3 } from './types.js';

/** A parallelepiped: origin X0 and edge vectors S, T, U. */
export interface Frame {
  origin: Vec3;
  axes: [Vec3, Vec3, Vec3];
}

/** The frame's edge vectors as the columns of a row-major 3×3 matrix (local → world, less the origin). */
function axesMatrix(frame: Frame): Float64Array {
  const [S, T, U] = frame.axes;
  return fromColumns(new Float64Array(9), S, T, U);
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
  if (!(Math.abs(determinant(fromColumns(new Float64Array(9), s, t, u))) > 1e-12)) {
    throw new FfdError('lattice frame: the axes are degenerate (zero volume); S, T and U must be independent');
  }
}

/** v / |v| (|v| by hypot, so it does not overflow), or null for a zero vector. */
function normalized(v: Vec3): Vec3 | null {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 0 && Number.isFinite(length) ? [v[0] / length, v[1] / length, v[2] / length] : null;
}

/**
 * The dual basis of the frame: the inverse of the matrix with columns S, T, U, whose rows are
 * (T×U)/V, (U×S)/V, (S×T)/V with V = S·(T×U) — the seed's cross-product formulas with the
 * divisions done once. s = row0·(X−X0) and so on. Returned as a 3×3 row-major array; it is also
 * ∂(s,t,u)/∂X, which the Jacobian needs.
 */
export function dualRows(frame: Frame): Float64Array {
  const m = axesMatrix(frame);
  // Each axis (column) scaled by a power of two (exact), so that the determinant of frames at 1e-150 or
  // 1e150, or of very thin ones, neither under- nor overflows; M = A·D gives M⁻¹ = D⁻¹·A⁻¹ (rows scaled
  // back). Every term of the adjugate and determinant scales by the same powers, so at ordinary scales
  // the result is bit for bit the unscaled inverse.
  const k = [1, 1, 1];
  for (let c = 0; c < 3; c++) {
    const max = Math.max(Math.abs(m[c]), Math.abs(m[3 + c]), Math.abs(m[6 + c]));
    if (max > 0 && Number.isFinite(max)) k[c] = 2 ** -Math.ceil(Math.log2(max));
    for (let r = 0; r < 3; r++) m[3 * r + c] *= k[c];
  }
  if (!invert(m, m)) throw new FfdError('lattice frame: the axes are degenerate (zero volume); S, T and U must be independent');
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[3 * c + r] *= k[c];
  return m;
}

export function worldToLocal(frame: Frame, p: Vec3): Vec3 {
  const o = frame.origin;
  return transformVec3([0, 0, 0] as Vec3, dualRows(frame), [p[0] - o[0], p[1] - o[1], p[2] - o[2]]);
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
  return determinant(axesMatrix(frame));
}
