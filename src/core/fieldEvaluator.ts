import { AxisBasis } from './basis.js';
import { dualRows, type Frame } from './frame.js';
import { fromColumns, multiply, transformAt } from './mat3.js';
import { outsideScale, type OutsideFalloff } from './outsideFalloff.js';
import { BOX, isPeriodic, type LatticeShape } from './shape/latticeShape.js';
import { shapedLocal, shapeToFrame, writeShapeDual } from './shape/shapeCoordinates.js';
import { shapeOutsideScale, type ShapeLengths } from './shape/shapeFalloff.js';
import { INSIDE_TOLERANCE, type AxisBases, type OutsideMode, type Vec3 } from './types.js';

/** What a field evaluator is built from: a lattice's shape (Lattice has it; no import of lattice.ts). */
export interface FieldShape {
  readonly frame: Frame;
  readonly counts: Vec3;
  readonly basis: AxisBases;
  readonly outside: OutsideMode;
  /** Outside mode 'falloff' only. */
  readonly falloff?: OutsideFalloff | undefined;
  /** Default: a box. */
  readonly shape?: LatticeShape;
}

/** What evaluating a field reads of a lattice: its shape, and its displacements by version. */
export interface FieldSource extends FieldShape {
  readonly version: number;
  displacements(out?: Float64Array): Float64Array;
}

/**
 * Evaluates the displacement field Σ w_i(s) w_j(t) w_k(u) d_ijk of one lattice shape at local
 * coordinates, with optional local derivatives. Owns all scratch memory, so the per-point calls
 * allocate nothing. Shared by the bound kernels and by single-point evaluation.
 */
export class FieldEvaluator {
  readonly bases: [AxisBasis, AxisBasis, AxisBasis];
  readonly bx: AxisBasis; readonly by: AxisBasis; readonly bz: AxisBasis;
  /** ∂(s,t,u)/∂X, row-major. */
  readonly dual: Float64Array;
  readonly origin: Float64Array;
  readonly extend: boolean;
  /** Outside mode 'falloff': its parameters, and the frame's axes as columns (row-major). */
  readonly falloff: OutsideFalloff | undefined;
  readonly axes: Float64Array;
  /** A cylinder or sphere: local coordinates through shapedLocal, and ∂(s,t,u)/∂X per point. */
  readonly shape: LatticeShape;
  readonly shaped: boolean;
  private readonly lengths: ShapeLengths;
  /** ∂(s,t,u)/∂X at the last shaped point (toLocal). */
  private readonly pointDual = new Float64Array(9);
  /** writeShapeDual's constants: a cylinder (else a sphere), 1/(1 − r₀), 1/span. */
  private readonly shapeIsCylinder: boolean;
  private readonly shapeK: number;
  private readonly shapeAngular: number;
  /** Scratch for one point's ∂(s,t,u)/∂X in the evaluation loops (writeDerived). */
  readonly dualScratch = new Float64Array(9);
  readonly ny: number;
  readonly nz: number;
  readonly ix: Int32Array; readonly iy: Int32Array; readonly iz: Int32Array;
  readonly wx: Float64Array; readonly wy: Float64Array; readonly wz: Float64Array;
  readonly dx: Float64Array; readonly dy: Float64Array; readonly dz: Float64Array;
  /** ∇c of the falloff at one point. */
  private readonly gradient = new Float64Array(3);
  /** Per-(i,j) partial sums for the Jacobian path. */
  private readonly scratch = new Float64Array(12);
  /** ∂D/∂(s,t,u) as a row-major 3×3, for the Jacobian. */
  private readonly localJacobian = new Float64Array(9);
  private cachedVersion = -1;
  private cachedDisp: Float64Array | undefined;

  constructor(lattice: FieldShape) {
    const [nx, ny, nz] = lattice.counts;
    this.shape = lattice.shape ?? BOX;
    this.shaped = this.shape.kind !== 'box';
    this.shapeIsCylinder = this.shape.kind === 'cylinder';
    this.shapeK = this.shape.kind === 'box' ? 1 : 1 / (1 - this.shape.inner);
    this.shapeAngular = this.shape.kind === 'cylinder' ? 1 / this.shape.span : 1 / (2 * Math.PI);
    this.bx = new AxisBasis(lattice.basis[0], nx);
    this.by = new AxisBasis(lattice.basis[1], ny, isPeriodic(this.shape));
    this.bz = new AxisBasis(lattice.basis[2], nz);
    this.bases = [this.bx, this.by, this.bz];
    this.dual = dualRows(lattice.frame);
    this.origin = new Float64Array(lattice.frame.origin);
    this.extend = lattice.outside !== 'keep';
    this.falloff = lattice.outside === 'falloff' ? lattice.falloff : undefined;
    const [S, T, U] = lattice.frame.axes;
    this.axes = fromColumns(new Float64Array(9), S, T, U);
    this.lengths = { radius: Math.hypot(S[0], S[1], S[2]), height: Math.hypot(U[0], U[1], U[2]) };
    this.ny = ny;
    this.nz = nz;
    // local bases write 4 entries even on 2- or 3-point axes
    const mx = this.bx.m, my = this.by.m, mz = this.bz.m;
    this.ix = new Int32Array(mx); this.iy = new Int32Array(my); this.iz = new Int32Array(mz);
    this.wx = new Float64Array(mx); this.wy = new Float64Array(my); this.wz = new Float64Array(mz);
    this.dx = new Float64Array(mx); this.dy = new Float64Array(my); this.dz = new Float64Array(mz);
  }

  /** True when a point with these local coordinates is moved at all. */
  moves(s: number, t: number, u: number): boolean {
    if (this.falloff) return this.scaleAt(s, t, u, null, 0) > 0;
    if (this.extend) return true;
    const lo = -INSIDE_TOLERANCE, hi = 1 + INSIDE_TOLERANCE;
    return s >= lo && s <= hi && t >= lo && t <= hi && u >= lo && u <= hi;
  }

  /**
   * The scale of the displacement at (s,t,u): 1, or the falloff's φ outside the box (∇ into grad[at..]).
   * A shaped lattice's gradient needs the point's ∂(s,t,u)/∂X (M[mAt..], from shapedPoint).
   */
  scaleAt(s: number, t: number, u: number, grad: Float64Array | null, at: number, M: ArrayLike<number> = this.pointDual, mAt = 0): number {
    if (!this.falloff) { if (grad) grad.fill(0, at, at + 3); return 1; }
    if (this.shaped) return shapeOutsideScale(this.falloff, this.shape, this.lengths, s, t, u, M, mAt, grad, at);
    return outsideScale(this.falloff, this.axes, this.dual, s, t, u, grad, at);
  }

  /**
   * A shaped lattice's local coordinates of world point (x, y, z) into out[at..], and, when M is
   * given, ∂(s,t,u)/∂X (row-major) into M[mAt..]: the shape's map after the frame's dual rows.
   */
  shapedPoint(x: number, y: number, z: number, out: Float64Array, at: number, M: Float64Array | null, mAt: number): void {
    const m = this.dual, o = this.origin, dx = x - o[0], dy = y - o[1], dz = z - o[2];
    const a = m[0] * dx + m[1] * dy + m[2] * dz, b = m[3] * dx + m[4] * dy + m[5] * dz, c = m[6] * dx + m[7] * dy + m[8] * dz;
    shapedLocal(this.shape, a, b, c, out, at);
    if (M) this.shapedDualFrame(a, b, c, M, mAt);
  }

  /** ∂(s,t,u)/∂X (row-major, into M[0..8]) of a shaped lattice at world point (x, y, z). */
  shapedDual(x: number, y: number, z: number, M: Float64Array): void {
    const m = this.dual, o = this.origin, dx = x - o[0], dy = y - o[1], dz = z - o[2];
    writeShapeDual(this.shapeIsCylinder, this.shapeK, this.shapeAngular, m[0] * dx + m[1] * dy + m[2] * dz, m[3] * dx + m[4] * dy + m[5] * dz,
      m[6] * dx + m[7] * dy + m[8] * dz, m, M);
  }

  private shapedDualFrame(a: number, b: number, c: number, M: Float64Array, mAt: number): void {
    const S = this.dualScratch;
    writeShapeDual(this.shapeIsCylinder, this.shapeK, this.shapeAngular, a, b, c, this.dual, S);
    for (let e = 0; e < 9; e++) M[mAt + e] = S[e];
  }

  /** Displacement at (s,t,u) into out[0..2]. The caller has checked `moves`. */
  displacement(disp: Float64Array, s: number, t: number, u: number, out: Float64Array): void {
    const bx = this.bx, by = this.by, bz = this.bz;
    const ix = this.ix, iy = this.iy, iz = this.iz, wx = this.wx, wy = this.wy, wz = this.wz;
    bx.eval(s, ix, wx, null); by.eval(t, iy, wy, null); bz.eval(u, iz, wz, null);
    const mx = bx.m, my = by.m, mz = bz.m, ny = this.ny, nz = this.nz;
    let X = 0, Y = 0, Z = 0;
    for (let a = 0; a < mx; a++) {
      const rowA = ix[a] * ny;
      let ax = 0, ay = 0, az = 0;
      for (let b = 0; b < my; b++) {
        const rowB = (rowA + iy[b]) * nz;
        let bxs = 0, bys = 0, bzs = 0;
        for (let c = 0; c < mz; c++) {
          const q = 3 * (rowB + iz[c]);
          const w = wz[c];
          bxs += w * disp[q]; bys += w * disp[q + 1]; bzs += w * disp[q + 2];
        }
        const w = wy[b];
        ax += w * bxs; ay += w * bys; az += w * bzs;
      }
      const w = wx[a];
      X += w * ax; Y += w * ay; Z += w * az;
    }
    out[0] = X; out[1] = Y; out[2] = Z;
  }

  /**
   * Displacement and its local derivatives: out = [D(3), ∂D/∂s(3), ∂D/∂t(3), ∂D/∂u(3)].
   * Contracted axis by axis so the cost is about twice that of the displacement alone.
   */
  displacementAndDerivatives(disp: Float64Array, s: number, t: number, u: number, out: Float64Array): void {
    const bx = this.bx, by = this.by, bz = this.bz;
    const ix = this.ix, iy = this.iy, iz = this.iz, wx = this.wx, wy = this.wy, wz = this.wz;
    const dx = this.dx, dy = this.dy, dz = this.dz;
    bx.eval(s, ix, wx, dx); by.eval(t, iy, wy, dy); bz.eval(u, iz, wz, dz);
    const mx = bx.m, my = by.m, mz = bz.m, ny = this.ny, nz = this.nz;
    let X = 0, Y = 0, Z = 0, Sx = 0, Sy = 0, Sz = 0, Tx = 0, Ty = 0, Tz = 0, Ux = 0, Uy = 0, Uz = 0;
    for (let a = 0; a < mx; a++) {
      const rowA = ix[a] * ny;
      // f: Σ_b wy·e, g: Σ_b dy·e, h: Σ_b wy·e' where e = Σ_c wz·d, e' = Σ_c dz·d
      let fx = 0, fy = 0, fz = 0, gx = 0, gy = 0, gz = 0, hx = 0, hy = 0, hz = 0;
      for (let b = 0; b < my; b++) {
        const rowB = (rowA + iy[b]) * nz;
        let ex = 0, ey = 0, ez = 0, px = 0, py = 0, pz = 0;
        for (let c = 0; c < mz; c++) {
          const q = 3 * (rowB + iz[c]);
          const w = wz[c], v = dz[c];
          const d0 = disp[q], d1 = disp[q + 1], d2 = disp[q + 2];
          ex += w * d0; ey += w * d1; ez += w * d2;
          px += v * d0; py += v * d1; pz += v * d2;
        }
        const w = wy[b], v = dy[b];
        fx += w * ex; fy += w * ey; fz += w * ez;
        gx += v * ex; gy += v * ey; gz += v * ez;
        hx += w * px; hy += w * py; hz += w * pz;
      }
      const w = wx[a], v = dx[a];
      X += w * fx; Y += w * fy; Z += w * fz;
      Sx += v * fx; Sy += v * fy; Sz += v * fz;
      Tx += w * gx; Ty += w * gy; Tz += w * gz;
      Ux += w * hx; Uy += w * hy; Uz += w * hz;
    }
    out[0] = X; out[1] = Y; out[2] = Z;
    out[3] = Sx; out[4] = Sy; out[5] = Sz;
    out[6] = Tx; out[7] = Ty; out[8] = Tz;
    out[9] = Ux; out[10] = Uy; out[11] = Uz;
  }

  toLocal(p: Vec3): Vec3 {
    if (this.shaped) {
      const out = new Float64Array(3);
      this.shapedPoint(p[0], p[1], p[2], out, 0, this.pointDual, 0);
      return [out[0], out[1], out[2]];
    }
    const o = this.origin;
    const d: Vec3 = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
    return transformAt(d, 0, this.dual, d, 0);
  }

  evaluateWorld(lattice: FieldSource, p: Vec3): Vec3 {
    const [s, t, u] = this.toLocal(p);
    if (!this.moves(s, t, u)) return [p[0], p[1], p[2]];
    const out = this.scratch;
    this.displacement(this.displacementsOf(lattice), s, t, u, out);
    const c = this.scaleAt(s, t, u, null, 0);
    return [p[0] + c * out[0], p[1] + c * out[1], p[2] + c * out[2]];
  }

  evaluateLocal(lattice: FieldSource, stu: Vec3): Vec3 {
    const [S, T, U] = lattice.frame.axes;
    const o = lattice.frame.origin;
    const [s, t, u] = this.shaped ? shapeToFrame(this.shape, stu[0], stu[1], stu[2]) : stu;
    const base: Vec3 = [
      o[0] + s * S[0] + t * T[0] + u * U[0],
      o[1] + s * S[1] + t * T[1] + u * U[1],
      o[2] + s * S[2] + t * T[2] + u * U[2],
    ];
    const [ls, lt, lu] = stu;
    if (!this.moves(ls, lt, lu)) return base;
    const out = this.scratch;
    this.displacement(this.displacementsOf(lattice), ls, lt, lu, out);
    const c = this.scaleAt(ls, lt, lu, null, 0);
    return [base[0] + c * out[0], base[1] + c * out[1], base[2] + c * out[2]];
  }

  /** J = I + (∂D/∂(s,t,u))·(∂(s,t,u)/∂X), row-major. */
  jacobianWorld(lattice: FieldSource, p: Vec3): Float64Array {
    const [s, t, u] = this.toLocal(p);
    const J = new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    if (!this.moves(s, t, u)) return J;
    const out = this.scratch;
    this.displacementAndDerivatives(this.displacementsOf(lattice), s, t, u, out);
    // G[r][k] = ∂D_r/∂(s,t,u)_k: column k is out[3 + 3k ..]
    const G = this.localJacobian;
    for (let r = 0; r < 3; r++) { G[3 * r] = out[3 + r]; G[3 * r + 1] = out[6 + r]; G[3 * r + 2] = out[9 + r]; }
    // shaped: ∂(s,t,u)/∂X at this point (toLocal wrote it)
    multiply(J, G, this.shaped ? this.pointDual : this.dual);
    if (this.falloff) {
      // c·D with c = φ(dist/d): J = I + c·∂D/∂X + D ⊗ ∇c (exact: c is a function of X)
      const g = this.gradient, c = this.scaleAt(s, t, u, g, 0);
      for (let r = 0; r < 3; r++) for (let k = 0; k < 3; k++) J[3 * r + k] = c * J[3 * r + k] + out[r] * g[k];
    }
    J[0] += 1; J[4] += 1; J[8] += 1;
    return J;
  }

  private displacementsOf(lattice: FieldSource): Float64Array {
    if (!this.cachedDisp || this.cachedVersion !== lattice.version) {
      this.cachedDisp = lattice.displacements(this.cachedDisp);
      this.cachedVersion = lattice.version;
    }
    return this.cachedDisp;
  }
}
