import { isPeriodic, type AxisBases, type Lattice, type LatticeShape, type LatticeShapeKind, type Vec3 } from '../../core/index.js';

/** A ring of fewer points than this draws as a polygon, not a circle: a box turned shaped gets at least this many around. */
export const SHAPED_MIN_AROUND = 8;

/**
 * `wanted` bases made legal for `shape` (see core/shape/latticeShape.ts shapeBases): a full turn's
 * angular axis (j) is the periodic B-spline, and a solid shape's radial axis (i) and a sphere's polar
 * axis (k) must pass through the collapsed rings, so a B-spline asked for there becomes `fallback`'s
 * basis on that axis (Bernstein where that is a B-spline too). A box takes any.
 */
export function legalBases(shape: LatticeShape, wanted: AxisBases, fallback: AxisBases): AxisBases {
  if (shape.kind === 'box') return [...wanted];
  const out: AxisBases = [...wanted];
  const keep = (a: 0 | 2) => { if (out[a] === 'bspline') out[a] = fallback[a] === 'bspline' ? 'bernstein' : fallback[a]; };
  if (isPeriodic(shape)) out[1] = 'bspline';
  if (shape.inner === 0) keep(0);
  if (shape.kind === 'sphere') keep(2);
  return out;
}

/**
 * Counts and bases for re-fitting `lattice` as a `kind` lattice (the editor's shape choice, a full turn
 * when shaped): counts stay, but a box becoming a cylinder or sphere gets at least SHAPED_MIN_AROUND
 * points around (j); bases stay where the shape allows (legalBases).
 */
export function shapeChange(lattice: Lattice, kind: LatticeShapeKind): { counts: Vec3; basis: AxisBases } {
  const [nx, ny, nz] = lattice.counts;
  if (kind === 'box') return { counts: [nx, ny, nz], basis: [...lattice.basis] };
  const around = lattice.shape.kind === 'box' ? Math.max(ny, SHAPED_MIN_AROUND) : Math.max(ny, 3);
  const shape: LatticeShape = kind === 'sphere' ? { kind, inner: 0 } : { kind, inner: 0, span: 2 * Math.PI };
  return { counts: [nx, around, nz], basis: legalBases(shape, lattice.basis, lattice.basis) };
}
