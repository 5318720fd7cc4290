/**
 * WebAssembly SIMD implementation of the tensor kernels (layouts and contract: tensorLayout.ts; where
 * each region lies in memory: tensorMemory.ts).
 *
 * The kernel (tensorKernels.wat) contracts c innermost, then b, then a, 4 points per iteration
 * (2 with derivatives) in f64x2 lanes, or 8 in f32x4 lanes (`contract32`), with the node values
 * splatted. It uses fixed-width SIMD
 * only (no relaxed-simd), so it runs on Node 20 and current browsers without flags.
 * `TensorKernels.create()` returns null where WebAssembly SIMD is unavailable (see kernels.ts).
 */
import { createKernels } from './kernelInstance.js';
import { binomialInto } from './kernelWeights.js';
import { TensorMemory, type GroupOffsets } from './tensorMemory.js';
import type { CubicKind, TensorContractor } from './tensorLayout.js';
import { TENSOR_KERNELS_WASM } from './tensorKernelsBinary.js';

/** Points per wasm call: a big group is cut into chunks by offsetting the pointers. */
const CHUNK = 4096;

type Contract = (n: number, strideBytes: number, mx: number, my: number, mz: number,
  wx: number, wy: number, wz: number, block: number, out: number) => void;
type ContractWithDerivatives = (n: number, strideBytes: number, mx: number, my: number, mz: number,
  wx: number, wy: number, wz: number, dx: number, dy: number, dz: number, block: number, out: number) => void;
type CubicWeights = (kind: number, n: number, last: number, coord: number, w: number, d: number, strideBytes: number) => void;
type Finish = (n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number,
  index: number, dst: number, count: number) => void;
type FinishRows = (n: number, rest: number, restStrideBytes: number, out: number, outStrideBytes: number, dst: number) => void;

interface KernelExports {
  contract: Contract;
  contractWithDerivatives: ContractWithDerivatives;
  cubicWeights: CubicWeights;
  cubicWeights32: CubicWeights;
  bernsteinWeights32(degree: number, n: number, coord: number, binom: number, tmp: number, tmpStrideBytes: number,
    w: number, strideBytes: number): void;
  finish: Finish;
  finishRows: FinishRows;
  gather(n: number, map: number, src: number, dst: number, rows: number): void;
  contract32: Contract;
  contractWithDerivatives32: ContractWithDerivatives;
  demoteRows(rows: number, n: number, src: number, srcStrideBytes: number, dst: number, dstStrideBytes: number): void;
  finish32: Finish;
  finishRows32: FinishRows;
}

export class TensorKernels extends TensorMemory<KernelExports> implements TensorContractor {
  private constructor(module: WebAssembly.Module) {
    super(module);
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): TensorKernels | null {
    return createKernels(TENSOR_KERNELS_WASM, (module) => new TensorKernels(module));
  }

  /** As cubicWeights, from pointCoords rows from..from+P−1 (read in place) into weight lanes 0..P−1. */
  cubicWeightsFrom(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives: boolean): void {
    if (P <= 0) return;
    const g = this.cubicRows(this.g64, axis, from, P, derivatives);
    // an odd P reads one row further: pointStride ≥ points + 1 leaves room for it
    this.kernels.cubicWeights(kind, (P + 1) & ~1, last, this.pcoords + (axis * this.pointStride + from) * 8, g.w, g.d, this.stride * 8);
  }

  /** As cubicWeightsFrom, rounded into that axis's float32 weight (and derivative) rows. */
  cubicWeightsFrom32(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives = false): void {
    if (P <= 0) return;
    const g = this.cubicRows(this.g32, axis, from, P, derivatives);
    this.kernels.cubicWeights32(kind, (P + 1) & ~1, last, this.pcoords + (axis * this.pointStride + from) * 8, g.w, g.d, this.stride * 4);
  }

  /**
   * The weight (and derivative, else 0) row offsets of `axis` in one precision's group, once the capacity
   * is checked. The callers call their export directly: a call site that sees one wasm function only.
   */
  private cubicRows(g: GroupOffsets, axis: number, from: number, P: number, derivatives: boolean): { w: number; d: number } {
    const cap = axis === 0 ? this.cx : axis === 1 ? this.cy : this.cz;
    if (!(P <= this.stride && cap >= 4 && axis >= 0 && axis <= 2 && (!derivatives || this.cd)
      && from >= 0 && from + P < this.pointStride)) {
      throw new RangeError(`TensorKernels: cubic weights (axis ${axis}, rows ${from}+${P}) exceed the reserved capacity`);
    }
    const w = axis === 0 ? g.wx : axis === 1 ? g.wy : g.wz;
    const d = derivatives ? (axis === 0 ? g.dx : axis === 1 ? g.dy : g.dz) : 0;
    return { w, d };
  }

  /** positions32 of the P points in rows from.. = rest + out rows 0..2 (see the header). */
  finish(from: number, P: number): void {
    if (P <= 0) return;
    this.checkFinish('finish', from, P);
    this.kernels.finish(P, this.prest + from * 8, this.pointStride * 8, this.g64.out, this.stride * 8,
      this.pindex + from * 4, this.ppositions, this.ptargets);
  }

  /** As finish, from out32. */
  finish32(from: number, P: number): void {
    if (P <= 0) return;
    this.checkFinish('finish32', from, P);
    this.kernels.finish32(P, this.prest + from * 8, this.pointStride * 8, this.g32.out, this.stride * 4,
      this.pindex + from * 4, this.ppositions, this.ptargets);
  }

  private checkFinish(name: string, from: number, P: number): void {
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride)) {
      throw new RangeError(`TensorKernels: ${name} (rows ${from}+${P}) exceeds the reserved capacity`);
    }
  }

  /** rows32 triples from..from+P−1 = rest + out rows 0..2 of the P points in rows from.. (in row order). */
  finishRows(from: number, P: number): void {
    if (P <= 0) return;
    this.checkFinishRows('finishRows', from, P);
    this.kernels.finishRows(P, this.prest + from * 8, this.pointStride * 8, this.g64.out, this.stride * 8, this.prows + from * 12);
  }

  /** As finishRows, from out32. */
  finishRows32(from: number, P: number): void {
    if (P <= 0) return;
    this.checkFinishRows('finishRows32', from, P);
    this.kernels.finishRows32(P, this.prest + from * 8, this.pointStride * 8, this.g32.out, this.stride * 4, this.prows + from * 12);
  }

  private checkFinishRows(name: string, from: number, P: number): void {
    if (!(P <= this.stride && from >= 0 && from + P <= this.pointStride && from + P <= this.ptargets + 1)) {
      throw new RangeError(`TensorKernels: ${name} (rows ${from}+${P}) exceeds the reserved capacity`);
    }
  }

  /** positions32[3i + comp] = rows32[3·pointMap[i] + comp] for i in 0..targets−1 (map entries < targets + 1). */
  gather(targets: number): void {
    if (targets <= 0) return;
    if (!(targets <= this.ptargets)) throw new RangeError(`TensorKernels: gather of ${targets} points exceeds the reserved capacity`);
    this.kernels.gather(targets, this.pmap, this.prows, this.ppositions, this.ptargets + 1);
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
    const a = this.g64, b = this.g32;
    const tmp = axis === 0 ? a.wx : axis === 1 ? a.wy : a.wz;
    const w = axis === 0 ? b.wx : axis === 1 ? b.wy : b.wz;
    this.kernels.bernsteinWeights32(d, (P + 1) & ~1, this.pcoords + (axis * this.pointStride + from) * 8, this.pbinom,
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
    const a = this.g64, b = this.g32;
    this.kernels.demoteRows(rows, n, axis === 0 ? a.wx : axis === 1 ? a.wy : a.wz, sb,
      axis === 0 ? b.wx : axis === 1 ? b.wy : b.wz, sb32);
    if (derivatives) {
      this.kernels.demoteRows(rows, n, axis === 0 ? a.dx : axis === 1 ? a.dy : a.dz, sb,
        axis === 0 ? b.dx : axis === 1 ? b.dy : b.dz, sb32);
    }
  }

  /** out rows 0..2 = D for points 0..P-1 (see the header). Allocates nothing. */
  contract(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, false);
    const n = (P + 3) & ~3, sb = this.stride * 8, g = this.g64, k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 8;
      k.contract(Math.min(CHUNK, n - p0), sb, mx, my, mz, g.wx + o, g.wy + o, g.wz + o, g.block, g.out + o);
    }
  }

  /** out32 rows 0..2 = D for points 0..P−1 from wx32, wy32, wz32 and block32. Allocates nothing. */
  contract32(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, false);
    // 8 points an iteration: n ≤ stride, strides are multiples of 8
    const n = (P + 7) & ~7, sb = this.stride * 4, g = this.g32, k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 4;
      k.contract32(Math.min(CHUNK, n - p0), sb, mx, my, mz, g.wx + o, g.wy + o, g.wz + o, g.block, g.out + o);
    }
  }

  /** out rows 0..11 = D, ∂D/∂s, ∂D/∂t, ∂D/∂u for points 0..P-1. Allocates nothing. */
  contractWithDerivatives(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, true);
    const n = (P + 3) & ~3, sb = this.stride * 8, g = this.g64, k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 8;
      k.contractWithDerivatives(Math.min(CHUNK, n - p0), sb, mx, my, mz, g.wx + o, g.wy + o, g.wz + o,
        g.dx + o, g.dy + o, g.dz + o, g.block, g.out + o);
    }
  }

  /** out32 rows 0..11 = D, ∂D/∂s, ∂D/∂t, ∂D/∂u from the float32 weights, derivative weights and block32. */
  contractWithDerivatives32(P: number, mx: number, my: number, mz: number): void {
    if (P <= 0) return;
    this.check(P, mx, my, mz, true);
    const n = (P + 3) & ~3, sb = this.stride * 4, g = this.g32, k = this.kernels;
    for (let p0 = 0; p0 < n; p0 += CHUNK) {
      const o = p0 * 4;
      k.contractWithDerivatives32(Math.min(CHUNK, n - p0), sb, mx, my, mz, g.wx + o, g.wy + o, g.wz + o,
        g.dx + o, g.dy + o, g.dz + o, g.block, g.out + o);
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
