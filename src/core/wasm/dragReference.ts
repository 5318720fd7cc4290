import { checkDrag, nextDragLayout, NO_DRAG_LAYOUT, sameBase, type DragKernel, type DragLayout } from './dragLayout.js';

/**
 * Plain-JS twin of the WebAssembly drag kernels (dragKernels.wat): the same three operations over
 * the same layouts (dragLayout.ts), written for reading. It is the reference the tests compare the
 * wasm against, the fallback where WebAssembly SIMD is unavailable, and (the functions, on float64
 * positions and normals) the binding's drag path for float64 targets. Arithmetic is in f64 (JS
 * numbers), stored to the arrays' type; the wasm works in f32 throughout, so the two agree to
 * float32 rounding, not to the bit.
 */

/** Float32 (the kernels' layout) or float64 (the binding's float64 targets). */
type Floats = Float32Array | Float64Array;

/** pos[3p + comp] += wx[i·S+p]·wy[j·S+p]·wz[k·S+p]·Δ[comp] for p in 0..N-1. */
export function dragPositionsReference(
  N: number, stride: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array, pos: Floats,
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
 * normals n. An empty `normals` or `detJ` is not written (the wasm kernel writes both). Points
 * `first`..N-1 (dragWithPointDualsReference runs it one point at a time).
 */
export function dragWithNormalsReference(
  N: number, stride: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
  M: ArrayLike<number>, writeOutputs: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array,
  dx: Float32Array, dy: Float32Array, dz: Float32Array,
  pos: Floats, J: Float32Array, restNormals: Floats,
  normals: Floats, detJ: Floats, first = 0,
): void {
  const S = stride;
  const ox = i * S, oy = j * S, oz = k * S;
  const m0 = M[0], m1 = M[1], m2 = M[2], m3 = M[3], m4 = M[4], m5 = M[5], m6 = M[6], m7 = M[7], m8 = M[8];
  const writeDet = writeOutputs !== 0 && detJ.length > 0, writeNormals = writeOutputs !== 0 && normals.length > 0;
  const write = writeDet || writeNormals;
  for (let p = first; p < N; p++) {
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
    if (writeDet) detJ[p] = a0 * bc0 + a1 * bc1 + a2 * bc2;
    if (!writeNormals) continue;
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

/**
 * As dragWithNormalsReference with each point's own M (a cylinder's or a sphere's), read from
 * `duals` (groups of 4 points, dragLayout.ts: entry r of point p at 36·⌊p/4⌋ + 4·r + p mod 4):
 * that function, one point at a time, so the update is written once (the wasm kernels share
 * theirs through a template). M: scratch for one point's dual (allocates nothing when given).
 */
export function dragWithPointDualsReference(
  N: number, stride: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
  duals: Float32Array, writeOutputs: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array,
  dx: Float32Array, dy: Float32Array, dz: Float32Array,
  pos: Floats, J: Float32Array, restNormals: Floats,
  normals: Floats, detJ: Floats, M: Float64Array = new Float64Array(9),
): void {
  for (let p = 0; p < N; p++) {
    const m = 9 * (p & ~3) + (p & 3);
    for (let r = 0; r < 9; r++) M[r] = duals[m + 4 * r];
    dragWithNormalsReference(p + 1, stride, i, j, k, ex, ey, ez, M, writeOutputs, wx, wy, wz, dx, dy, dz,
      pos, J, restNormals, normals, detJ, p);
  }
}

const EMPTY = new Float32Array(0);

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
  duals = EMPTY;
  private layout: DragLayout = NO_DRAG_LAYOUT;
  private readonly M = new Float64Array(9);
  private disposed = false;

  /** Lets go of the arrays: every view becomes empty; using the kernels afterwards throws. */
  dispose(): void {
    this.disposed = true;
    this.layout = NO_DRAG_LAYOUT;
    this.stride = 0;
    this.wx = this.wy = this.wz = this.dx = this.dy = this.dz = EMPTY;
    this.positions = this.J = this.restNormals = this.normals = this.detJ = this.duals = EMPTY;
  }

  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean, withDuals = false): this {
    if (this.disposed) throw new RangeError('ReferenceDragKernels: used after dispose()');
    const L = nextDragLayout(this.layout, N, nx, ny, nz, withNormals, withDuals);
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
    this.duals = L.duals ? new Float32Array(9 * S) : EMPTY;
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

  dragWithPointDuals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    writeOutputs: number): void {
    if (N <= 0) return;
    checkDrag(this.layout, N, i, j, k, true, true);
    dragWithPointDualsReference(N, this.stride, i, j, k, ex, ey, ez, this.duals, writeOutputs,
      this.wx, this.wy, this.wz, this.dx, this.dy, this.dz,
      this.positions, this.J, this.restNormals, this.normals, this.detJ, this.M);
  }
}
