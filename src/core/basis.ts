import type { BasisKind } from './types.js';

/**
 * Weights of one lattice axis at one local coordinate, written into caller-owned scratch arrays.
 *
 * Every basis reports `m` (node, weight, d weight / d s) triples. Bernstein gives all n nodes; the
 * local bases give 4 (2 for linear) nodes ⌊x⌋−1…⌊x⌋+2 with x = s(n−1), clamped into [0, n−1]. A clamped
 * node may appear more than once: summing w·d over the entries is still right, which keeps the kernels
 * free of branches.
 */
export class AxisBasis {
  readonly kind: BasisKind;
  /** Number of control points on this axis. */
  readonly n: number;
  /** Entries written per evaluation. */
  readonly m: number;
  /** Binomial coefficients C(n−1, i), computed once (the seed recomputed factorials per call). */
  private readonly binom: Float64Array;
  private readonly sPow: Float64Array;
  private readonly rPow: Float64Array;
  private readonly idxScratch: Int32Array;
  private readonly wScratch: Float64Array;
  private readonly dScratch: Float64Array;

  /**
   * Periodic (a full turn's angular axis, kind 'bspline' only): the uniform cubic B-spline whose nodes
   * are at s = j/n, node indices taken mod n (no duplicated points): x = s·n instead of s·(n−1).
   */
  readonly periodic: boolean;

  constructor(kind: BasisKind, n: number, periodic = false) {
    if (periodic && kind !== 'bspline') throw new RangeError(`AxisBasis: a periodic axis is a B-spline, not ${kind}`);
    this.kind = kind;
    this.n = n;
    this.periodic = periodic;
    this.m = kind === 'bernstein' ? n : kind === 'linear' ? 2 : 4;
    this.binom = binomialRow(n - 1);
    this.sPow = new Float64Array(n + 1);
    this.rPow = new Float64Array(n + 1);
    this.idxScratch = new Int32Array(this.m);
    this.wScratch = new Float64Array(this.m);
    this.dScratch = new Float64Array(this.m);
  }

  get isLocal(): boolean {
    return this.kind !== 'bernstein';
  }

  /** x = s·scale is the coordinate in node units: n − 1, or n on a periodic axis. */
  get scale(): number {
    return this.periodic ? this.n : this.n - 1;
  }

  /**
   * Writes weights (and, if dw is given, their derivatives with respect to s) for coordinate s.
   * `extend` says how to treat s outside [0,1]: Bernstein clamps s (the field is constant beyond the
   * face, so its derivative there is 0); local bases evaluate at the unclamped coordinate.
   */
  eval(s: number, idx: Int32Array, w: Float64Array, dw: Float64Array | null): void {
    if (this.kind === 'bernstein') this.evalBernstein(s, idx, w, dw);
    else this.evalLocal(s, idx, w, dw);
  }

  /**
   * The weights only (no node indices), written strided: w[offset + e·stride] for entry e. This is how
   * the SIMD kernel wants them (node-major, points contiguous); within one kernel group the node
   * indices are the same for every point, so they are not written.
   */
  evalStrided(s: number, w: Float64Array, dw: Float64Array | null, offset: number, stride: number): void {
    if (this.kind === 'bernstein' && this.n === 4) {
      let flat = false;
      if (s < 0) { s = 0; flat = true; } else if (s > 1) { s = 1; flat = true; }
      const r = 1 - s, s2 = s * s, r2 = r * r;
      w[offset] = r2 * r; w[offset + stride] = 3 * s * r2; w[offset + 2 * stride] = 3 * s2 * r; w[offset + 3 * stride] = s2 * s;
      if (dw) {
        if (flat) { dw[offset] = 0; dw[offset + stride] = 0; dw[offset + 2 * stride] = 0; dw[offset + 3 * stride] = 0; }
        else { dw[offset] = -3 * r2; dw[offset + stride] = 3 * r * (r - 2 * s); dw[offset + 2 * stride] = 3 * s * (2 * r - s); dw[offset + 3 * stride] = 3 * s2; }
      }
      return;
    }
    if (this.kind === 'bspline') {
      const last = this.scale, x = s * last, f = x - Math.floor(x), g = 1 - f, f2 = f * f, f3 = f2 * f;
      w[offset] = (g * g * g) / 6; w[offset + stride] = (3 * f3 - 6 * f2 + 4) / 6;
      w[offset + 2 * stride] = (-3 * f3 + 3 * f2 + 3 * f + 1) / 6; w[offset + 3 * stride] = f3 / 6;
      if (dw) {
        dw[offset] = -0.5 * g * g * last; dw[offset + stride] = (1.5 * f2 - 2 * f) * last;
        dw[offset + 2 * stride] = (-1.5 * f2 + f + 0.5) * last; dw[offset + 3 * stride] = 0.5 * f2 * last;
      }
      return;
    }
    const m = this.m, ws = this.wScratch, ds = this.dScratch;
    this.eval(s, this.idxScratch, ws, dw ? ds : null);
    for (let e = 0; e < m; e++) w[offset + e * stride] = ws[e];
    if (dw) for (let e = 0; e < m; e++) dw[offset + e * stride] = ds[e];
  }

  private evalBernstein(s: number, idx: Int32Array, w: Float64Array, dw: Float64Array | null): void {
    const d = this.n - 1;
    let flat = false;
    if (s < 0) { s = 0; flat = true; } else if (s > 1) { s = 1; flat = true; }
    const r = 1 - s;
    const sp = this.sPow;
    const rp = this.rPow;
    const c = this.binom;
    let p = 1;
    for (let a = 0; a <= d; a++) { sp[a] = p; p *= s; }
    p = 1;
    for (let a = d; a >= 0; a--) { rp[a] = p; p *= r; }
    rp[d + 1] = 0;
    for (let a = 0; a <= d; a++) {
      idx[a] = a;
      w[a] = c[a] * sp[a] * rp[a];
    }
    if (dw) {
      if (flat) {
        for (let a = 0; a <= d; a++) dw[a] = 0;
      } else {
        // d/ds C s^a r^(d−a) = C (a s^(a−1) r^(d−a) − (d−a) s^a r^(d−a−1))
        for (let a = 0; a <= d; a++) {
          const up = a > 0 ? a * sp[a - 1] * rp[a] : 0;
          const down = a < d ? (d - a) * sp[a] * rp[a + 1] : 0;
          dw[a] = c[a] * (up - down);
        }
      }
    }
  }

  private evalLocal(s: number, idx: Int32Array, w: Float64Array, dw: Float64Array | null): void {
    const last = this.scale;
    const x = s * last;
    const cell = Math.floor(x);
    const f = x - cell;
    if (this.kind === 'linear') {
      idx[0] = cell < 0 ? 0 : cell > last ? last : cell;
      idx[1] = cell + 1 < 0 ? 0 : cell + 1 > last ? last : cell + 1;
      w[0] = 1 - f;
      w[1] = f;
      if (dw) { dw[0] = -last; dw[1] = last; }
      return;
    }
    if (this.periodic) {
      const n = this.n;
      for (let a = 0; a < 4; a++) idx[a] = (((cell - 1 + a) % n) + n) % n;
    } else {
      for (let a = 0; a < 4; a++) {
        const q = cell - 1 + a;
        idx[a] = q < 0 ? 0 : q > last ? last : q;
      }
    }
    const f2 = f * f;
    const f3 = f2 * f;
    if (this.kind === 'bspline') {
      const g = 1 - f;
      w[0] = (g * g * g) / 6;
      w[1] = (3 * f3 - 6 * f2 + 4) / 6;
      w[2] = (-3 * f3 + 3 * f2 + 3 * f + 1) / 6;
      w[3] = f3 / 6;
      if (dw) {
        dw[0] = (-0.5 * g * g) * last;
        dw[1] = (1.5 * f2 - 2 * f) * last;
        dw[2] = (-1.5 * f2 + f + 0.5) * last;
        dw[3] = 0.5 * f2 * last;
      }
    } else {
      w[0] = (-f3 + 2 * f2 - f) / 2;
      w[1] = (3 * f3 - 5 * f2 + 2) / 2;
      w[2] = (-3 * f3 + 4 * f2 + f) / 2;
      w[3] = (f3 - f2) / 2;
      if (dw) {
        dw[0] = ((-3 * f2 + 4 * f - 1) / 2) * last;
        dw[1] = ((9 * f2 - 10 * f) / 2) * last;
        dw[2] = ((-9 * f2 + 8 * f + 1) / 2) * last;
        dw[3] = ((3 * f2 - 2 * f) / 2) * last;
      }
    }
  }

  /**
   * The range of nodes a point in bucket `b` can touch, for the incremental path. Buckets are
   * ⌊x⌋ clamped to [−2, n] (so every point outside the box on one side shares a bucket).
   */
  bucketOf(s: number): number {
    if (!this.isLocal) return 0;
    if (this.periodic) { const n = this.n; return ((Math.floor(s * n) % n) + n) % n; }
    const cell = Math.floor(s * (this.n - 1));
    return cell < -2 ? -2 : cell > this.n ? this.n : cell;
  }

  /** Number of buckets on this axis (1 for Bernstein: every point touches every node). */
  get bucketCount(): number {
    return this.periodic ? this.n : this.isLocal ? this.n + 3 : 1;
  }

  /** What bucketOf adds so bucket numbers start at 0 (2 on a clamped local axis). */
  get bucketOffset(): number {
    return this.isLocal && !this.periodic ? 2 : 0;
  }

  /** The nodes a point in bucket `b` (as bucketOf numbers it) can touch. */
  nodesOfBucket(b: number): number[] {
    if (this.periodic) {
      const n = this.n, nodes = new Set<number>();
      for (let a = -1; a <= 2; a++) nodes.add((((b + a) % n) + n) % n);
      return [...nodes];
    }
    const [lo, hi] = this.bucketNodes(b), nodes: number[] = [];
    for (let q = lo; q <= hi; q++) nodes.push(q);
    return nodes;
  }

  /** First and last node a bucket touches (inclusive). */
  bucketNodes(b: number): [number, number] {
    if (!this.isLocal) return [0, this.n - 1];
    const last = this.n - 1;
    const lo = this.kind === 'linear' ? b : b - 1;
    const hi = this.kind === 'linear' ? b + 1 : b + 2;
    return [Math.min(Math.max(lo, 0), last), Math.min(Math.max(hi, 0), last)];
  }
}

export function binomialRow(d: number): Float64Array {
  const row = new Float64Array(d + 1);
  row[0] = 1;
  for (let i = 1; i <= d; i++) row[i] = (row[i - 1] * (d - i + 1)) / i;
  return row;
}
