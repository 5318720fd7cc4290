/**
 * The memory layout of the wasm tensor kernels (tensorLayout.ts describes it): where each region of a
 * group (f64 and f32 weights, out rows, node block) and of the point rows lies in the instance's memory,
 * the typed-array views over them, and reserve / reservePoints that grow it. TensorKernels.ts adds the
 * kernel calls.
 */
import { KernelInstance, WASM32_BYTES } from './kernelInstance.js';
import { strideFor } from './tensorLayout.js';

const EMPTY = new Float64Array(0);
const EMPTY_I32 = new Int32Array(0);
const EMPTY_F32 = new Float32Array(0);

/** Byte offsets of one precision's group: weights, derivative weights, out rows, node block. */
export interface GroupOffsets {
  wx: number; wy: number; wz: number;
  dx: number; dy: number; dz: number;
  out: number; block: number;
}

const NO_GROUP: GroupOffsets = { wx: 0, wy: 0, wz: 0, dx: 0, dy: 0, dz: 0, out: 0, block: 0 };

/** Lays out one precision's group from `at` (rows of stride·bytes, 32-byte aligned); returns its end. */
function layGroup(at: number, stride: number, bytes: number, cx: number, cy: number, cz: number, cd: boolean): { g: GroupOffsets; end: number } {
  const row = stride * bytes;
  // weights first, then out, then the block
  const wx = at; at += cx * row;
  const wy = at; at += cy * row;
  const wz = at; at += cz * row;
  const dx = at; if (cd) at += cx * row;
  const dy = at; if (cd) at += cy * row;
  const dz = at; if (cd) at += cz * row;
  const out = at; at += (cd ? 12 : 3) * row;
  const block = at; at += cx * cy * cz * 3 * bytes;
  return { g: { wx, wy, wz, dx, dy, dz, out, block }, end: at };
}

export class TensorMemory<E> {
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

  protected readonly wasm: KernelInstance<E>;
  // capacities of the current layout
  protected cx = 0; protected cy = 0; protected cz = 0; protected cd = false;
  /** Byte offsets of the f64 group and of its float32 twin. */
  protected g64: GroupOffsets = NO_GROUP;
  protected g32: GroupOffsets = NO_GROUP;
  /** Binomial row for bernsteinWeightsFrom32 (max(cx, cy, cz) f64). */
  protected pbinom = 0; protected binom = EMPTY;
  // point rows: capacity in targets, byte offset and size of the point area (after the group area)
  protected ptargets = 0; protected ppoints = 0; private pointBytes = 0;
  /** Byte offsets in memory of the point rows' regions (the views of the same names; see pointViews). */
  protected pcoords = 0; protected prest = 0; protected pindex = 0; protected ppositions = 0;
  protected prows = 0; protected pmap = 0;

  protected constructor(module: WebAssembly.Module) {
    this.wasm = new KernelInstance<E>(module, 'TensorKernels');
  }

  protected get kernels(): E {
    return this.wasm.exports;
  }

  /** Drops the memory and the instance (the garbage collector frees them); every view becomes empty. */
  dispose(): void {
    this.wasm.dispose();
    this.stride = 0; this.pointStride = 0;
    this.cx = this.cy = this.cz = 0; this.cd = false;
    this.ptargets = 0; this.pointBytes = 0;
    this.wx = this.wy = this.wz = this.dx = this.dy = this.dz = this.block = this.out = EMPTY;
    this.wx32 = this.wy32 = this.wz32 = this.dx32 = this.dy32 = this.dz32 = this.block32 = this.out32 = EMPTY_F32;
    this.pointCoords = this.pointRest = this.binom = EMPTY;
    this.pointIndex = this.pointMap = EMPTY_I32;
    this.positions32 = this.rows32 = EMPTY_F32;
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
    const f64 = layGroup(0, stride, 8, cx, cy, cz, cd);
    // the float32 group: rows of stride·4 bytes (a multiple of 32: stride is a multiple of 8)
    const f32 = layGroup(f64.end, stride, 4, cx, cy, cz, cd);
    const pbinom = align(f32.end);
    const ppoints = align(pbinom + Math.max(cx, cy, cz) * 8);
    const at = ppoints + this.pointBytes;
    if (at > WASM32_BYTES) throw new RangeError(`TensorKernels: a group of ${points} points needs ${at} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(at);
    // the point rows move with the end of the group area
    if (this.pointBytes > 0 && ppoints !== this.ppoints) {
      new Uint8Array(this.wasm.memory.buffer).copyWithin(ppoints, this.ppoints, this.ppoints + this.pointBytes);
    }
    this.ppoints = ppoints;
    this.stride = stride;
    this.cx = cx; this.cy = cy; this.cz = cz; this.cd = cd;
    this.g64 = f64.g; this.g32 = f32.g;
    this.pbinom = pbinom;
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
    const bytes = rowsOffset(ps, pt) + align((pt + 1) * 12) + pt * 4;
    const end = this.ppoints + bytes;
    if (end > WASM32_BYTES) throw new RangeError(`TensorKernels: ${points} point rows need ${end} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(end);
    this.pointStride = ps; this.ptargets = pt; this.pointBytes = bytes;
    this.groupViews();
    this.pointViews();
    return this;
  }

  /** Re-creates the group views over the current buffer (after a grow detached them). */
  private groupViews(): void {
    if (this.stride === 0) return;
    const buf = this.wasm.memory.buffer, stride = this.stride, cd = this.cd;
    const a = this.g64, b = this.g32, nodes = this.cx * this.cy * this.cz * 3;
    this.wx = new Float64Array(buf, a.wx, this.cx * stride);
    this.wy = new Float64Array(buf, a.wy, this.cy * stride);
    this.wz = new Float64Array(buf, a.wz, this.cz * stride);
    this.dx = cd ? new Float64Array(buf, a.dx, this.cx * stride) : EMPTY;
    this.dy = cd ? new Float64Array(buf, a.dy, this.cy * stride) : EMPTY;
    this.dz = cd ? new Float64Array(buf, a.dz, this.cz * stride) : EMPTY;
    this.out = new Float64Array(buf, a.out, (cd ? 12 : 3) * stride);
    this.block = new Float64Array(buf, a.block, nodes);
    this.wx32 = new Float32Array(buf, b.wx, this.cx * stride);
    this.wy32 = new Float32Array(buf, b.wy, this.cy * stride);
    this.wz32 = new Float32Array(buf, b.wz, this.cz * stride);
    this.dx32 = cd ? new Float32Array(buf, b.dx, this.cx * stride) : EMPTY_F32;
    this.dy32 = cd ? new Float32Array(buf, b.dy, this.cy * stride) : EMPTY_F32;
    this.dz32 = cd ? new Float32Array(buf, b.dz, this.cz * stride) : EMPTY_F32;
    this.out32 = new Float32Array(buf, b.out, (cd ? 12 : 3) * stride);
    this.block32 = new Float32Array(buf, b.block, nodes);
    this.binom = new Float64Array(buf, this.pbinom, Math.max(this.cx, this.cy, this.cz));
  }

  private pointViews(): void {
    if (this.pointStride === 0) return;
    const buf = this.wasm.memory.buffer, ps = this.pointStride, at = this.ppoints;
    this.pcoords = at;
    this.prest = at + 3 * ps * 8;
    this.pindex = at + 6 * ps * 8;
    this.ppositions = at + align(6 * ps * 8 + ps * 4);
    this.prows = at + rowsOffset(ps, this.ptargets);
    this.pmap = this.prows + align((this.ptargets + 1) * 12);
    this.pointCoords = new Float64Array(buf, this.pcoords, 3 * ps);
    this.pointRest = new Float64Array(buf, this.prest, 3 * ps);
    this.pointIndex = new Int32Array(buf, this.pindex, ps);
    this.positions32 = new Float32Array(buf, this.ppositions, 3 * this.ptargets);
    this.rows32 = new Float32Array(buf, this.prows, 3 * (this.ptargets + 1));
    this.pointMap = new Int32Array(buf, this.pmap, this.ptargets);
  }
}

/** Byte offset of rows32 in the point area. */
function rowsOffset(ps: number, pt: number): number {
  return align(align(6 * ps * 8 + ps * 4) + pt * 12);
}

/** Rounds a byte offset up to 32. */
function align(bytes: number): number {
  return (bytes + 31) & ~31;
}
