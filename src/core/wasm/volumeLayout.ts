/**
 * The contract of the volume-gradient scatter (VolumeKeeper): the wasm kernel (VolumeKernels.ts,
 * volumeKernels.wat) and its plain-JS twin (volumeScatterReference.ts) share it and agree bit for bit.
 *
 *   weights  per vertex (in the caller's order) mx + my + mz basis weights: wx…, wy…, wz…
 *   grad     per vertex ∂V/∂x as x, y, z, 0
 *   acc      per node (a, b, c) of one cell, c fastest, as x, y, z, 0
 *
 * scatterRun(first, n, …) adds, for the n vertices from `first`, wc·grad_v to acc[a,b,c] with
 * wc = (wx_a·wy_b)·wz_c, two vertices at a time (acc += wc₁·g₁ + wc₂·g₂) and the odd last one alone:
 * the rounding both implementations follow.
 */
export interface VolumeScatter {
  weights: Float64Array;
  grad: Float64Array;
  acc: Float64Array;
  /** Room for `vertices` vertices of `perVertex` weights and `nodes` accumulators; re-read the views after. */
  reserve(vertices: number, perVertex: number, nodes: number): this;
  scatterRun(first: number, n: number, mx: number, my: number, mz: number): void;
  dispose(): void;
}

/** Throws unless the run lies inside the reserved room (a kernel would read past its views). */
export function checkRun(vertices: number, perVertex: number, nodes: number, first: number, n: number, mx: number, my: number, mz: number): void {
  if (!(first >= 0 && n > 0 && first + n <= vertices && mx > 0 && my > 0 && mz > 0 && mx + my + mz === perVertex && mx * my * mz <= nodes)) {
    throw new RangeError(`volume scatter: run ${first}+${n} of ${mx}×${my}×${mz} outside the reserved ${vertices} vertices × ${perVertex} weights, ${nodes} nodes`);
  }
}
