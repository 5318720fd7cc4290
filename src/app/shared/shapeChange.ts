import type { AxisBases, Lattice, LatticeShapeKind, Vec3 } from '../../core/index.js';

/** A ring of fewer points than this draws as a polygon, not a circle: a box turned shaped gets at least this many around. */
export const SHAPED_MIN_AROUND = 8;

/**
 * Counts and bases for re-fitting `lattice` as a `kind` lattice (the editor's shape choice). Counts stay,
 * but a box becoming a cylinder or sphere gets at least SHAPED_MIN_AROUND points around (j). Bases stay
 * where the shape allows: a full turn's angular axis (j) is the periodic B-spline, and a solid shape's
 * radial axis (i) and a sphere's polar axis (k) must pass through the collapsed rings, so a B-spline
 * there becomes Bernstein (see core/shape/latticeShape.ts shapeBases).
 */
export function shapeChange(lattice: Lattice, kind: LatticeShapeKind): { counts: Vec3; basis: AxisBases } {
  const [nx, ny, nz] = lattice.counts;
  const basis: AxisBases = [...lattice.basis];
  if (kind === 'box') return { counts: [nx, ny, nz], basis };
  const around = lattice.shape.kind === 'box' ? Math.max(ny, SHAPED_MIN_AROUND) : Math.max(ny, 3);
  basis[1] = 'bspline';
  if (basis[0] === 'bspline') basis[0] = 'bernstein';
  if (kind === 'sphere' && basis[2] === 'bspline') basis[2] = 'bernstein';
  return { counts: [nx, around, nz], basis };
}
