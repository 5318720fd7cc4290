/**
 * WebAssembly SIMD implementation of the tensor kernels (layouts and contract: tensorLayout.ts).
 *
 * The kernel (tensorKernels.wat) contracts c innermost, then b, then a, 4 points per iteration
 * (2 with derivatives) in f64x2 lanes, or 8 in f32x4 lanes (`contract32`), with the node values
 * splatted. It uses fixed-width SIMD
 * only (no relaxed-simd), so it runs on Node 20 and current browsers without flags.
 * `TensorKernels.create()` returns null where WebAssembly SIMD is unavailable (see kernels.ts).
 */
import { decodeBase64 } from './decodeBase64.js';
import { binomialInto } from './kernelWeights.js';
import { strideFor, type CubicKind, type TensorContractor } from './tensorLayout.js';
import { TENSOR_KERNELS_WASM } from './tensorKernelsBinary.js';

/** Points per wasm call: a big group is cut into chunks by offsetting the pointers. */
const CHUNK = 4096;
const PAGE = 65536;
const EMPTY = new Float64Array(0);

interface KernelExports {
  contract(n: number, strideBytes: number, mx: number, my: number, mz: number,
    wx: number, wy: number, wz: number, block: number, out: number): void;
  contractWithDerivatives(n: number, strideBytes: number, mx: number, my: number, mz: number,
    wx: number, wy: number, wz: number, dx: number, dy: number, dz: number,
    block: number, out: number): void;
  cubicWeights(kind: number, n: number, last: number, coord: number, w: number, d: number, strideBytes: number): void;
  cubicWeights32(kind: number, n: number, last: number, coord: number, w: number, d: number, strideBytes: number): void;
  bernsteinWeights32(degree: number, n: number, coord: number, binom: number, tmp: number, tmpStrideBytes: number,
    w: number, strideBytes: number): void;
  finish(n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number,
    index: number, dst: number, count: number): void;
  finishRows(n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number, dst: number): void;
  gather(n: number, map: number, src: number, dst: number, rows: number): void;
  contract32(n: number, strideBytes: number, mx: number, my: number, mz: number,
    wx: number, wy: number, wz: number, block: number, out: number): void;
  contractWithDerivatives32(n: number, strideBytes: number, mx: number, my: number, mz: number,
    wx: number, wy: number, wz: number, dx: number, dy: number, dz: number,
    block: number, out: number): void;
  demoteRows(rows: number, n: number, src: number, srcStrideBytes: number, dst: number, dstStrideBytes: number): void;
  finish32(n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number,
    index: number, dst: number, count: number): void;
  finishRows32(n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number, dst: number): void;
}

const EMPTY_I32 = new Int32Array(0);
const EMPTY_F32 = new Float32Array(0);

export class TensorKernels implements TensorContractor {
  /** Capacity stride of the point axis, in points. */
  stride = 0;
  wx = EMPTY; wy = EMPTY; wz = EMPTY;
  dx = EMPTY; dy = EMPTY; dz = EMPTY;
  block = EMPTY;
  out = EMPTY;
  wx32 = EMPTY_F32; wy32 = EMPTY_F32; wz32 = EMPTY_F32;
  dx32 = EMPTY_F32; dy32 = EMPTY_F32; dz32 = EMPTY_F32;
  block32 = EMPTY_F32;
  out32 = EMPTY_F32;
  pointStride = 0;
  pointCoords = EMPTY; pointRest = EMPTY;
  pointIndex = EMPTY_I32;
  positions32 = EMPTY_F32;
  rows32 = EMPTY_F32;
  pointMap = EMPTY_I32;

  /** The wasm memory and the instance's exports; null once disposed. */
  private live: { memory: WebAssembly.Memory; kernels: KernelExports } | null;
  // capacities of the current layout
  private cx = 0; private cy = 0; private cz = 0; private cd = false;
  // byte offsets of the current layout
  private pwx = 0; private pwy = 0; private pwz = 0;
  private pdx = 0; private pdy = 0; private pdz = 0;
  private pblock = 0; private pout = 0;
  private pwx32 = 0; private pwy32 = 0; private pwz32 = 0; private pblock32 = 0; private pout32 = 0;
  private pdx32 = 0; private pdy32 = 0; private pdz32 = 0;
  /** Binomial row for bernsteinWeightsFrom32 (max(cx, cy, cz) f64). */
  private pbinom = 0; private binom = EMPTY;
  // point rows: capacity in targets, byte offset and size of the point area (after the group area)
  private ptargets = 0; private ppoints = 0; private pointBytes = 0;

  private constructor(module: WebAssembly.Module) {
    const memory = new WebAssembly.Memory({ initial: 1 });
    const instance = new WebAssembly.Instance(module, { env: { memory } });
    this.live = { memory, kernels: instance.exports as unknown as KernelExports };
  }

  private get memory(): WebAssembly.Memory {
    if (!this.live) throw new RangeError('TensorKernels: used after dispose()');
    return this.live.memory;
  }

  private get kernels(): KernelExports {
    if (!this.live) throw new RangeError('TensorKernels: used after dispose()');
    return this.live.kernels;
  }

  /** Drops the memory and the instance (the garbage collector frees them); every view becomes empty. */
  dispose(): void {
    this.live = null;
    this.stride = 0; this.pointStride = 0;
    this.cx = this.cy = this.cz = 0; this.cd = false;
    this.ptargets = 0; this.pointBytes = 0;
    this.wx = this.wy = this.wz = this.dx = this.dy = this.dz = this.block = this.out = EMPTY;
    this.wx32 = this.wy32 = this.wz32 = this.dx32 = this.dy32 = this.dz32 = this.block32 = this.out32 = EMPTY_F32;
    this.pointCoords = this.pointRest = this.binom = EMPTY;
    this.pointIndex = this.pointMap = EMPTY_I32;
    this.positions32 = this.rows32 = EMPTY_F32;
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): TensorKernels | null {
    if (typeof WebAssembly !== 'object' || typeof WebAssembly.validate !== 'function') return null;
    let bytes: Uint8Array<ArrayBuffer>;
    try {
      bytes = decodeBase64(TENSOR_KERNELS_WASM);
      if (!WebAssembly.validate(bytes)) return null;
      return new TensorKernels(new WebAssembly.Module(bytes));
    } catch {
      return null;
    }
  }

  /**
   * Makes room for a group of `points` points and an mx×my×mz node block (plus derivative
   * weights and 12 out rows when `derivatives`). Capacities only grow. Returns this; re-read the
   * views and `stride` afterwards.
   */
  reserve(points: number, mx: number, my: number, mz: number, derivatives: boolean): this {
    const need = strideFor(points);
    if (need <= this.stride && mx <= this.cx && my <= this.cy && mz <= this.cz
      && (!derivatives || this.cd)) return this;
    const stride = Math.max(need, this.stride);
    const cx = Math.max(mx, this.cx, 1), cy = Math.max(my, this.cy, 1), cz = Math.max(mz, this.cz, 1);
    const cd = derivatives || this.cd;
    const row = stride * 8;
    // weights first (32-byte aligned rows), then out, then the block
    let at = 0;
    const pwx = at; at += cx * row;
    const pwy = at; at += cy * row;
    const pwz = at; at += cz * row;
    const pdx = at; if (cd) at += cx * row;
    const pdy = at; if (cd) at += cy * row;
    const pdz = at; if (cd) at += cz * row;
    const pout = at; at += (cd ? 12 : 3) * row;
    const pblock = at; at += cx * cy * cz * 3 * 8;
    // the float32 group: rows of stride·4 bytes (a multiple of 32: stride is a multiple of 8)
    const row32 = stride * 4;
    const pwx32 = at; at += cx * row32;
    const pwy32 = at; at += cy * row32;
    const pwz32 = at; at += cz * row32;
    const pdx32 = at; if (cd) at += cx * row32;
    const pdy32 = at; if (cd) at += cy * row32;
    const pdz32 = at; if (cd) at += cz * row32;
    const pout32 = at; at += (cd ? 12 : 3) * row32;
    const pblock32 = at; at += cx * cy * cz * 3 * 4;
    const pbinom = align(at); at = pbinom + Math.max(cx, cy, cz) * 8;
    const ppoints = align(at);
    at = ppoints + this.pointBytes;
    if (at > 0xffff_0000) throw new RangeError(`TensorKernels: a group of ${points} points needs ${at} bytes, over the 4 GiB of wasm32`);
    this.grow(at);
    // the point rows move with the end of the group area
    if (this.pointBytes > 0 && ppoints !== this.ppoints) {
      new Uint8Array(this.memory.buffer).copyWithin(ppoints, this.ppoints, this.ppoints + this.pointBytes);
    }
    this.ppoints = ppoints;

    this.stride = stride;
    this.cx = cx; this.cy = cy; this.cz = cz; this.cd = cd;
    this.pwx = pwx; this.pwy = pwy; this.pwz = pwz;
    this.pdx = pdx; this.pdy = pdy; this.pdz = pdz;
    this.pout = pout; this.pblock = pblock;
    this.pwx32 = pwx32; this.pwy32 = pwy32; this.pwz32 = pwz32; this.pout32 = pout32; this.pblock32 = pblock32;
    this.pbinom = pbinom;
    this.pdx32 = pdx32; this.pdy32 = pdy32; this.pdz32 = pdz32;
    this.groupViews();
    this.pointViews();
    return this;
  }

  /**
   * Makes room for `points` point rows (coordinates, rest positions, indices) and a float32
   * position array of `targets` points. Capacities only grow; contents are not kept when they
   * do (nor are the group views: re-read every view afterwards).
   */
  reservePoints(points: number, targets: number): this {
    const need = strideFor(points + 1);
    if (need <= this.pointStride && targets <= this.ptargets) return this;
    const ps = Math.max(need, this.pointStride), pt = Math.max(targets, this.ptargets);
    const bytes = this.rowsOffset(ps, pt) + align((pt + 1) * 12) + pt * 4;
    const end = this.ppoints + bytes;
    if (end > 0xffff_0000) throw new RangeError(`TensorKernels: ${points} point rows need ${end} bytes, over the 4 GiB of wasm32`);
    this.grow(end);
    this.pointStride = ps; this.ptargets = pt; this.pointBytes = bytes;
    this.groupViews();
    this.pointViews();
    return this;
  }

  /** As cubicWeights, from pointCoords rows from..from+P−1 (read in place) into weight lanes 0..P−1. */
  cubicWeightsFrom(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives: boolean): void {
    if (P <= 0) return;
    const cap = axis === 0 ? this.cx : axis === 1 ? this.cy : this.cz;
    if (!(P <= this.stride && cap >= 4 && axis >= 0 && axis <= 2 && (!derivatives || this.cd)
      && from >= 0 && from + P < this.pointStride)) {
      throw new RangeError(`TensorKernels: cubic weights (axis ${axis}, rows ${from}+${P}) exceed the reserved capacity`);
    }
    const sb = this.stride * 8;
    const w = axis === 0 ? this.pwx : axis === 1 ? this.pwy : this.pwz;
    const d = derivatives ? (axis === 0 ? this.pdx : axis === 1 ? this.pdy : this.pdz) : 0;
    // an odd P reads one row further: pointStride ≥ points + 1 leaves room for it
    this.kernels.cubicWeights(kind, (P + 1) & ~1, last, this.ppoints + (axis * this.pointStride + from) * 8, w, d, sb);
  }

  /** positions32 of the P points in rows from.. = rest + out rows 0..2 (see the header). */
  finish(from: number, P: number): void {
    if (P <= 0) return;
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride)) {
      throw new RangeError(`TensorKernels: finish (rows ${from}+${P}) exceeds the reserved capacity`);
    }
    const ps = this.pointStride;
    this.kernels.finish(P, this.ppoints + (3 * ps + from) * 8, ps * 8, this.pout, this.stride * 8,
      this.ppoints + 6 * ps * 8 + from * 4, this.ppoints + align(6 * ps * 8 + ps * 4), this.ptargets);
  }

  /** rows32 triples from..from+P−1 = rest + out rows 0..2 of the P points in rows from.. (in row order). */
  finishRows(from: number, P: number): void {
    if (P <= 0) return;
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride && from + P <= this.ptargets + 1)) {
      throw new RangeError(`TensorKernels: finishRows (rows ${from}+${P}) exceeds the reserved capacity`);
    }
    const ps = this.pointStride;
    this.kernels.finishRows(P, this.ppoints + (3 * ps + from) * 8, ps * 8, this.pout, this.stride * 8,
      this.ppoints + this.rowsOffset(ps, this.ptargets) + from * 12);
  }

  /** positions32[3i + comp] = rows32[3·pointMap[i] + comp] for i in 0..targets−1 (map entries < targets + 1). */
  gather(targets: number): void {
    if (targets <= 0) return;
    if (!(targets <= this.ptargets)) throw new RangeError(`TensorKernels: gather of ${targets} points exceeds the reserved capacity`);
    const ps = this.pointStride, pt = this.ptargets, rows = this.ppoints + this.rowsOffset(ps, pt);
    this.kernels.gather(targets, rows + align((pt + 1) * 12), rows, this.ppoints + align(6 * ps * 8 + ps * 4), pt + 1);
  }

  /** As cubicWeightsFrom, rounded into that axis's float32 weight (and derivative) rows. */
  cubicWeightsFrom32(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives = false): void {
    if (P <= 0) return;
    const cap = axis === 0 ? this.cx : axis === 1 ? this.cy : this.cz;
    if (!(P <= this.stride && cap >= 4 && axis >= 0 && axis <= 2 && (!derivatives || this.cd) && from >= 0 && from + P < this.pointStride)) {
      throw new RangeError(`TensorKernels: cubic weights (axis ${axis}, rows ${from}+${P}) exceed the reserved capacity`);
    }
    const w = axis === 0 ? this.pwx32 : axis === 1 ? this.pwy32 : this.pwz32;
    const d = derivatives ? (axis === 0 ? this.pdx32 : axis === 1 ? this.pdy32 : this.pdz32) : 0;
    // an odd P reads one row further: pointStride ≥ points + 1 leaves room for it
    this.kernels.cubicWeights32(kind, (P + 1) & ~1, last, this.ppoints + (axis * this.pointStride + from) * 8, w, d, this.stride * 4);
  }

  /**
   * Bernstein weights with n points (n rows) of one axis from pointCoords rows from..from+P−1, as
   * AxisBasis.eval computes them in f64, rounded into that axis's float32 rows — those under 2^-36
   * as 0, so that contract32 meets no denormal products near the lattice's corners (its f64 rows
   * are overwritten: scratch). Needs n ≤ the axis's reserved rows.
   */
  bernsteinWeightsFrom32(axis: number, from: number, P: number, n: number): void {
    if (P <= 0) return;
    const cap = axis === 0 ? this.cx : axis === 1 ? this.cy : this.cz;
    if (!(P <= this.stride && n >= 1 && n <= cap && axis >= 0 && axis <= 2 && from >= 0 && from + P < this.pointStride)) {
      throw new RangeError(`TensorKernels: Bernstein weights (axis ${axis}, n=${n}, rows ${from}+${P}) exceed the reserved capacity`);
    }
    const d = n - 1;
    binomialInto(this.binom, d);
    const tmp = axis === 0 ? this.pwx : axis === 1 ? this.pwy : this.pwz;
    const w = axis === 0 ? this.pwx32 : axis === 1 ? this.pwy32 : this.pwz32;
    this.kernels.bernsteinWeights32(d, (P + 1) & ~1, this.ppoints + (axis * this.pointStride + from) * 8, this.pbinom,
      tmp, this.stride * 8, w, this.stride * 4);
  }

  /**
   * Float32 weight rows 0..rows−1 of one axis = its f64 rows rounded, points 0..P−1 (padding lanes
   * too); the derivative rows as well when `derivatives`.
   */
  weightsTo32(axis: number, rows: number, P: number, derivatives = false): void {
    if (P <= 0 || rows <= 0) return;
    const cap = axis === 0 ? this.cx : axis === 1 ? this.cy : this.cz;
    if (!(P <= this.stride && rows <= cap && axis >= 0 && axis <= 2 && (!derivatives || this.cd))) {
      throw new RangeError(`TensorKernels: weightsTo32 (axis ${axis}, ${rows} rows, P=${P}) exceeds the reserved capacity`);
    }
    const n = (P + 3) & ~3, sb = this.stride * 8, sb32 = this.stride * 4;
    this.kernels.demoteRows(rows, n, axis === 0 ? this.pwx : axis === 1 ? this.pwy : this.pwz, sb,
      axis === 0 ? this.pwx32 : axis === 1 ? this.pwy32 : this.pwz32, sb32);
    if (derivatives) {
      this.kernels.demoteRows(rows, n, axis === 0 ? this.pdx : axis === 1 ? this.pdy : this.pdz, sb,
        axis === 0 ? this.pdx32 : axis === 1 ? this.pdy32 : this.pdz32, sb32);
    }
  }

  /** out32 rows 0..2 = D for points 0..P−1 from wx32, wy32, wz32 and block32. Allocates nothing. */
  contract32(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, false);
    const n = (P + 7) & ~7; // ≤ stride: strides are multiples of 8
    const sb = this.stride * 4;
    const k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 4;
      k.contract32(Math.min(CHUNK, n - p0), sb, mx, my, mz,
        this.pwx32 + o, this.pwy32 + o, this.pwz32 + o, this.pblock32, this.pout32 + o);
    }
  }

  /** out32 rows 0..11 = D, ∂D/∂s, ∂D/∂t, ∂D/∂u from the float32 weights, derivative weights and block32. */
  contractWithDerivatives32(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, true);
    const n = (P + 3) & ~3;
    const sb = this.stride * 4;
    const k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 4;
      k.contractWithDerivatives32(Math.min(CHUNK, n - p0), sb, mx, my, mz,
        this.pwx32 + o, this.pwy32 + o, this.pwz32 + o, this.pdx32 + o, this.pdy32 + o, this.pdz32 + o,
        this.pblock32, this.pout32 + o);
    }
  }

  /** As finish, from out32. */
  finish32(from: number, P: number): void {
    if (P <= 0) return;
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride)) {
      throw new RangeError(`TensorKernels: finish32 (rows ${from}+${P}) exceeds the reserved capacity`);
    }
    const ps = this.pointStride;
    this.kernels.finish32(P, this.ppoints + (3 * ps + from) * 8, ps * 8, this.pout32, this.stride * 4,
      this.ppoints + 6 * ps * 8 + from * 4, this.ppoints + align(6 * ps * 8 + ps * 4), this.ptargets);
  }

  /** As finishRows, from out32. */
  finishRows32(from: number, P: number): void {
    if (P <= 0) return;
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride && from + P <= this.ptargets + 1)) {
      throw new RangeError(`TensorKernels: finishRows32 (rows ${from}+${P}) exceeds the reserved capacity`);
    }
    const ps = this.pointStride;
    this.kernels.finishRows32(P, this.ppoints + (3 * ps + from) * 8, ps * 8, this.pout32, this.stride * 4,
      this.ppoints + this.rowsOffset(ps, this.ptargets) + from * 12);
  }

  /** Byte offset of rows32 in the point area. */
  private rowsOffset(ps: number, pt: number): number {
    return align(align(6 * ps * 8 + ps * 4) + pt * 12);
  }

  private grow(bytes: number): void {
    const pages = Math.ceil(bytes / PAGE);
    const have = this.memory.buffer.byteLength / PAGE;
    if (pages > have) this.memory.grow(pages - have);
  }

  /** Re-creates the group views over the current buffer (after a grow detached them). */
  private groupViews(): void {
    if (this.stride === 0) return;
    const buf = this.memory.buffer, stride = this.stride, cd = this.cd;
    this.wx = new Float64Array(buf, this.pwx, this.cx * stride);
    this.wy = new Float64Array(buf, this.pwy, this.cy * stride);
    this.wz = new Float64Array(buf, this.pwz, this.cz * stride);
    this.dx = cd ? new Float64Array(buf, this.pdx, this.cx * stride) : EMPTY;
    this.dy = cd ? new Float64Array(buf, this.pdy, this.cy * stride) : EMPTY;
    this.dz = cd ? new Float64Array(buf, this.pdz, this.cz * stride) : EMPTY;
    this.out = new Float64Array(buf, this.pout, (cd ? 12 : 3) * stride);
    this.block = new Float64Array(buf, this.pblock, this.cx * this.cy * this.cz * 3);
    this.wx32 = new Float32Array(buf, this.pwx32, this.cx * stride);
    this.wy32 = new Float32Array(buf, this.pwy32, this.cy * stride);
    this.wz32 = new Float32Array(buf, this.pwz32, this.cz * stride);
    this.dx32 = cd ? new Float32Array(buf, this.pdx32, this.cx * stride) : EMPTY_F32;
    this.dy32 = cd ? new Float32Array(buf, this.pdy32, this.cy * stride) : EMPTY_F32;
    this.dz32 = cd ? new Float32Array(buf, this.pdz32, this.cz * stride) : EMPTY_F32;
    this.out32 = new Float32Array(buf, this.pout32, (cd ? 12 : 3) * stride);
    this.block32 = new Float32Array(buf, this.pblock32, this.cx * this.cy * this.cz * 3);
    this.binom = new Float64Array(buf, this.pbinom, Math.max(this.cx, this.cy, this.cz));
  }

  private pointViews(): void {
    if (this.pointStride === 0) return;
    const buf = this.memory.buffer, ps = this.pointStride, at = this.ppoints;
    this.pointCoords = new Float64Array(buf, at, 3 * ps);
    this.pointRest = new Float64Array(buf, at + 3 * ps * 8, 3 * ps);
    this.pointIndex = new Int32Array(buf, at + 6 * ps * 8, ps);
    this.positions32 = new Float32Array(buf, at + align(6 * ps * 8 + ps * 4), 3 * this.ptargets);
    const rows = at + this.rowsOffset(ps, this.ptargets);
    this.rows32 = new Float32Array(buf, rows, 3 * (this.ptargets + 1));
    this.pointMap = new Int32Array(buf, rows + align((this.ptargets + 1) * 12), this.ptargets);
  }

  /** out rows 0..2 = D for points 0..P-1 (see the header). Allocates nothing. */
  contract(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, false);
    const n = (P + 3) & ~3;
    const sb = this.stride * 8;
    const k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 8;
      k.contract(Math.min(CHUNK, n - p0), sb, mx, my, mz,
        this.pwx + o, this.pwy + o, this.pwz + o, this.pblock, this.pout + o);
    }
  }

  /** out rows 0..11 = D, ∂D/∂s, ∂D/∂t, ∂D/∂u for points 0..P-1. Allocates nothing. */
  contractWithDerivatives(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, true);
    const n = (P + 3) & ~3;
    const sb = this.stride * 8;
    const k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 8;
      k.contractWithDerivatives(Math.min(CHUNK, n - p0), sb, mx, my, mz,
        this.pwx + o, this.pwy + o, this.pwz + o, this.pdx + o, this.pdy + o, this.pdz + o,
        this.pblock, this.pout + o);
    }
  }

  /** The kernels trust their arguments; a bad one would write over other regions. */
  private check(P: number, mx: number, my: number, mz: number, derivatives: boolean): void {
    if (!(P <= this.stride && mx >= 1 && my >= 1 && mz >= 1
      && mx <= this.cx && my <= this.cy && mz <= this.cz && (!derivatives || this.cd))) {
      throw new RangeError(`TensorKernels: group (P=${P}, ${mx}×${my}×${mz}${derivatives ? ', derivatives' : ''}) exceeds the reserved capacity`);
    }
  }
}

/** Rounds a byte offset up to 32. */
function align(bytes: number): number {
  return (bytes + 31) & ~31;
}
