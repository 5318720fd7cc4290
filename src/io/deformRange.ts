// Keeping the deformation inside float64's range. A lattice or a model near ±1.7e308 overflows in
// the differences the evaluation takes (P − P⁰, X − X0), not in the answer: the FFD commutes with
// a uniform scale, so such inputs are evaluated scaled down by a power of two (exact) and the result
// scaled back. What still overflows is refused with a message naming it, never written as NaN/Inf.
import { FfdError } from '../core/errors.js';
import { Lattice } from '../core/lattice.js';
import { type Frame } from '../core/frame.js';

/**
 * Inputs up to 2^HEADROOM_EXPONENT in magnitude are evaluated as they are: a difference of two of
 * them, a weighted sum of such differences (Catmull–Rom weights sum to at most ~1.25³ in absolute
 * value) and the point plus that sum all stay below 2^1024.
 */
const HEADROOM_EXPONENT = 1018;

/** The power of two to divide the problem by (1 when nothing is near the end of the range). */
export function rangeScale(lattice: Lattice, positions: Float64Array): number {
  let largest = 0;
  const { origin, axes } = lattice.frame;
  for (let c = 0; c < 3; c++) {
    largest = Math.max(largest, Math.abs(origin[c]) + Math.abs(axes[0][c]) + Math.abs(axes[1][c]) + Math.abs(axes[2][c]));
  }
  const points = lattice.points;
  for (let i = 0; i < points.length; i++) largest = Math.max(largest, Math.abs(points[i]));
  for (let i = 0; i < positions.length; i++) largest = Math.max(largest, Math.abs(positions[i]));
  if (!Number.isFinite(largest)) {
    // |origin| + |S| + |T| + |U| itself may overflow: scale by the most there is room for.
    return 2 ** 16;
  }
  const exponent = Math.ceil(Math.log2(largest));
  return exponent > HEADROOM_EXPONENT ? 2 ** (exponent - HEADROOM_EXPONENT) : 1;
}

/** The lattice with frame and control points divided by `factor` (a power of two: exact). */
export function scaledLattice(lattice: Lattice, factor: number): Lattice {
  if (factor === 1) return lattice;
  const scale = (v: readonly number[]): [number, number, number] => [v[0] / factor, v[1] / factor, v[2] / factor];
  const frame: Frame = { origin: scale(lattice.frame.origin), axes: [scale(lattice.frame.axes[0]), scale(lattice.frame.axes[1]), scale(lattice.frame.axes[2])] };
  const points = new Float64Array(lattice.points.length);
  for (let i = 0; i < points.length; i++) points[i] = lattice.points[i] / factor;
  return new Lattice({ frame, counts: lattice.counts, basis: lattice.basis, outside: lattice.outside,
    falloff: lattice.falloff && { distance: lattice.falloff.distance / factor, curve: lattice.falloff.curve }, points, shape: lattice.shape });
}

/**
 * In extend mode every vertex is moved, so each needs finite lattice coordinates: a vertex far
 * from a very thin lattice (1e-300 thick) has s, t or u past 1.7e308.
 */
export function checkLocalCoordinates(lattice: Lattice, local: Float64Array): void {
  // keep (and falloff, whose distance is finite): a vertex that far is outside and stays put
  if (lattice.outside !== 'extend') return;
  for (let i = 0; i < local.length; i++) {
    if (!Number.isFinite(local[i])) {
      throw new FfdError(`vertex ${Math.floor(i / 3) + 1}: its lattice coordinate ${'stu'[i % 3]} overflows float64 `
        + '(the lattice is too thin, or the vertex too far from it, for outside: "extend")');
    }
  }
}

/** Refuses a deformed coordinate that left float64's range. */
export function checkFinitePositions(values: Float64Array): void {
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) {
      throw new FfdError(`vertex ${Math.floor(i / 3) + 1}: its deformed position overflows float64 `
        + '(the control points move it past ±1.8e308)');
    }
  }
}
