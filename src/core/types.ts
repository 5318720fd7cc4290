export type Vec3 = [number, number, number];

/** Per-axis blending functions. Bernstein is Sederberg–Parry's; the others have local support. */
export type BasisKind = 'bernstein' | 'bspline' | 'linear' | 'catmull-rom';
export const BASIS_KINDS: readonly BasisKind[] = ['bernstein', 'bspline', 'linear', 'catmull-rom'];

/**
 * What happens to points outside the lattice box: left alone, carried by the continued field, or
 * carried by it with a weight that falls from 1 at the box to 0 at the lattice's falloff distance.
 */
export type OutsideMode = 'keep' | 'extend' | 'falloff';
export const OUTSIDE_MODES: readonly OutsideMode[] = ['keep', 'extend', 'falloff'];

export type AxisBases = [BasisKind, BasisKind, BasisKind];

/** Control points per axis. 64 keeps a Bernstein axis (degree 63) within float64's reach. */
export const MIN_COUNT = 2;
export const MAX_COUNT = 64;

/** Points this close outside a face (in local units) still count as inside, so faces are never skipped. */
export const INSIDE_TOLERANCE = 1e-9;
