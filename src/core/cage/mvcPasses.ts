// Mean value coordinates over all points: the full pass (classifies each point and stores its
// normalisation W; with a posed cage, also writes Σ w_j p'_j / W) and the edit pass, which adds
// Σ_k w_k δ_k / W for the moved vertices k from the faces around them only.
import { CODE_REGULAR, restBarycentric, type BindState } from './bindState.js';
import { FACE_NORMAL, FACE_ON, mvcEdgeTerms, mvcFace, mvcVertexTerms } from './mvcKernel.js';

/** The cage's edges for the kernel (mvcKernel.cageEdges). */
export interface MvcEdges { readonly edgeEnds: Int32Array; readonly faceEdges: Int32Array }

export function mvcFullPass(state: BindState, edges: MvcEdges, posed: Float64Array | null, out: Float64Array | null): void {
  const { cage, points, scalar, code, tol } = state;
  const { vertices, triangles } = cage;
  const n = vertices.length / 3, faceCount = triangles.length / 3, count = points.length / 3;
  const { edgeEnds, faceEdges } = edges, edgeCount = edgeEnds.length / 2;
  const U = new Float64Array(4 * n), T = new Float64Array(2 * edgeCount), w = new Float64Array(3);
  for (let i = 0; i < count; i++) {
    const x = points[3 * i], y = points[3 * i + 1], z = points[3 * i + 2];
    const at = mvcVertexTerms(vertices, x, y, z, null, n, tol, U);
    if (at >= 0) {
      code[i] = -(at + 2); scalar[i] = 0;
      if (posed && out) { out[3 * i] = posed[3 * at]; out[3 * i + 1] = posed[3 * at + 1]; out[3 * i + 2] = posed[3 * at + 2]; }
      continue;
    }
    mvcEdgeTerms(U, edgeEnds, null, edgeCount, T);
    let W = 0, sx = 0, sy = 0, sz = 0, on = -1;
    for (let f = 0; f < faceCount; f++) {
      const a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
      const kind = mvcFace(U, T, a, b, c, faceEdges[3 * f], faceEdges[3 * f + 1], faceEdges[3 * f + 2], w);
      if (kind === FACE_ON) { on = f; break; }
      if (kind !== FACE_NORMAL) continue;
      W += w[0] + w[1] + w[2];
      if (posed) {
        sx += w[0] * posed[3 * a] + w[1] * posed[3 * b] + w[2] * posed[3 * c];
        sy += w[0] * posed[3 * a + 1] + w[1] * posed[3 * b + 1] + w[2] * posed[3 * c + 1];
        sz += w[0] * posed[3 * a + 2] + w[1] * posed[3 * b + 2] + w[2] * posed[3 * c + 2];
      }
    }
    if (on >= 0) {
      code[i] = on + 1; scalar[i] = 0;
      if (posed && out) {
        const a = 3 * triangles[3 * on], b = 3 * triangles[3 * on + 1], c = 3 * triangles[3 * on + 2];
        for (let k = 0; k < 3; k++) out[3 * i + k] = w[0] * posed[a + k] + w[1] * posed[b + k] + w[2] * posed[c + k];
      }
      continue;
    }
    code[i] = CODE_REGULAR; scalar[i] = W;
    if (posed && out) { out[3 * i] = sx / W; out[3 * i + 1] = sy / W; out[3 * i + 2] = sz / W; }
  }
}

/**
 * out += the change of every point when the cage vertices move by `delta` (xyz per vertex, zero
 * but for the moved ones); `faces`: the faces around the moved vertices, `involved`: their corners.
 */
export function mvcEditPass(state: BindState, edges: MvcEdges, delta: Float64Array, faces: Int32Array, involved: Int32Array, out: Float64Array): void {
  const { cage, points, scalar, code, tol } = state;
  const { vertices, triangles } = cage;
  const count = points.length / 3;
  const { edgeEnds, faceEdges } = edges;
  const U = new Float64Array(vertices.length / 3 * 4), T = new Float64Array(edgeEnds.length), w = new Float64Array(3);
  const edgeList = edgesOf(faces, faceEdges, edgeEnds.length / 2);
  for (let i = 0; i < count; i++) {
    const kind = code[i];
    if (kind < -1) {
      const j = -kind - 2;
      out[3 * i] += delta[3 * j]; out[3 * i + 1] += delta[3 * j + 1]; out[3 * i + 2] += delta[3 * j + 2];
      continue;
    }
    if (kind > 0) {
      const f = kind - 1;
      restBarycentric(state, i, f, w);
      const a = 3 * triangles[3 * f], b = 3 * triangles[3 * f + 1], c = 3 * triangles[3 * f + 2];
      for (let k = 0; k < 3; k++) out[3 * i + k] += w[0] * delta[a + k] + w[1] * delta[b + k] + w[2] * delta[c + k];
      continue;
    }
    mvcVertexTerms(vertices, points[3 * i], points[3 * i + 1], points[3 * i + 2], involved, involved.length, tol, U);
    mvcEdgeTerms(U, edgeEnds, edgeList, edgeList.length, T);
    let sx = 0, sy = 0, sz = 0;
    for (let q = 0; q < faces.length; q++) {
      const f = faces[q];
      const a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
      if (mvcFace(U, T, a, b, c, faceEdges[3 * f], faceEdges[3 * f + 1], faceEdges[3 * f + 2], w) !== FACE_NORMAL) continue;
      sx += w[0] * delta[3 * a] + w[1] * delta[3 * b] + w[2] * delta[3 * c];
      sy += w[0] * delta[3 * a + 1] + w[1] * delta[3 * b + 1] + w[2] * delta[3 * c + 1];
      sz += w[0] * delta[3 * a + 2] + w[1] * delta[3 * b + 2] + w[2] * delta[3 * c + 2];
    }
    const W = scalar[i];
    out[3 * i] += sx / W; out[3 * i + 1] += sy / W; out[3 * i + 2] += sz / W;
  }
}

/** The distinct edges of `faces`. */
function edgesOf(faces: Int32Array, faceEdges: Int32Array, edgeCount: number): Int32Array {
  const mark = new Uint8Array(edgeCount), out: number[] = [];
  for (const f of faces) for (let k = 0; k < 3; k++) { const e = faceEdges[3 * f + k]; if (!mark[e]) { mark[e] = 1; out.push(e); } }
  return Int32Array.from(out);
}
