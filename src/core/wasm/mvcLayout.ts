// The contract of the fast mean value kernel (WebAssembly SIMD: MvcKernels.ts / mvcKernels.wat;
// plain-JS twin: mvcTwin.ts, bit for bit the same). It uses the mean vector form of Ju, Schaefer
// and Warren (their eq. 6–8), not the robust per-angle form of the reference: per edge (a, b) of
// the cage, θ = 2 asin(|u_a - u_b| / 2) and g = (θ / sin θ) u_a × u_b, shared by its two faces;
// per face (a, b, c), m = Σ ±g over its edges and w_a = (m · (u_b × u_c)) / (det(u_a, u_b, u_c) d_a).
// (g is twice the paper's ½θ n: the weights then have the robust form's scale, so the two paths
// mix in one sum.) That is one division a face and one arcsine (a polynomial here) an edge. The form divides by
// det, which vanishes in the face's plane: points near any face's plane, on an edge's line or at a
// vertex are flagged, and the caller gives them the robust path (mvcKernel.ts).

/** |det(u_a, u_b, u_c)| at or below this (for any listed face) flags the point. */
export const MVC_FAST_DET = 1e-7;
/** sin θ at or below this (for any listed edge) flags the point: it is on (or near) that edge's line. */
export const MVC_FAST_SIN = 1e-7;

/** The cage as the kernel reads it: listed vertices, edges and faces (the full pass lists all). */
export interface MvcCageRun {
  /** Rest cage vertices, xyz (3 per vertex). */
  readonly vertices: Float64Array;
  /** The values summed with the weights, xyz per cage vertex (the posed cage, or an edit's change). */
  readonly values: Float64Array;
  /** The vertices whose unit vectors the listed edges and faces need, in summation order. */
  readonly vertexList: Int32Array;
  /** Per listed edge, its two ends (vertex ids): the edge's terms are kept by its position in this list. */
  readonly edgeEnds: Int32Array;
  /**
   * Per listed face 6 int32: corners a, b, c and the positions (in edgeEnds) of the edges opposite
   * them, (b, c), (c, a), (a, b); faceSigns: 3 per face, +1 where that edge runs in that direction, else -1.
   */
  readonly faces: Int32Array;
  readonly faceSigns: Float64Array;
  /** Distances to a vertex below this flag the point. */
  readonly tol: number;
}

/**
 * Per point i of `points` (xyz): W[i] = Σ_j w_j over the listed faces' corners, S[3i..3i+2] =
 * Σ_j w_j values_j, flag[i] = 1 where the point needs the robust path (then W and S are undefined).
 */
export interface MvcKernel {
  run(cage: MvcCageRun, points: Float64Array, W: Float64Array, S: Float64Array, flag: Uint8Array): void;
  dispose(): void;
}

/** The listed faces' records (MvcCageRun.faces, faceSigns) and edges, from the faces `list` of `triangles`. */
export function mvcRunTopology(triangles: Uint32Array, list: Int32Array | null): { edgeEnds: Int32Array; faces: Int32Array; faceSigns: Float64Array; vertexList: Int32Array } {
  const count = list === null ? triangles.length / 3 : list.length;
  const ids = new Map<number, number>(), ends: number[] = [], verts: number[] = [], seen = new Set<number>();
  const faces = new Int32Array(6 * count), faceSigns = new Float64Array(3 * count);
  let n = 0;
  for (let t = 0; t < triangles.length; t++) n = Math.max(n, triangles[t] + 1);
  for (let q = 0; q < count; q++) {
    const f = list === null ? q : list[q];
    for (let i = 0; i < 3; i++) {
      const corner = triangles[3 * f + i];
      faces[6 * q + i] = corner;
      if (!seen.has(corner)) { seen.add(corner); verts.push(corner); }
      const a = triangles[3 * f + ((i + 1) % 3)], b = triangles[3 * f + ((i + 2) % 3)]; // opposite corner i, in face order
      const key = Math.min(a, b) * n + Math.max(a, b);
      let e = ids.get(key);
      if (e === undefined) { e = ends.length / 2; ids.set(key, e); ends.push(a, b); }
      faces[6 * q + 3 + i] = e;
      faceSigns[3 * q + i] = ends[2 * e] === a ? 1 : -1;
    }
  }
  if (list === null) verts.sort((a, b) => a - b);
  return { edgeEnds: Int32Array.from(ends), faces, faceSigns, vertexList: Int32Array.from(verts) };
}

// fdlibm's asin rational approximation, asin(x) = x + x·R(x²) on [0, 0.5] (R = P/Q below).
export const ASIN_P = [1.66666666666666657415e-1, -3.25565818622400915405e-1, 2.01212532134862925881e-1, -4.00555345006794114027e-2, 7.91534994289814532176e-4, 3.47933107596021167570e-5] as const;
export const ASIN_Q = [-2.40339491173441421878, 2.02094576023350569471, -6.88283971605453293030e-1, 7.70381505559019352791e-2] as const;
