// The contract of the fast Green kernel (WebAssembly SIMD: GreenKernels.ts / greenKernels.wat;
// plain-JS twin: greenTwin.ts, bit for bit the same) for the full pass: the closed form of
// greenKernel.ts (one log per edge, one atan2 per face) with its own log and atan2 (fdlibm's
// polynomials, below, on bits the two read alike) and one division a face (the corners' shares
// divide by det(v_a, v_b, v_c), which vanishes in the face's plane). Points near a cage vertex, an
// edge's line or any face's plane are flagged; the caller gives them the robust path.

/** The cage as the kernel reads it (the full pass: every vertex, edge and face). */
export interface GreenCageRun {
  /** Rest cage vertices, xyz. */
  readonly vertices: Float64Array;
  /** The posed cage, xyz per vertex (the rest cage when there is none). */
  readonly values: Float64Array;
  /** Per edge its two ends (greenKernel.GreenGeometry.edgeEnds) and unit direction (3). */
  readonly edgeEnds: Int32Array;
  readonly edgeDir: Float64Array;
  /** Per face a b c e0 e1 e2 (its corners and its edges l → l + 1). */
  readonly faces: Int32Array;
  /** Per face GREEN_FACE_STRIDE f64: normal (3), the edges' in-plane normals (9), 1/(4π L_l) (3), s_f n'_f (3). */
  readonly faceData: Float64Array;
  /** Distances to a vertex or an edge's line, and heights over a face, at or below this flag the point. */
  readonly near: number;
}

export const GREEN_FACE_STRIDE = 18;

/**
 * Per point i of `points`: T[i] = Σ φ over all faces (≈ 1 inside, 0 outside), S[3i..] = Σ φ_j v'_j
 * + Σ ψ_f s_f n'_f, flag[i] = 1 where the point needs the robust path (then T and S are undefined).
 */
export interface GreenKernel {
  run(cage: GreenCageRun, points: Float64Array, T: Float64Array, S: Float64Array, flag: Uint8Array): void;
  dispose(): void;
}

/** The faces' records for a run, from the geometry and the current s_f n'_f (`terms`, 3 per face; zero when null). */
export function greenRunFaces(triangles: Uint32Array, faceEdges: Int32Array, normals: Float64Array, edgeNormals: Float64Array, edgeLength: Float64Array, terms: Float64Array | null): { faces: Int32Array; faceData: Float64Array } {
  const count = triangles.length / 3, faces = new Int32Array(6 * count), faceData = new Float64Array(GREEN_FACE_STRIDE * count);
  for (let f = 0; f < count; f++) {
    const o = GREEN_FACE_STRIDE * f;
    for (let l = 0; l < 3; l++) {
      faces[6 * f + l] = triangles[3 * f + l]; faces[6 * f + 3 + l] = faceEdges[3 * f + l];
      faceData[o + l] = normals[3 * f + l];
      faceData[o + 12 + l] = 1 / (4 * Math.PI * edgeLength[faceEdges[3 * f + l]]);
      faceData[o + 15 + l] = terms ? terms[3 * f + l] : 0;
    }
    for (let k = 0; k < 9; k++) faceData[o + 3 + k] = edgeNormals[9 * f + k];
  }
  return { faces, faceData };
}

// fdlibm's log: log(1 + f) = f - hfsq + s (hfsq + R(s²)), s = f / (2 + f)
export const LOG_LG = [6.666666666666735130e-01, 3.999999999940941908e-01, 2.857142874366239149e-01, 2.222219843214978396e-01,
  1.818357216161805012e-01, 1.531383769920937332e-01, 1.479819860511658591e-01] as const;
export const LN2_HI = 6.93147180369123816490e-01, LN2_LO = 1.90821492927058770002e-10;
// fdlibm's atan on |x| < 7/16: x - x (s1 + s2)
export const ATAN_T = [3.33333333333329318027e-01, -1.99999999998764832476e-01, 1.42857142725034663711e-01, -1.11111104054623557880e-01,
  9.09088713343650656196e-02, -7.69187620504482999495e-02, 6.66107313738753120669e-02, -5.83357013379057348645e-02,
  4.97687799461593236017e-02, -3.65315727442169155270e-02, 1.62858201153657823623e-02] as const;
export const PI_4_HI = 7.85398163397448278999e-01, PI_4_LO = 3.06161699786838301793e-17;
export const PI_2_HI = 1.57079632679489655800e+00, PI_2_LO = 6.12323399573676603587e-17;
export const PI_HI = 3.1415926535897931160e+00, PI_LO = 1.2246467991473531772e-16;
export const TAN_PI_8 = 0.41421356237309503;
