import { AxisBasis } from '../basis.js';
import { FfdError } from '../errors.js';
import { dualRows } from '../frame.js';
import { FieldEvaluator } from '../fieldEvaluator.js';
import { isPeriodic } from '../shape/latticeShape.js';
import type { Lattice } from '../lattice.js';
import { INSIDE_TOLERANCE } from '../types.js';

/**
 * The basis weights of m rest points over the control points, kept in tensor form: row c of B is
 * B_c(i,j,k) = x_c[i]·y_c[j]·z_c[k], with x_c, y_c, z_c dense per-axis weight rows (duplicate clamped
 * nodes of the local bases already summed). Built with the lattice's own AxisBasis, so it is exactly
 * the weight the deformation applies to a point: X' = X + Σ_q B(q)·(P_q − P⁰_q). On a cylinder or
 * sphere (s, t, u) are the shape's (radial, angular, height or polar) and a full turn's angular row is
 * the periodic B-spline's; tied groups are summed by the free set (tiedFreeSet.ts), not here. Outside
 * "falloff" the x row carries the point's fade φ (1 inside, so those rows are the plain weights).
 */
export class ConstraintRows {
  readonly m: number;
  readonly counts: readonly [number, number, number];
  /** Per-axis rows, m·n_axis each. */
  readonly wx: Float64Array; readonly wy: Float64Array; readonly wz: Float64Array;
  /** Support per constraint and axis: lo, hi node (inclusive), 6 per constraint. */
  readonly support: Int32Array;
  /** Local (s,t,u) of each point, 3m. */
  readonly local: Float64Array;
  /** The rest points, 3m. */
  readonly points: Float64Array;

  constructor(lattice: Lattice, points: ArrayLike<number>) {
    if (points.length % 3 !== 0) throw new FfdError(`constraints: expected 3 coordinates per point, got ${points.length} numbers`);
    const m = points.length / 3;
    const [nx, ny, nz] = lattice.counts;
    this.m = m;
    this.counts = [nx, ny, nz];
    this.wx = new Float64Array(m * nx); this.wy = new Float64Array(m * ny); this.wz = new Float64Array(m * nz);
    this.support = new Int32Array(6 * m);
    this.local = new Float64Array(3 * m);
    this.points = Float64Array.from(points);
    const bases = [new AxisBasis(lattice.basis[0], nx), new AxisBasis(lattice.basis[1], ny, isPeriodic(lattice.shape)), new AxisBasis(lattice.basis[2], nz)];
    const field = lattice.shape.kind !== 'box' || lattice.outside === 'falloff' ? new FieldEvaluator(lattice) : null;
    const shaped = lattice.shape.kind !== 'box' ? field : null, fades = lattice.outside === 'falloff';
    const rows = [this.wx, this.wy, this.wz];
    const dual = dualRows(lattice.frame), o = lattice.frame.origin;
    const maxM = Math.max(bases[0].m, bases[1].m, bases[2].m);
    const idx = new Int32Array(maxM), w = new Float64Array(maxM);
    for (let c = 0; c < m; c++) {
      const x = points[3 * c] - o[0], y = points[3 * c + 1] - o[1], z = points[3 * c + 2] - o[2];
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) throw new FfdError(`constraint ${c}: the point must have three finite coordinates`);
      if (shaped) shaped.shapedPoint(points[3 * c], points[3 * c + 1], points[3 * c + 2], this.local, 3 * c, null, 0);
      else for (let a = 0; a < 3; a++) this.local[3 * c + a] = dual[3 * a] * x + dual[3 * a + 1] * y + dual[3 * a + 2] * z;
      if (lattice.outside === 'keep' && !inside(this.local, c)) {
        throw new FfdError(`constraint ${c}: point (${fmt(points, c)}) is outside the lattice, which has outside "keep" and so cannot move it; use outside "extend" or a larger lattice`);
      }
      for (let a = 0; a < 3; a++) {
        const basis = bases[a], n = basis.n, row = rows[a];
        basis.eval(this.local[3 * c + a], idx, w, null);
        let lo = n, hi = -1;
        for (let e = 0; e < basis.m; e++) {
          row[c * n + idx[e]] += w[e];
          lo = Math.min(lo, idx[e]); hi = Math.max(hi, idx[e]);
        }
        this.support[6 * c + 2 * a] = lo; this.support[6 * c + 2 * a + 1] = hi;
      }
      // outside "falloff" the lattice moves a point by φ·Σ w·d: φ joins the row (on the x factor, so B stays a tensor product)
      const scale = fades ? field!.scaleAt(this.local[3 * c], this.local[3 * c + 1], this.local[3 * c + 2], null, 0) : 1;
      if (scale === 0) {
        throw new FfdError(`constraint ${c}: point (${fmt(points, c)}) is beyond the lattice's falloff distance (${lattice.falloff!.distance}), so the lattice cannot move it; use a larger distance or lattice`);
      }
      if (scale !== 1) for (let i = 0; i < nx; i++) this.wx[c * nx + i] *= scale;
    }
  }

  /** B_c(q) for control point q = (i·ny + j)·nz + k. */
  weight(c: number, i: number, j: number, k: number): number {
    const [nx, ny, nz] = this.counts;
    return this.wx[c * nx + i] * this.wy[c * ny + j] * this.wz[c * nz + k];
  }

  /** Deformed position of point c under displacements d (3N, P − P⁰) into out[3c..3c+2]. */
  position(c: number, d: Float64Array, out: Float64Array): void {
    const [nx, ny, nz] = this.counts, s = this.support;
    let X = 0, Y = 0, Z = 0;
    for (let i = s[6 * c]; i <= s[6 * c + 1]; i++) {
      const wi = this.wx[c * nx + i];
      if (wi === 0) continue;
      for (let j = s[6 * c + 2]; j <= s[6 * c + 3]; j++) {
        const wij = wi * this.wy[c * ny + j];
        if (wij === 0) continue;
        for (let k = s[6 * c + 4]; k <= s[6 * c + 5]; k++) {
          const w = wij * this.wz[c * nz + k], q = 3 * ((i * ny + j) * nz + k);
          X += w * d[q]; Y += w * d[q + 1]; Z += w * d[q + 2];
        }
      }
    }
    out[3 * c] = this.points[3 * c] + X; out[3 * c + 1] = this.points[3 * c + 1] + Y; out[3 * c + 2] = this.points[3 * c + 2] + Z;
  }
}

function inside(local: Float64Array, c: number): boolean {
  for (let a = 0; a < 3; a++) {
    const v = local[3 * c + a];
    if (!(v >= -INSIDE_TOLERANCE && v <= 1 + INSIDE_TOLERANCE)) return false;
  }
  return true;
}

function fmt(points: ArrayLike<number>, c: number): string {
  return [points[3 * c], points[3 * c + 1], points[3 * c + 2]].map((v) => String(Number(v.toPrecision(6)))).join(', ');
}
