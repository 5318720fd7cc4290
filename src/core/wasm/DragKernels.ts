/**
 * WebAssembly SIMD kernels for the drag path of all-Bernstein lattices: one moved control point
 * (i,j,k) with displacement change Δ = (ex,ey,ez) updates every point p by
 *
 *   w = wx[i·S+p]·wy[j·S+p]·wz[k·S+p]                  pos[p] += w·Δ
 *   gs = dx[i·S+p]·wy·wz, gt = wx·dy[j·S+p]·wz, gu = wx·wy·dz[k·S+p]
 *   h = Mᵀ(gs,gt,gu)  (M = ∂(s,t,u)/∂X, 3×3 row-major)  J columns a += Δ·h0, b += Δ·h1, c += Δ·h2
 *   and, when asked:  detJ[p] = a·(b×c),  normals[p] = n'/|n'| (0 if |n'| = 0),
 *                     n' = n0·(b×c) + n1·(c×a) + n2·(a×b), n the rest normal.
 *
 * Layouts — all Float32Array views into this object's own WebAssembly.Memory (S = `stride`):
 *
 *   stride       capacity of the point axis, in points: a multiple of 4, ≥ N (`dragStrideFor`).
 *                Padding lanes p in N..stride-1 may be read and written by the kernels; their
 *                values are meaningless and need not be initialised. Nothing outside the views
 *                below is ever written.
 *   wx, wy, wz   wx[i·S + p], i in 0..nx-1: weight of node row i at point p (node-major, the
 *                column of node i is wx[i·S .. i·S+N)); wy (ny rows), wz (nz rows) likewise.
 *   dx, dy, dz   the derivative tables, same shapes (only with `withNormals`).
 *   positions    xyz interleaved, positions[3p + comp], 3·S floats: the kernels' working copy
 *                (copy it out with `target.set(positions.subarray(0, 3 * N))`).
 *   J            structure of arrays, 9 rows: J[r·S + p], r = a0 a1 a2 b0 b1 b2 c0 c1 c2 (the
 *                columns a, b, c of the Jacobian). Read and written (only with `withNormals`).
 *   restNormals  SoA, 3 rows: restNormals[comp·S + p]. Input.
 *   normals      xyz interleaved, normals[3p + comp], 3·S floats. Output.
 *   detJ         detJ[p], S floats. Output.
 *
 * Use: `reserve(N, nx, ny, nz, withNormals)`, then re-read the views (a call that had to grow
 * replaces them all, and may change `stride`; one that fits returns at once and allocates
 * nothing). All memory is allocated there, so the kernels never grow it and views stay valid
 * until the next reserve that grows. Contents are not kept across a reserve that grows, except
 * that wx, wy, wz and positions keep theirs when only `withNormals` was added (same N, nx, ny,
 * nz capacities). Then fill the tables (and J, restNormals) and positions, and per drag step
 * call `dragPositions` or `dragWithNormals` once per moved control point, passing writeOutputs
 * = 1 only for the last one of the step.
 *
 * The kernels (dragKernels.wat) process 4 points per iteration in f32x4 lanes, with fixed-width
 * SIMD only (no relaxed-simd), so they run on Node 20 and current browsers without flags.
 * `DragKernels.create()` returns null where WebAssembly SIMD is unavailable; use
 * `createDragKernel()` to get the plain-JS twin (dragReference.ts) there instead.
 */
import { DRAG_KERNELS_WASM } from './dragKernelsBinary.js';
import {
  ReferenceDragKernels, checkDrag, nextDragLayout, sameBase, type DragKernel, type DragLayout,
} from './dragReference.js';

export { dragStrideFor, type DragKernel } from './dragReference.js';

const PAGE = 65536;
const EMPTY = new Float32Array(0);

interface KernelExports {
  dragPositions(nb: number, wx: number, wy: number, wz: number, pos: number,
    ex: number, ey: number, ez: number): void;
  dragWithNormals(nb: number, sb: number, wx: number, wy: number, wz: number,
    dx: number, dy: number, dz: number, pos: number, J: number, rn: number, nrm: number, det: number,
    ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, write: number): void;
}

/** Base64 to bytes without Buffer (works in browsers and Node). */
function decodeBase64(text: string): Uint8Array<ArrayBuffer> {
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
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

  private readonly memory: WebAssembly.Memory;
  private readonly kernels: KernelExports;
  private layout: DragLayout = { stride: 0, cx: 0, cy: 0, cz: 0, normals: false };
  // byte offsets of the current layout
  private pwx = 0; private pwy = 0; private pwz = 0; private ppos = 0;
  private pdx = 0; private pdy = 0; private pdz = 0;
  private pJ = 0; private prn = 0; private pnrm = 0; private pdet = 0;

  private constructor(module: WebAssembly.Module) {
    this.memory = new WebAssembly.Memory({ initial: 1 });
    const instance = new WebAssembly.Instance(module, { env: { memory: this.memory } });
    this.kernels = instance.exports as unknown as KernelExports;
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): DragKernels | null {
    if (typeof WebAssembly !== 'object' || typeof WebAssembly.validate !== 'function') return null;
    try {
      const bytes = decodeBase64(DRAG_KERNELS_WASM);
      if (!WebAssembly.validate(bytes)) return null;
      return new DragKernels(new WebAssembly.Module(bytes));
    } catch {
      return null;
    }
  }

  /**
   * Makes room for N points and nx×ny×nz nodes (plus derivative tables, J, rest normals, normals
   * and detJ when `withNormals`). Capacities only grow. Returns this; re-read the views and
   * `stride` afterwards.
   */
  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean): this {
    const L = nextDragLayout(this.layout, N, nx, ny, nz, withNormals);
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
    if (at > 0xffff_0000) throw new RangeError(`DragKernels: ${N} points need ${at} bytes, over the 4 GiB of wasm32`);
    const pages = Math.ceil(at / PAGE);
    const have = this.memory.buffer.byteLength / PAGE;
    if (pages > have) this.memory.grow(pages - have);
    if (!sameBase(L, this.layout)) {
      // a new layout: the old bytes mean nothing there, so start from zeros
      new Uint8Array(this.memory.buffer, 0, at).fill(0);
    }

    this.layout = L;
    this.stride = S;
    this.pwx = pwx; this.pwy = pwy; this.pwz = pwz; this.ppos = ppos;
    this.pdx = pdx; this.pdy = pdy; this.pdz = pdz;
    this.pJ = pJ; this.prn = prn; this.pnrm = pnrm; this.pdet = pdet;
    this.refreshViews();
    return this;
  }

  /** Re-creates the views over the current memory buffer (reserve does this itself). */
  refreshViews(): void {
    const L = this.layout, S = L.stride, buf = this.memory.buffer, n = L.normals;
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
}

/** The wasm kernels where WebAssembly SIMD is available, else the plain-JS twin. */
export function createDragKernel(): DragKernel {
  return DragKernels.create() ?? new ReferenceDragKernels();
}
