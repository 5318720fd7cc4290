/** Caller-owned output buffers; the binding writes into them and never allocates them. */
export interface DeformTarget {
  /** 3·count deformed positions. */
  positions: Float32Array | Float64Array;
  /** 3·count unit normals, cof(J)·n normalised (needs rest normals at bind time). */
  normals?: Float32Array | Float64Array;
  /** count values of det J: ≤ 0 means the deformation folds space over there. */
  detJ?: Float32Array | Float64Array;
}

export type OutputArray = Float32Array | Float64Array;
