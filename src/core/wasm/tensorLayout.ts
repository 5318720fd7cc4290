/**
 * The memory layout and contract of the tensor kernels, shared by the WebAssembly SIMD wrapper
 * (TensorKernels.ts over tensorKernels.wat) and its plain-JS twin (contractReference.ts): the hot
 * FFD tensor contraction
 *
 *   D(p) = Σ_a wx[a](p) Σ_b wy[b](p) Σ_c wz[c](p) · d[a][b][c]        (d a 3-vector)
 *
 * over a group of P points that share one node block (all points of a Bernstein lattice, or the
 * points of one cell of a local-support lattice).
 *
 * Layouts — Float64Array views into this object's own WebAssembly.Memory (float32 twins below):
 *
 *   stride    capacity of the point axis, in points: a multiple of 8, ≥ P (see `strideFor`).
 *             Padding lanes p in P..stride-1 may be read and written by the kernels; their
 *             results are meaningless and their inputs need not be initialised.
 *   wx        wx[a*stride + p], a in 0..mx-1, p in 0..P-1: basis weight of node row a at point p
 *             (node-major, points contiguous). wy (my rows) and wz (mz rows) likewise.
 *   dx,dy,dz  the derivative weights, same shapes as wx, wy, wz (only with `derivatives`).
 *   block     block[((a*my + b)*mz + c)*3 + comp], comp 0..2: the group's node displacements.
 *   out       out[comp*stride + p]. `contract`: comp 0..2 = D. `contractWithDerivatives`:
 *             comp 0..11 = [Dx, Dy, Dz, ∂D/∂s (3), ∂D/∂t (3), ∂D/∂u (3)], where ∂D/∂s uses dx in
 *             place of wx, ∂D/∂t uses dy in place of wy, ∂D/∂u uses dz in place of wz.
 *
 * Float32 group (full evaluations into float32 targets) — Float32Array views:
 *
 *   wx32,wy32,wz32  the weights as float32, same row shapes and stride as wx, wy, wz.
 *   dx32,dy32,dz32  the derivative weights as float32 (only with `derivatives`).
 *   block32         the node block as float32, same shape as block.
 *   out32           out32[comp*stride + p]: comp 0..2 = D (`contract32`), or the 12 rows of
 *                   `contractWithDerivatives32` (as out).
 *
 * `cubicWeightsFrom32` computes cubic weights in f64 (as cubicWeightsFrom) and rounds them into
 * the float32 rows, `bernsteinWeightsFrom32` does the same for Bernstein axes of any degree (as
 * AxisBasis.eval, using the f64 rows as scratch); `weightsTo32` rounds weights written by JS into
 * the f64 rows. `contract32`
 * is `contract` in f32x4 lanes (8 points per iteration); `finish32` / `finishRows32` are finish /
 * finishRows reading out32 (the sum with the f64 rest position is taken in f64, then rounded).
 *
 * Use: `reserve(P, mx, my, mz, derivatives)`, then re-read the views (a call that had to grow
 * replaces them all, and may change `stride`; one that fits returns at once and allocates
 * nothing), write weights and block, call `contract` / `contractWithDerivatives`, read `out`.
 * Views are at least as long as the formulas above need; index them with the actual mx, my, mz.
 * Contents are not kept across a reserve that grows.
 *
 * Point rows (optional, for a whole point set that stays in the kernel's memory):
 *
 *   pointStride  capacity of a point row, in points (≥ points + 1; see `reservePoints`).
 *   pointCoords  pointCoords[axis*pointStride + r]: local coordinate `axis` of row r (f64).
 *   pointRest    pointRest[comp*pointStride + r]: rest position of row r (f64).
 *   pointIndex   pointIndex[r]: the target index (0..targets-1) of row r (i32).
 *   positions32  positions32[3*i + comp]: the float32 positions `finish` writes into (3·targets).
 *
 *   rows32       rows32[3*r + comp]: float32 positions in row order (`finishRows`), 3·(targets+1).
 *   pointMap     pointMap[i]: the rows32 triple of target i, for `gather` (< targets + 1).
 *
 * `reservePoints(points, targets)` makes room (contents not kept when it grows); the point rows
 * are kept across a `reserve` that grows (they are moved). `cubicWeightsFrom` reads the
 * coordinates of rows from..from+P−1 in place; `finish(from, P)` writes
 * positions32[3·pointIndex[from+e] + comp] = f32(pointRest[comp][from+e] + out[comp][e]).
 *
 * `createTensorContractor()` (kernels.ts) returns the wasm kernels, or the twin where WebAssembly
 * SIMD is unavailable.
 */

/** Alignment of the point stride: the wasm kernels process 4 (f64) or 8 (f32) points per iteration. */
const POINT_ALIGN = 8;

/**
 * Stride (capacity, in points) for a group of `points`: rounded up to a multiple of 8, at least
 * 8, and nudged off multiples of 128 points (1 KiB) so that the weight rows of a large group do
 * not all fall into the same cache sets.
 */
export function strideFor(points: number): number {
  let stride = Math.max(POINT_ALIGN, Math.ceil(points / POINT_ALIGN) * POINT_ALIGN);
  if (stride % 128 === 0) stride += 8;
  return stride;
}

/** 0 = Bernstein with 4 points, 1 = uniform cubic B-spline, 2 = Catmull–Rom. */
export type CubicKind = 0 | 1 | 2;

/** What the wasm class and its JS fallback have in common (see TensorKernels.ts). */
export interface TensorContractor {
  /** Capacity stride of the point axis (rows of weights and of out are this far apart). */
  readonly stride: number;
  readonly wx: Float64Array; readonly wy: Float64Array; readonly wz: Float64Array;
  readonly dx: Float64Array; readonly dy: Float64Array; readonly dz: Float64Array;
  readonly block: Float64Array;
  readonly out: Float64Array;
  /** Makes room for a group; views (and stride) may change: re-read them after every call. */
  reserve(points: number, mx: number, my: number, mz: number, derivatives: boolean): this;
  contract(P: number, mx: number, my: number, mz: number): void;
  contractWithDerivatives(P: number, mx: number, my: number, mz: number): void;

  /** Capacity of a point row (≥ points + 1), in points. */
  readonly pointStride: number;
  /** Local coordinates of the point rows: axis·pointStride + r. */
  readonly pointCoords: Float64Array;
  /** Rest positions of the point rows: comp·pointStride + r. */
  readonly pointRest: Float64Array;
  /** Target index of each point row. */
  readonly pointIndex: Int32Array;
  /** Float32 positions (xyz per target index) that `finish` writes into. */
  readonly positions32: Float32Array;
  /** Makes room for point rows and 3·targets float32 positions; views may change (contents too, when it grows). */
  reservePoints(points: number, targets: number): this;
  /** As cubicWeights, reading the coordinates of point rows from..from+P−1 in place. */
  cubicWeightsFrom(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives: boolean): void;
  /** positions32[3·pointIndex[from+e] + comp] = f32(pointRest[comp][from+e] + out[comp][e]), e in 0..P−1. */
  finish(from: number, P: number): void;
  /** Float32 positions in row order (3·(targets + 1)), written by `finishRows`, read by `gather`. */
  readonly rows32: Float32Array;
  /** rows32 triple of each target index, for `gather`. */
  readonly pointMap: Int32Array;
  /** As finish, into rows32 triples from..from+P−1 (sequential writes). */
  finishRows(from: number, P: number): void;
  /** positions32[3i + comp] = rows32[3·pointMap[i] + comp] for i in 0..targets−1. */
  gather(targets: number): void;

  /** Float32 weights (rows stride apart, as wx, wy, wz), node block and out rows 0..2 (see TensorKernels). */
  readonly wx32: Float32Array; readonly wy32: Float32Array; readonly wz32: Float32Array;
  /** Float32 derivative weights (only with `derivatives` reserved). */
  readonly dx32: Float32Array; readonly dy32: Float32Array; readonly dz32: Float32Array;
  readonly block32: Float32Array;
  /** 3 rows (12 with `derivatives` reserved), as out. */
  readonly out32: Float32Array;
  /** As cubicWeightsFrom (computed in f64), rounded into the axis's float32 rows (and derivative rows). */
  cubicWeightsFrom32(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives?: boolean): void;
  /**
   * Bernstein weights with n points of one axis (as AxisBasis.eval, in f64), rounded into its float32
   * rows, those under 2^-36 as 0 (so that no product of three is a denormal float32); its f64 rows are scratch.
   */
  bernsteinWeightsFrom32(axis: number, from: number, P: number, n: number): void;
  /** Float32 weight rows 0..rows−1 of one axis = its f64 rows (points 0..P−1) rounded; derivative rows too when asked. */
  weightsTo32(axis: number, rows: number, P: number, derivatives?: boolean): void;
  /** out32 rows 0..2 = D from wx32, wy32, wz32, block32, every operation rounded to float32. */
  contract32(P: number, mx: number, my: number, mz: number): void;
  /** out32 rows 0..11 as contractWithDerivatives, from the float32 rows, every operation rounded to float32. */
  contractWithDerivatives32(P: number, mx: number, my: number, mz: number): void;
  /** As finish, from out32 (the sum with the rest position in f64, then rounded). */
  finish32(from: number, P: number): void;
  /** As finishRows, from out32. */
  finishRows32(from: number, P: number): void;
  /** Lets go of the memory (views become empty); using the kernels afterwards throws. */
  dispose(): void;
}
