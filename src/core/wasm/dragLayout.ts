/**
 * The memory layout and contract of the drag kernels, shared by the WebAssembly SIMD wrapper
 * (DragKernels.ts over dragKernels.wat) and its plain-JS twin (dragReference.ts). The drag path of
 * all-Bernstein lattices (and of cylinders and spheres into float32 targets): one moved control point
 * (i,j,k) with displacement change Δ = (ex,ey,ez) updates every point p by
 *
 *   w = wx[i·S+p]·wy[j·S+p]·wz[k·S+p]                  pos[p] += w·Δ
 *   gs = dx[i·S+p]·wy·wz, gt = wx·dy[j·S+p]·wz, gu = wx·wy·dz[k·S+p]
 *   h = Mᵀ(gs,gt,gu)  (M = ∂(s,t,u)/∂X, 3×3 row-major)  J columns a += Δ·h0, b += Δ·h1, c += Δ·h2
 *   (M one for all points, a box's, in `dragWithNormals`; each point's own, a cylinder's or a
 *   sphere's, from the `duals` table in `dragWithPointDuals`)
 *   and, when asked:  detJ[p] = a·(b×c),  normals[p] = n'/|n'| (0 if |n'| = 0),
 *                     n' = n0·(b×c) + n1·(c×a) + n2·(a×b), n the rest normal.
 *
 * Layouts — Float32Array views (into the wasm object's own WebAssembly.Memory; S = `stride`):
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
 *   duals        each point's M, in groups of 4 points: duals[36·⌊p/4⌋ + 4·r + p mod 4] is entry r
 *                (row-major) of point p's M, 9·S floats (only with `withDuals`, which implies
 *                `withNormals`; write it with `setPointDual`). Input.
 *
 * Use: `reserve(N, nx, ny, nz, withNormals, withDuals?)`, then re-read the views (a call that had to grow
 * replaces them all, and may change `stride`; one that fits returns at once and allocates
 * nothing). All memory is allocated there, so the kernels never grow it and views stay valid
 * until the next reserve that grows. Contents are not kept across a reserve that grows, except
 * that wx, wy, wz and positions keep theirs when only `withNormals` was added (same N, nx, ny,
 * nz capacities). Then fill the tables (and J, restNormals, duals) and positions, and per drag
 * step call `dragPositions`, `dragWithNormals` or `dragWithPointDuals` once per moved control
 * point, passing writeOutputs = 1 only for the last one of the step.
 *
 * `createDragKernel()` (kernels.ts) returns the wasm kernels, or the twin (dragReference.ts) where
 * WebAssembly SIMD is unavailable.
 */

/** Alignment of the point stride: the wasm kernel processes 4 points per iteration. */
const DRAG_POINT_ALIGN = 4;

/**
 * Stride (capacity, in points) for N points: rounded up to a multiple of 4, at least 4, and
 * nudged off multiples of 256 points (1 KiB of f32) so that the many rows a drag step streams
 * through (3–6 table rows, 9 J rows, …) do not all fall into the same cache sets.
 */
function dragStrideFor(points: number): number {
  let stride = Math.max(DRAG_POINT_ALIGN, Math.ceil(points / DRAG_POINT_ALIGN) * DRAG_POINT_ALIGN);
  if (stride % 256 === 0) stride += 16;
  return stride;
}

/** What the wasm class and its JS twin have in common (the layout above). */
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
  readonly duals: Float32Array;
  /** Makes room; views (and stride) may change: re-read them after every call. */
  reserve(N: number, nx: number, ny: number, nz: number, withNormals: boolean, withDuals?: boolean): this;
  dragPositions(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number): void;
  dragWithNormals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    m0: number, m1: number, m2: number, m3: number, m4: number, m5: number, m6: number, m7: number,
    m8: number, writeOutputs: number): void;
  /** As dragWithNormals with each point's M from `duals`. */
  dragWithPointDuals(N: number, i: number, j: number, k: number, ex: number, ey: number, ez: number,
    writeOutputs: number): void;
  /** Lets go of the memory (views become empty); using the kernels afterwards throws. */
  dispose(): void;
}


/** Region sizes (in floats) of a layout; shared by the wasm class and the fallback. */
export interface DragLayout {
  stride: number; cx: number; cy: number; cz: number; normals: boolean; duals: boolean;
}

/** The empty layout (nothing reserved). */
export const NO_DRAG_LAYOUT: DragLayout = { stride: 0, cx: 0, cy: 0, cz: 0, normals: false, duals: false };

const FLOAT32_MAX = 3.4028234663852886e38;

/**
 * Stores point p's M (9 numbers, row-major, from M[at..]) into `duals`, rounded to float32 and
 * kept finite (a point a hair off a cylinder's axis has 1/ρ² past float32's range: its largest
 * value instead, so that a zero gradient there still adds zero, not 0·∞ = NaN).
 */
export function setPointDual(duals: Float32Array, p: number, M: ArrayLike<number>, at = 0): void {
  const base = 9 * (p & ~3) + (p & 3);
  for (let r = 0; r < 9; r++) {
    const v = M[at + r];
    duals[base + 4 * r] = v > FLOAT32_MAX ? FLOAT32_MAX : v < -FLOAT32_MAX ? -FLOAT32_MAX : v;
  }
}

/**
 * The next layout for a reserve(N, nx, ny, nz, withNormals) call, or null when `current` fits.
 * Capacities only grow.
 */
export function nextDragLayout(current: DragLayout, N: number, nx: number, ny: number, nz: number,
  withNormals: boolean, withDuals = false): DragLayout | null {
  if (!(Number.isInteger(N) && Number.isInteger(nx) && Number.isInteger(ny) && Number.isInteger(nz)
    && N >= 0 && nx >= 1 && ny >= 1 && nz >= 1)) {
    throw new RangeError(`DragKernels: bad reserve(${N}, ${nx}, ${ny}, ${nz})`);
  }
  const need = dragStrideFor(N);
  if (current.stride > 0 && need <= current.stride && nx <= current.cx && ny <= current.cy
    && nz <= current.cz && (!withNormals || current.normals) && (!withDuals || current.duals)) return null;
  return {
    stride: Math.max(need, current.stride),
    cx: Math.max(nx, current.cx), cy: Math.max(ny, current.cy), cz: Math.max(nz, current.cz),
    normals: withNormals || withDuals || current.normals, duals: withDuals || current.duals,
  };
}

/** Whether wx, wy, wz and positions sit where they did (only the normals part was added). */
export function sameBase(a: DragLayout, b: DragLayout): boolean {
  return b.stride > 0 && a.stride === b.stride && a.cx === b.cx && a.cy === b.cy && a.cz === b.cz;
}

/** The checks both implementations make before a kernel call (the wasm trusts its arguments). */
export function checkDrag(L: DragLayout, N: number, i: number, j: number, k: number, normals: boolean, duals = false): void {
  if (!(N <= L.stride && i >= 0 && j >= 0 && k >= 0 && i < L.cx && j < L.cy && k < L.cz
    && Number.isInteger(i) && Number.isInteger(j) && Number.isInteger(k) && (!normals || L.normals) && (!duals || L.duals))) {
    throw new RangeError(`DragKernels: drag(N=${N}, node ${i},${j},${k}${normals ? ', normals' : ''}${duals ? ', duals' : ''}) exceeds the reserved capacity`);
  }
}
