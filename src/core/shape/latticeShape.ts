import { FfdError } from '../errors.js';
import type { AxisBases, BasisKind, Vec3 } from '../types.js';

/**
 * The shape of a lattice's rest region in its frame. A box is the frame's parallelepiped. A cylinder
 * and a sphere are the frame's affine images of the unit ones: with frame units (a, b, c) = the dual
 * rows applied to X − origin, a cylinder's radial direction is (a, b) (axis S = θ 0, T = θ 90°,
 * |S| = |T| = the radius R for a round one), its height c (U = the axis times the height, origin at
 * the base centre); a sphere's centre is the origin, (a, b) the equator plane (S = azimuth 0) and U
 * the north pole (polar angle 0), |S| = |T| = |U| = R for a round one.
 */
export type LatticeShapeKind = 'box' | 'cylinder' | 'sphere';
export const LATTICE_SHAPE_KINDS: readonly LatticeShapeKind[] = ['box', 'cylinder', 'sphere'];

export const FULL_TURN = 2 * Math.PI;

export type LatticeShape =
  | { readonly kind: 'box' }
  /** inner: r₀/R in [0, 1) (0: solid, the innermost ring on the axis); span: radians in (0, 2π], 2π a full turn. */
  | { readonly kind: 'cylinder'; readonly inner: number; readonly span: number }
  | { readonly kind: 'sphere'; readonly inner: number };

/** As given by a caller or a file: a kind name, or the kind with optional inner ratio and span. */
export type LatticeShapeInput = LatticeShapeKind | { kind: LatticeShapeKind; inner?: number; span?: number };

export const BOX: LatticeShape = Object.freeze({ kind: 'box' });

/** Checks and completes a shape; `where` names it in messages. */
export function normalizeShape(input: LatticeShapeInput | undefined, where = 'shape'): LatticeShape {
  if (input === undefined) return BOX;
  const spec = typeof input === 'string' ? { kind: input } : input;
  if (typeof spec !== 'object' || spec === null) throw new FfdError(`${where}: expected "box", "cylinder", "sphere" or { kind, inner, span }, got ${String(input)}`);
  const { kind, inner = 0, span } = spec as { kind?: unknown; inner?: unknown; span?: unknown };
  if (!LATTICE_SHAPE_KINDS.includes(kind as LatticeShapeKind)) {
    throw new FfdError(`${where}: unknown shape ${JSON.stringify(kind) ?? String(kind)} (expected ${LATTICE_SHAPE_KINDS.map((k) => `"${k}"`).join(', ')})`);
  }
  if (kind === 'box') {
    if ((spec as { inner?: unknown }).inner !== undefined || span !== undefined) throw new FfdError(`${where}: a box has no inner radius or span`);
    return BOX;
  }
  if (typeof inner !== 'number' || !(inner >= 0 && inner < 1)) {
    throw new FfdError(`${where}.inner: expected the inner radius as a fraction of the radius, a number in [0, 1), got ${JSON.stringify(inner) ?? String(inner)}`);
  }
  if (kind === 'sphere') {
    if (span !== undefined) throw new FfdError(`${where}.span: a sphere always makes a full turn; span is for cylinders`);
    return Object.freeze({ kind, inner });
  }
  const turn = span ?? FULL_TURN;
  if (typeof turn !== 'number' || !(turn > 0 && turn <= FULL_TURN)) {
    throw new FfdError(`${where}.span: expected an angle in radians in (0, 2π], got ${JSON.stringify(span) ?? String(span)}`);
  }
  return Object.freeze({ kind: 'cylinder', inner, span: turn });
}

/** The angular axis (t) is periodic: a cylinder's full turn, and every sphere. */
export function isPeriodic(shape: LatticeShape): boolean {
  return shape.kind === 'sphere' || (shape.kind === 'cylinder' && shape.span === FULL_TURN);
}

/** The shape's part of a binding's key and of a file: undefined for a box (so box keys and files stay as they were). */
export function shapeRecord(shape: LatticeShape): { kind: 'cylinder' | 'sphere'; inner: number; span?: number } | undefined {
  if (shape.kind === 'box') return undefined;
  if (shape.kind === 'sphere') return { kind: 'sphere', inner: shape.inner };
  return shape.span === FULL_TURN ? { kind: 'cylinder', inner: shape.inner } : { kind: 'cylinder', inner: shape.inner, span: shape.span };
}

/**
 * The bases of a shaped lattice. A periodic angular axis is the periodic B-spline: when the basis is
 * omitted or one name, that axis becomes 'bspline' (the others take the name, default Bernstein);
 * a list must name 'bspline' there. Axes whose s = 0 or pole rings collapse onto one point must
 * interpolate there (w_i(0) = δ_i0), so that the field is continuous across the axis, centre or
 * pole: the uniform B-spline (clamped at the ends) does not, so it is refused on those axes.
 */
export function shapeBases(shape: LatticeShape, given: BasisKind | readonly BasisKind[] | undefined, bases: AxisBases): AxisBases {
  if (shape.kind === 'box') return bases;
  const out: AxisBases = [...bases];
  if (isPeriodic(shape)) {
    if (given === undefined || typeof given === 'string') out[1] = 'bspline';
    else if (out[1] !== 'bspline') throw new FfdError(`basis[1]: a full turn's angular axis is the periodic B-spline; name "bspline" there, got "${out[1]}"`);
  }
  const name = shape.kind;
  if (shape.inner === 0 && out[0] === 'bspline') {
    throw new FfdError(`basis[0]: a solid ${name}'s radial axis must pass through its ${name === 'cylinder' ? 'axis' : 'centre'} ring (bernstein, linear or catmull-rom), not "bspline"; or give an inner radius`);
  }
  if (name === 'sphere' && out[2] === 'bspline') throw new FfdError('basis[2]: a sphere\'s polar axis must pass through its pole rings (bernstein, linear or catmull-rom), not "bspline"');
  return out;
}

/** Checks the counts a shape needs: a periodic angular axis has at least 3 points (a ring). */
export function checkShapeCounts(shape: LatticeShape, counts: Vec3): void {
  if (isPeriodic(shape) && counts[1] < 3) throw new FfdError(`counts: a full turn needs at least 3 points around, got ${counts[1]}`);
}

/** For the parts that work in a box's straight local coordinates only (latticeVolumeRatio): a clear refusal of the others. */
export function requireBox(shape: LatticeShape, what: string): void {
  if (shape.kind !== 'box') throw new FfdError(`${what}: works on box lattices only, not on a ${shape.kind} yet`);
}
