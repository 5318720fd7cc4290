/**
 * Plain-JS twin of the WebAssembly drag kernels (dragKernels.wat): the same two operations over
 * the same Float32 layouts, written for reading. It is the reference the tests compare the wasm
 * against and the fallback where WebAssembly SIMD is unavailable. Layouts: see the header of
 * DragKernels.ts. Arithmetic is in f64 (JS numbers), stored to f32; the wasm works in f32
 * throughout, so the two agree to float32 rounding, not to the bit.
 */

/** Alignment of the point stride: the wasm kernel processes 4 points per iteration. */
export const DRAG_POINT_ALIGN = 4;

/**
 * Stride (capacity, in points) for N points: rounded up to a multiple of 4, at least 4, and
 * nudged off multiples of 256 points (1 KiB of f32) so that the many rows a drag step streams
 * through (3–6 table rows, 9 J rows, …) do not all fall into the same cache sets.
 */
export function dragStrideFor(points: number): number {
  let stride = Math.max(DRAG_POINT_ALIGN, Math.ceil(points / DRAG_POINT_ALIGN) * DRAG_POINT_ALIGN);
  if (stride % 256 === 0) stride += 16;
  return stride;
}

/** What the wasm class and its JS fallback have in common (see DragKernels.ts). */
export interface DragKernel {
  /** Capacity stride of the point axis: table rows, J rows, … are this far apart. */
  readonly stride: number;
  readonly wx: Float32Array; readonly wy: Float32Array; readonly wz: Float32Array;
  readonly dx: Float32Array; readonly dy: Float32Array; readonly dz: Float32Array;
  readonly positions: Float32Array;
  readonly J: Float32Array;
  readonly restNormals: Float32Array;
  readonly normals: Float32Array;
  readonly detJ: Float32Array;
  /** Makes room; views (and stride) may change: re-read them after every call. */
  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean): this;
  dragPositions(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number): void;
  dragWithNormals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, writeOutputs: number): void;
}

/** pos[3p + comp] += wx[i·S+p]·wy[j·S+p]·wz[k·S+p]·Δ[comp] for p in 0..N-1. */
export function dragPositionsReference(
  N: number, stride: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array, pos: Float32Array,
): void {
  const ox = i * stride, oy = j * stride, oz = k * stride;
  for (let p = 0; p < N; p++) {
    const w = wx[ox + p] * wy[oy + p] * wz[oz + p];
    const p3 = 3 * p;
    pos[p3] += w * ex; pos[p3 + 1] += w * ey; pos[p3 + 2] += w * ez;
  }
}

/**
 * As dragPositionsReference, plus J += Δ ⊗ h with h = Mᵀ(∂w/∂s, ∂w/∂t, ∂w/∂u) (J in SoA rows
 * a0 a1 a2 b0 b1 b2 c0 c1 c2, stride apart), and with writeOutputs ≠ 0 detJ = a·(b×c) and
 * normals = n'/|n'| (0 where |n'| = 0), n' = n0·(b×c) + n1·(c×a) + n2·(a×b) from the SoA rest
 * normals n.
 */
export function dragWithNormalsReference(
  N: number, stride: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
  M: ArrayLike<number>, writeOutputs: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array,
  dx: Float32Array, dy: Float32Array, dz: Float32Array,
  pos: Float32Array, J: Float32Array, restNormals: Float32Array,
  normals: Float32Array, detJ: Float32Array,
): void {
  const S = stride;
  const ox = i * S, oy = j * S, oz = k * S;
  const m0 = M[0], m1 = M[1], m2 = M[2], m3 = M[3], m4 = M[4], m5 = M[5], m6 = M[6], m7 = M[7], m8 = M[8];
  const write = writeOutputs !== 0;
  for (let p = 0; p < N; p++) {
    const a = wx[ox + p], b = wy[oy + p], c = wz[oz + p];
    const bc = b * c, w = a * bc;
    const p3 = 3 * p;
    pos[p3] += w * ex; pos[p3 + 1] += w * ey; pos[p3 + 2] += w * ez;
    const gs = dx[ox + p] * bc, gt = a * dy[oy + p] * c, gu = a * b * dz[oz + p];
    const h0 = gs * m0 + gt * m3 + gu * m6;
    const h1 = gs * m1 + gt * m4 + gu * m7;
    const h2 = gs * m2 + gt * m5 + gu * m8;
    const a0 = J[p] + ex * h0, a1 = J[S + p] + ey * h0, a2 = J[2 * S + p] + ez * h0;
    const b0 = J[3 * S + p] + ex * h1, b1 = J[4 * S + p] + ey * h1, b2 = J[5 * S + p] + ez * h1;
    const c0 = J[6 * S + p] + ex * h2, c1 = J[7 * S + p] + ey * h2, c2 = J[8 * S + p] + ez * h2;
    J[p] = a0; J[S + p] = a1; J[2 * S + p] = a2;
    J[3 * S + p] = b0; J[4 * S + p] = b1; J[5 * S + p] = b2;
    J[6 * S + p] = c0; J[7 * S + p] = c1; J[8 * S + p] = c2;
    if (!write) continue;
    const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
    detJ[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
    const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
    const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
    const n0 = restNormals[p], n1 = restNormals[S + p], n2 = restNormals[2 * S + p];
    const x = n0 * bc0 + n1 * ca0 + n2 * ab0;
    const y = n0 * bc1 + n1 * ca1 + n2 * ab1;
    const z = n0 * bc2 + n1 * ca2 + n2 * ab2;
    const len = Math.sqrt(x * x + y * y + z * z);
    const inv = len > 0 ? 1 / len : 0;
    normals[p3] = x * inv; normals[p3 + 1] = y * inv; normals[p3 + 2] = z * inv;
  }
}

const EMPTY = new Float32Array(0);

/** Region sizes (in floats) of a layout; shared by the wasm class and the fallback. */
export interface DragLayout {
  stride: number; cx: number; cy: number; cz: number; normals: boolean;
}

/**
 * The next layout for a reserve(N, nx, ny, nz, withNormals) call, or null when `current` fits.
 * Capacities only grow.
 */
export function nextDragLayout(current: DragLayout, N: number, nx: number, ny: number, nz: number,
  withNormals: boolean): DragLayout | null {
  if (!(Number.isInteger(N) && Number.isInteger(nx) && Number.isInteger(ny) && Number.isInteger(nz)
    && N >= 0 && nx >= 1 && ny >= 1 && nz >= 1)) {
    throw new RangeError(`DragKernels: bad reserve(${N}, ${nx}, ${ny}, ${nz})`);
  }
  const need = dragStrideFor(N);
  if (current.stride > 0 && need <= current.stride && nx <= current.cx && ny <= current.cy
    && nz <= current.cz && (!withNormals || current.normals)) return null;
  return {
    stride: Math.max(need, current.stride),
    cx: Math.max(nx, current.cx), cy: Math.max(ny, current.cy), cz: Math.max(nz, current.cz),
    normals: withNormals || current.normals,
  };
}

/** Whether wx, wy, wz and positions sit where they did (only the normals part was added). */
export function sameBase(a: DragLayout, b: DragLayout): boolean {
  return b.stride > 0 && a.stride === b.stride && a.cx === b.cx && a.cy === b.cy && a.cz === b.cz;
}

/** The checks both implementations make before a kernel call (the wasm trusts its arguments). */
export function checkDrag(L: DragLayout, N: number, i: number, j: number, k: number, normals: boolean): void {
  if (!(N <= L.stride && i >= 0 && j >= 0 && k >= 0 && i < L.cx && j < L.cy && k < L.cz
    && Number.isInteger(i) && Number.isInteger(j) && Number.isInteger(k) && (!normals || L.normals))) {
    throw new RangeError(`DragKernels: drag(N=${N}, node ${i},${j},${k}${normals ? ', normals' : ''}) exceeds the reserved capacity`);
  }
}

/**
 * The fallback: the DragKernel API over ordinary Float32Arrays, running the reference functions.
 * Like the wasm class, a reserve that grows replaces the views: contents are not kept, except
 * that wx, wy, wz and positions keep theirs when only `withNormals` was added.
 */
export class ReferenceDragKernels implements DragKernel {
  stride = 0;
  wx = EMPTY; wy = EMPTY; wz = EMPTY;
  dx = EMPTY; dy = EMPTY; dz = EMPTY;
  positions = EMPTY;
  J = EMPTY;
  restNormals = EMPTY;
  normals = EMPTY;
  detJ = EMPTY;
  private layout: DragLayout = { stride: 0, cx: 0, cy: 0, cz: 0, normals: false };
  private readonly M = new Float64Array(9);

  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean): this {
    const L = nextDragLayout(this.layout, N, nx, ny, nz, withNormals);
    if (!L) return this;
    const keep = sameBase(L, this.layout);
    this.layout = L;
    const S = this.stride = L.stride;
    if (!keep) {
      this.wx = new Float32Array(L.cx * S);
      this.wy = new Float32Array(L.cy * S);
      this.wz = new Float32Array(L.cz * S);
      this.positions = new Float32Array(3 * S);
    }
    const n = L.normals;
    this.dx = n ? new Float32Array(L.cx * S) : EMPTY;
    this.dy = n ? new Float32Array(L.cy * S) : EMPTY;
    this.dz = n ? new Float32Array(L.cz * S) : EMPTY;
    this.J = n ? new Float32Array(9 * S) : EMPTY;
    this.restNormals = n ? new Float32Array(3 * S) : EMPTY;
    this.normals = n ? new Float32Array(3 * S) : EMPTY;
    this.detJ = n ? new Float32Array(S) : EMPTY;
    return this;
  }

  dragPositions(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, false);
    dragPositionsReference(N, this.stride, i, j, k, ex, ey, ez, this.wx, this.wy, this.wz, this.positions);
  }

  dragWithNormals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, writeOutputs: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, true);
    const M = this.M;
    M[0] = m0; M[1] = m1; M[2] = m2; M[3] = m3; M[4] = m4; M[5] = m5; M[6] = m6; M[7] = m7; M[8] = m8;
    dragWithNormalsReference(N, this.stride, i, j, k, ex, ey, ez, M, writeOutputs,
      this.wx, this.wy, this.wz, this.dx, this.dy, this.dz,
      this.positions, this.J, this.restNormals, this.normals, this.detJ);
  }
}
