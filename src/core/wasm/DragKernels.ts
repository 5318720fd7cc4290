/**
 * WebAssembly SIMD implementation of the drag kernels (layouts and contract: dragLayout.ts).
 *
 * The kernels (dragKernels.wat) process 4 points per iteration in f32x4 lanes, with fixed-width
 * SIMD only (no relaxed-simd), so they run on Node 20 and current browsers without flags.
 * `DragKernels.create()` returns null where WebAssembly SIMD is unavailable (see kernels.ts).
 */
import { checkDrag, nextDragLayout, NO_DRAG_LAYOUT, sameBase, type DragKernel, type DragLayout } from './dragLayout.js';
import { DRAG_KERNELS_WASM } from './dragKernelsBinary.js';
import { createKernels, KernelInstance, WASM32_BYTES } from './kernelInstance.js';

const EMPTY = new Float32Array(0);

interface KernelExports {
  dragPositions(nb: number, wx: number, wy: number, wz: number, pos: number,
    ex: number, ey: number, ez: number): void;
  dragWithNormals(nb: number, sb: number, wx: number, wy: number, wz: number,
    dx: number, dy: number, dz: number, pos: number, J: number, rn: number, nrm: number, det: number,
    ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, write: number): void;
  dragWithPointDuals(nb: number, sb: number, wx: number, wy: number, wz: number,
    dx: number, dy: number, dz: number, pos: number, J: number, rn: number, nrm: number, det: number,
    ex: number, ey: number, ez: number, duals: number, write: number): void;
}

export class DragKernels implements DragKernel {
  /** Capacity stride of the point axis, in points. */
  stride = 0;
  wx = EMPTY; wy = EMPTY; wz = EMPTY;
  dx = EMPTY; dy = EMPTY; dz = EMPTY;
  positions = EMPTY;
  J = EMPTY;
  restNormals = EMPTY;
  normals = EMPTY;
  detJ = EMPTY;
  duals = EMPTY;

  private readonly wasm: KernelInstance<KernelExports>;
  private layout: DragLayout = NO_DRAG_LAYOUT;
  // byte offsets of the current layout
  private pwx = 0; private pwy = 0; private pwz = 0; private ppos = 0;
  private pdx = 0; private pdy = 0; private pdz = 0;
  private pJ = 0; private prn = 0; private pnrm = 0; private pdet = 0; private pdual = 0;

  private constructor(module: WebAssembly.Module) {
    this.wasm = new KernelInstance<KernelExports>(module, 'DragKernels');
  }

  private get kernels(): KernelExports {
    return this.wasm.exports;
  }

  /** Drops the memory and the instance (the garbage collector frees them); every view becomes empty. */
  dispose(): void {
    this.wasm.dispose();
    this.layout = NO_DRAG_LAYOUT;
    this.stride = 0;
    this.wx = this.wy = this.wz = this.dx = this.dy = this.dz = EMPTY;
    this.positions = this.J = this.restNormals = this.normals = this.detJ = this.duals = EMPTY;
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): DragKernels | null {
    return createKernels(DRAG_KERNELS_WASM, (module) => new DragKernels(module));
  }

  /**
   * Makes room for N points and nx×ny×nz nodes (plus derivative tables, J, rest normals, normals
   * and detJ when `withNormals`; per-point duals too when `withDuals`). Capacities only grow.
   * Returns this; re-read the views and `stride` afterwards.
   */
  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean, withDuals = false): this {
    const L = nextDragLayout(this.layout, N, nx, ny, nz, withNormals, withDuals);
    if (!L) return this;
    const S = L.stride, row = S * 4;
    // tables and positions first, so that adding the normals part later keeps them in place
    let at = 0;
    const pwx = at; at += L.cx * row;
    const pwy = at; at += L.cy * row;
    const pwz = at; at += L.cz * row;
    const ppos = at; at += 3 * row;
    const n = L.normals;
    const pdx = at; if (n) at += L.cx * row;
    const pdy = at; if (n) at += L.cy * row;
    const pdz = at; if (n) at += L.cz * row;
    const pJ = at; if (n) at += 9 * row;
    const prn = at; if (n) at += 3 * row;
    const pnrm = at; if (n) at += 3 * row;
    const pdet = at; if (n) at += row;
    const pdual = at; if (L.duals) at += 9 * row;
    if (at > WASM32_BYTES) throw new RangeError(`DragKernels: ${N} points need ${at} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(at);
    if (!sameBase(L, this.layout)) {
      // a new layout: the old bytes mean nothing there, so start from zeros
      new Uint8Array(this.wasm.memory.buffer, 0, at).fill(0);
    }

    this.layout = L;
    this.stride = S;
    this.pwx = pwx; this.pwy = pwy; this.pwz = pwz; this.ppos = ppos;
    this.pdx = pdx; this.pdy = pdy; this.pdz = pdz;
    this.pJ = pJ; this.prn = prn; this.pnrm = pnrm; this.pdet = pdet; this.pdual = pdual;
    this.refreshViews();
    return this;
  }

  /** Re-creates the views over the current memory buffer (reserve does this itself). */
  private refreshViews(): void {
    const L = this.layout, S = L.stride, buf = this.wasm.memory.buffer, n = L.normals;
    const view = (at: number, floats: number) => new Float32Array(buf, at, floats);
    this.wx = view(this.pwx, L.cx * S);
    this.wy = view(this.pwy, L.cy * S);
    this.wz = view(this.pwz, L.cz * S);
    this.positions = view(this.ppos, 3 * S);
    this.dx = n ? view(this.pdx, L.cx * S) : EMPTY;
    this.dy = n ? view(this.pdy, L.cy * S) : EMPTY;
    this.dz = n ? view(this.pdz, L.cz * S) : EMPTY;
    this.J = n ? view(this.pJ, 9 * S) : EMPTY;
    this.restNormals = n ? view(this.prn, 3 * S) : EMPTY;
    this.normals = n ? view(this.pnrm, 3 * S) : EMPTY;
    this.detJ = n ? view(this.pdet, S) : EMPTY;
    this.duals = L.duals ? view(this.pdual, 9 * S) : EMPTY;
  }

  /** positions[0..3N) += w_ijk·Δ. Allocates nothing. */
  dragPositions(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, false);
    const row = this.stride * 4;
    this.kernels.dragPositions(((N + 3) & ~3) * 4,
      this.pwx + i * row, this.pwy + j * row, this.pwz + k * row, this.ppos, ex, ey, ez);
  }

  /**
   * positions += w_ijk·Δ and J += Δ ⊗ Mᵀ∇w_ijk for points 0..N-1; with writeOutputs = 1 also
   * detJ and normals from the updated J. M0..M8: ∂(s,t,u)/∂X row-major. Allocates nothing.
   */
  dragWithNormals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, writeOutputs: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, true);
    const row = this.stride * 4;
    this.kernels.dragWithNormals(((N + 3) & ~3) * 4, row,
      this.pwx + i * row, this.pwy + j * row, this.pwz + k * row,
      this.pdx + i * row, this.pdy + j * row, this.pdz + k * row,
      this.ppos, this.pJ, this.prn, this.pnrm, this.pdet,
      ex, ey, ez, m0, m1, m2, m3, m4, m5, m6, m7, m8, writeOutputs ? 1 : 0);
  }

  /** As dragWithNormals with each point's M from `duals` (a cylinder's or a sphere's). Allocates nothing. */
  dragWithPointDuals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    writeOutputs: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, true, true);
    const row = this.stride * 4;
    this.kernels.dragWithPointDuals(((N + 3) & ~3) * 4, row,
      this.pwx + i * row, this.pwy + j * row, this.pwz + k * row,
      this.pdx + i * row, this.pdy + j * row, this.pdz + k * row,
      this.ppos, this.pJ, this.prn, this.pnrm, this.pdet,
      ex, ey, ez, this.pdual, writeOutputs ? 1 : 0);
  }
}
