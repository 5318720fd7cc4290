import { FfdError } from './errors.js';
import { cloneFrame, validateFrame, type Frame } from './frame.js';
import { FieldEvaluator } from './fieldEvaluator.js';
import { validateOutsideFalloff, type OutsideFalloff } from './outsideFalloff.js';
import { checkShapeCounts, normalizeShape, shapeBases, type LatticeShape, type LatticeShapeInput } from './shape/latticeShape.js';
import { restLocal, shapeToFrame } from './shape/shapeCoordinates.js';
import { collapsedGroups, tieCollapsedRings } from './shape/tiedRings.js';
import { BASIS_KINDS, MAX_COUNT, MIN_COUNT, OUTSIDE_MODES, type AxisBases, type BasisKind, type OutsideMode, type Vec3 } from './types.js';

export interface LatticeOptions {
  frame: Frame;
  /** Control points per axis, each 2..64. */
  counts: Vec3;
  /** One basis for all axes, or one per axis. Default 'bernstein'. */
  basis?: BasisKind | AxisBases;
  /** Default 'keep'. */
  outside?: OutsideMode;
  /** With outside 'falloff' (and only then): the distance in world units and the curve (default 'smooth'). */
  falloff?: { distance: number; curve?: OutsideFalloff['curve'] };
  /** 3·N deformed control points in world coordinates, flat index (i·ny + j)·nz + k. Default: the rest grid. */
  points?: ArrayLike<number>;
  /** Default 'box'. A cylinder or sphere in the frame (see shape/latticeShape.ts): (s, t, u) = (radial, angular, height or polar). */
  shape?: LatticeShapeInput;
}

export function normalizeBases(basis: BasisKind | readonly BasisKind[] | undefined): AxisBases {
  const list = basis === undefined ? ['bernstein', 'bernstein', 'bernstein'] : typeof basis === 'string' ? [basis, basis, basis] : [...basis];
  if (list.length !== 3) throw new FfdError(`basis: expected one name or three, got ${list.length}`);
  for (const b of list) {
    if (!BASIS_KINDS.includes(b as BasisKind)) throw new FfdError(`basis: unknown basis "${String(b)}" (expected ${BASIS_KINDS.join(', ')})`);
  }
  return list as AxisBases;
}

export function validateCounts(counts: unknown): Vec3 {
  if (!Array.isArray(counts) || counts.length !== 3) throw new FfdError('counts: expected three integers');
  counts.forEach((n, a) => {
    if (typeof n !== 'number' || !Number.isInteger(n) || n < MIN_COUNT || n > MAX_COUNT) {
      throw new FfdError(`counts: ${'xyz'[a]} count must be an integer from ${MIN_COUNT} to ${MAX_COUNT}, got ${String(n)}`);
    }
  });
  return [counts[0], counts[1], counts[2]];
}

/**
 * A lattice of nx·ny·nz control points over a parallelepiped frame. It owns the deformed control
 * points; the rest grid is implied by the frame. The deformation is X' = X + Σ w·(P − P⁰), so the
 * rest lattice is exactly the identity for every basis.
 */
export class Lattice {
  readonly frame: Frame;
  readonly shape: LatticeShape;
  readonly counts: Vec3;
  readonly basis: AxisBases;
  readonly outside: OutsideMode;
  /** The falloff of outside mode 'falloff'; undefined in the other modes. */
  readonly falloff: OutsideFalloff | undefined;
  readonly points: Float64Array;
  readonly count: number;
  /** Increments on every mutation through the methods, so views can tell they are stale. */
  version = 0;
  private evaluator: FieldEvaluator | undefined;

  constructor(options: LatticeOptions) {
    if (typeof options !== 'object' || options === null) throw new FfdError('options: expected { frame, counts, ... }');
    validateFrame(options.frame);
    this.frame = cloneFrame(options.frame);
    this.counts = validateCounts(options.counts);
    this.shape = normalizeShape(options.shape);
    this.basis = shapeBases(this.shape, options.basis, normalizeBases(options.basis));
    checkShapeCounts(this.shape, this.counts);
    const outside = options.outside ?? 'keep';
    if (!OUTSIDE_MODES.includes(outside)) throw new FfdError(`outside: expected "keep", "extend" or "falloff", got "${String(outside)}"`);
    this.outside = outside;
    if (outside === 'falloff') this.falloff = validateOutsideFalloff(options.falloff);
    else if (options.falloff !== undefined) throw new FfdError(`falloff: only for outside "falloff", not "${outside}"`);
    this.count = this.counts[0] * this.counts[1] * this.counts[2];
    this.points = new Float64Array(3 * this.count);
    if (options.points !== undefined) {
      checkArrayLike(options.points, 'points');
      if (options.points.length !== 3 * this.count) {
        throw new FfdError(`points: expected ${this.count} control points (${this.counts.join('×')}), got ${options.points.length / 3}`);
      }
      for (let i = 0; i < this.points.length; i++) {
        const v = options.points[i];
        if (typeof v !== 'number' || !Number.isFinite(v)) throw new FfdError(`points: control point ${Math.floor(i / 3)} has a non-finite coordinate`);
        this.points[i] = v;
      }
    } else {
      this.writeRestGrid(this.points);
    }
  }

  /** Flat index of control point (i, j, k); each must be an integer in 0..count−1 of its axis. */
  index(i: number, j: number, k: number): number {
    const [nx, ny, nz] = this.counts;
    // one comparison per argument when valid; the message is built only on failure
    if (!(Number.isInteger(i) && i >= 0 && i < nx && Number.isInteger(j) && j >= 0 && j < ny && Number.isInteger(k) && k >= 0 && k < nz)) {
      const bad = [['i', i, nx], ['j', j, ny], ['k', k, nz]].find(([, v, n]) => !(Number.isInteger(v) && (v as number) >= 0 && (v as number) < (n as number)))!;
      throw new FfdError(`index: ${bad[0]} = ${String(bad[1])} is out of range 0..${(bad[2] as number) - 1} (lattice ${nx}×${ny}×${nz})`);
    }
    return (i * ny + j) * nz + k;
  }

  ijk(index: number): Vec3 {
    this.checkIndex(index);
    const [, ny, nz] = this.counts;
    return [Math.floor(index / (ny * nz)), Math.floor(index / nz) % ny, index % nz];
  }

  getPoint(index: number): Vec3 {
    this.checkIndex(index);
    return [this.points[3 * index], this.points[3 * index + 1], this.points[3 * index + 2]];
  }

  setPoint(index: number, p: Vec3): void {
    this.checkIndex(index);
    checkVec3(p, 'setPoint: p');
    this.points[3 * index] = p[0];
    this.points[3 * index + 1] = p[1];
    this.points[3 * index + 2] = p[2];
    this.version++;
  }

  /** Copies all points at once (undo, load); `points` is 3·N numbers. */
  setPoints(points: ArrayLike<number>): void {
    checkArrayLike(points, 'points');
    if (points.length !== this.points.length) throw new FfdError(`points: expected ${this.count} control points, got ${points.length / 3}`);
    for (let i = 0; i < points.length; i++) {
      if (!Number.isFinite(points[i])) throw new FfdError(`points: control point ${Math.floor(i / 3)} has a non-finite coordinate`);
    }
    this.points.set(points);
    this.version++;
  }

  restPoint(index: number): Vec3 {
    this.checkIndex(index);
    const [i, j, k] = this.ijk(index);
    return this.restAt(i, j, k);
  }

  /**
   * Rest displacement P − P⁰ of every control point, 3·N. A cylinder's or sphere's control points
   * that sit on one point at rest (the axis, centre, poles) move together: each gets its group's mean.
   */
  displacements(out: Float64Array = new Float64Array(3 * this.count)): Float64Array {
    this.rawDisplacements(out);
    if (this.shape.kind !== 'box') tieCollapsedRings(collapsedGroups(this.shape, this.counts), out);
    return out;
  }

  private rawDisplacements(out: Float64Array = new Float64Array(3 * this.count)): Float64Array {
    if (!(out instanceof Float64Array) || out.length !== 3 * this.count) {
      throw new FfdError(`displacements: out must be a Float64Array of ${3 * this.count} numbers`);
    }
    this.writeRestGrid(out);
    const p = this.points;
    for (let i = 0; i < out.length; i++) out[i] = p[i] - out[i];
    return out;
  }

  isRest(tolerance = 0): boolean {
    if (typeof tolerance !== 'number' || !(tolerance >= 0)) throw new FfdError(`isRest: tolerance must be a number ≥ 0, got ${String(tolerance)}`);
    const d = this.rawDisplacements();
    for (let i = 0; i < d.length; i++) if (Math.abs(d[i]) > tolerance) return false;
    return true;
  }

  reset(): void {
    this.writeRestGrid(this.points);
    this.version++;
  }

  clone(): Lattice {
    return new Lattice({ frame: this.frame, counts: this.counts, basis: this.basis, outside: this.outside, falloff: this.falloff, points: this.points, shape: this.shape });
  }

  /** A new lattice with some options changed; keeps the points unless counts change or new points are given. */
  with(changes: Partial<LatticeOptions>): Lattice {
    const counts = changes.counts ?? this.counts;
    const sameCount = counts[0] === this.counts[0] && counts[1] === this.counts[1] && counts[2] === this.counts[2];
    return new Lattice({
      frame: changes.frame ?? this.frame,
      counts,
      basis: changes.basis ?? this.basis,
      outside: changes.outside ?? this.outside,
      // a falloff given, or kept while the mode stays 'falloff'
      falloff: changes.falloff ?? ((changes.outside ?? this.outside) === 'falloff' ? this.falloff : undefined),
      points: changes.points ?? (sameCount && !changes.frame && !changes.shape ? this.points : undefined),
      shape: changes.shape ?? this.shape,
    });
  }

  /** Deformed position of one world point. */
  evaluate(p: Vec3): Vec3 {
    checkVec3(p, 'evaluate: p');
    return this.field().evaluateWorld(this, p);
  }

  /** Deformed position at local coordinates (s,t,u): the seed's evaluation points. */
  evaluateLocal(stu: Vec3): Vec3 {
    checkVec3(stu, 'evaluateLocal: stu');
    return this.field().evaluateLocal(this, stu);
  }

  /** Jacobian ∂X'/∂X at a world point, row-major 3×3. */
  jacobian(p: Vec3): Float64Array {
    checkVec3(p, 'jacobian: p');
    return this.field().jacobianWorld(this, p);
  }

  private field(): FieldEvaluator {
    this.evaluator ??= new FieldEvaluator(this);
    return this.evaluator;
  }

  private restAt(i: number, j: number, k: number): Vec3 {
    const [nx, ny, nz] = this.counts;
    const [S, T, U] = this.frame.axes;
    const o = this.frame.origin;
    // a cylinder's or sphere's rest points sit on its rings (frame units from the shape's rest map)
    const [a, b, c] = this.shape.kind === 'box' ? [i / (nx - 1), j / (ny - 1), k / (nz - 1)]
      : (() => { const [s, t, u] = restLocal(this.shape, this.counts, i, j, k); return shapeToFrame(this.shape, s, t, u); })();
    return [o[0] + a * S[0] + b * T[0] + c * U[0], o[1] + a * S[1] + b * T[1] + c * U[1], o[2] + a * S[2] + b * T[2] + c * U[2]];
  }

  private writeRestGrid(out: Float64Array): void {
    const [nx, ny, nz] = this.counts;
    let q = 0;
    for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
      const p = this.restAt(i, j, k);
      out[q++] = p[0]; out[q++] = p[1]; out[q++] = p[2];
    }
  }

  private checkIndex(index: number): void {
    if (!Number.isInteger(index) || index < 0 || index >= this.count) throw new FfdError(`index: control point index ${String(index)} is out of range 0..${this.count - 1}`);
  }
}

/** [x, y, z]: exactly three finite numbers (an array or typed array). */
function checkVec3(p: unknown, name: string): void {
  const v = p as ArrayLike<unknown> | null;
  if (v === null || typeof v !== 'object' || v.length !== 3) {
    const got = v !== null && typeof v === 'object' && typeof v.length === 'number' ? `${v.length} numbers` : String(p);
    throw new FfdError(`${name}: expected [x, y, z], got ${got}`);
  }
  for (let c = 0; c < 3; c++) {
    if (typeof v[c] !== 'number' || !Number.isFinite(v[c])) throw new FfdError(`${name}: ${'xyz'[c]} must be a finite number, got ${String(v[c])}`);
  }
}

function checkArrayLike(value: unknown, name: string): void {
  if (value === null || typeof value !== 'object' || typeof (value as ArrayLike<number>).length !== 'number') {
    throw new FfdError(`${name}: expected an array of numbers, got ${String(value)}`);
  }
}
