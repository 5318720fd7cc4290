// Mean value coordinates over all points: the full pass (classifies each point and stores its
// normalisation W; with a posed cage, also writes Σ w_j p'_j / W) and the edit pass, which adds
// Σ_k w_k δ_k / W for the moved vertices k from the faces around them only. Both run the fast
// kernel (wasm or its twin, src/core/wasm/mvcLayout.ts) over blocks of points, then the robust
// per-point path (mvcKernel.ts) for the points it flags: at a vertex, on or near a face's plane or
// an edge's line.
import { CODE_REGULAR, restBarycentric, type BindState } from './bindState.js';
import { FACE_NORMAL, FACE_ON, mvcEdgeTerms, mvcFace, mvcVertexTerms } from './mvcKernel.js';
import { mvcRunTopology, type MvcCageRun, type MvcKernel } from '../wasm/mvcLayout.js';

/** The cage's edges for the robust kernel (mvcKernel.cageEdges). */
export interface MvcEdges { readonly edgeEnds: Int32Array; readonly faceEdges: Int32Array }

/** Points per call of the fast kernel (its W, S and flags live in buffers of this size). */
const BLOCK = 16384;

export function mvcFullPass(state: BindState, edges: MvcEdges, kernel: MvcKernel, posed: Float64Array | null, out: Float64Array | null): void {
  const { cage, points, scalar, code, tol } = state;
  const count = points.length / 3;
  const run: MvcCageRun = { vertices: cage.vertices, values: posed ?? cage.vertices, ...mvcRunTopology(cage.triangles, null), tol };
  const S = new Float64Array(3 * BLOCK), flag = new Uint8Array(BLOCK), robust = new MvcRobust(state, edges);
  for (let first = 0; first < count; first += BLOCK) {
    const m = Math.min(BLOCK, count - first);
    kernel.run(run, points.subarray(3 * first, 3 * (first + m)), scalar.subarray(first, first + m), S, flag);
    for (let k = 0; k < m; k++) {
      const i = first + k;
      if (flag[k]) { robust.full(i, posed, out); continue; }
      code[i] = CODE_REGULAR;
      if (posed && out) { const W = scalar[i]; out[3 * i] = S[3 * k] / W; out[3 * i + 1] = S[3 * k + 1] / W; out[3 * i + 2] = S[3 * k + 2] / W; }
    }
  }
}

/**
 * out += the change of every point when the cage vertices move by `delta` (xyz per vertex, zero
 * but for the moved ones); `faces`: the faces around the moved vertices, `involved`: their corners.
 */
export function mvcEditPass(state: BindState, edges: MvcEdges, kernel: MvcKernel, delta: Float64Array, faces: Int32Array, involved: Int32Array, out: Float64Array): void {
  const { cage, points, scalar, code, tol } = state;
  const triangles = cage.triangles, count = points.length / 3;
  const topology = mvcRunTopology(triangles, faces);
  const run: MvcCageRun = { vertices: cage.vertices, values: delta, ...topology, vertexList: involved, tol };
  const W = new Float64Array(BLOCK), S = new Float64Array(3 * BLOCK), flag = new Uint8Array(BLOCK), robust = new MvcRobust(state, edges);
  const w = new Float64Array(3);
  for (let first = 0; first < count; first += BLOCK) {
    const m = Math.min(BLOCK, count - first);
    kernel.run(run, points.subarray(3 * first, 3 * (first + m)), W, S, flag);
    for (let k = 0; k < m; k++) {
      const i = first + k, kind = code[i];
      if (kind < -1) {
        const j = -kind - 2;
        out[3 * i] += delta[3 * j]; out[3 * i + 1] += delta[3 * j + 1]; out[3 * i + 2] += delta[3 * j + 2];
      } else if (kind > 0) {
        const f = kind - 1;
        restBarycentric(state, i, f, w);
        const a = 3 * triangles[3 * f], b = 3 * triangles[3 * f + 1], c = 3 * triangles[3 * f + 2];
        for (let a3 = 0; a3 < 3; a3++) out[3 * i + a3] += w[0] * delta[a + a3] + w[1] * delta[b + a3] + w[2] * delta[c + a3];
      } else if (flag[k]) robust.edit(i, delta, faces, involved, out);
      else { const Wi = scalar[i]; out[3 * i] += S[3 * k] / Wi; out[3 * i + 1] += S[3 * k + 1] / Wi; out[3 * i + 2] += S[3 * k + 2] / Wi; }
    }
  }
}

/**
 * lambda[i] = point i's normalised weight of cage vertex j (what moving j alone by δ adds: λ δ),
 * from the faces around j (`faces`, corners `involved`): one edit pass, kept so that dragging the
 * same vertex again costs a multiply-add a point.
 */
export function mvcVertexWeights(state: BindState, edges: MvcEdges, kernel: MvcKernel, j: number, faces: Int32Array, involved: Int32Array, lambda: Float64Array): void {
  const { cage, points, scalar, code, tol } = state;
  const triangles = cage.triangles, count = points.length / 3;
  const unit = new Float64Array(cage.vertices.length); unit[3 * j] = 1; // S.x = w_j
  const run: MvcCageRun = { vertices: cage.vertices, values: unit, ...mvcRunTopology(triangles, faces), vertexList: involved, tol };
  const W = new Float64Array(BLOCK), S = new Float64Array(3 * BLOCK), flag = new Uint8Array(BLOCK), robust = new MvcRobust(state, edges);
  const w = new Float64Array(3);
  for (let first = 0; first < count; first += BLOCK) {
    const m = Math.min(BLOCK, count - first);
    kernel.run(run, points.subarray(3 * first, 3 * (first + m)), W, S, flag);
    for (let k = 0; k < m; k++) {
      const i = first + k, kind = code[i];
      if (kind < -1) lambda[i] = -kind - 2 === j ? 1 : 0;
      else if (kind > 0) {
        const f = kind - 1, c = [0, 1, 2].find((q) => triangles[3 * f + q] === j);
        if (c === undefined) lambda[i] = 0;
        else { restBarycentric(state, i, f, w); lambda[i] = w[c]; }
      } else if (flag[k]) lambda[i] = robust.change(i, unit, faces, involved)[0];
      else lambda[i] = S[3 * k] / scalar[i];
    }
  }
}

/** The robust per-point path (Ju et al.'s section 3.3 on typed arrays), for the points the fast kernel flags. */
export class MvcRobust {
  private readonly U: Float64Array;
  private readonly T: Float64Array;
  private readonly w = new Float64Array(3);
  private readonly d = new Float64Array(3);
  private edgeList: Int32Array | null = null;
  private edgeFaces: Int32Array | null = null;

  constructor(private readonly state: BindState, private readonly edges: MvcEdges) {
    this.U = new Float64Array(4 * (state.cage.vertices.length / 3));
    this.T = new Float64Array(edges.edgeEnds.length);
  }

  /** Classifies point i, sets its code and scalar and, with `posed` and `out`, writes its deformed position. */
  full(i: number, posed: Float64Array | null, out: Float64Array | null): void {
    const { cage, points, scalar, code, tol } = this.state;
    const { vertices, triangles } = cage;
    const { edgeEnds, faceEdges } = this.edges, U = this.U, T = this.T, w = this.w;
    const n = vertices.length / 3, faceCount = triangles.length / 3;
    const at = mvcVertexTerms(vertices, points[3 * i], points[3 * i + 1], points[3 * i + 2], null, n, tol, U);
    if (at >= 0) {
      code[i] = -(at + 2); scalar[i] = 0;
      if (posed && out) { out[3 * i] = posed[3 * at]; out[3 * i + 1] = posed[3 * at + 1]; out[3 * i + 2] = posed[3 * at + 2]; }
      return;
    }
    mvcEdgeTerms(U, edgeEnds, null, edgeEnds.length / 2, T);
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
      return;
    }
    code[i] = CODE_REGULAR; scalar[i] = W;
    if (posed && out) { out[3 * i] = sx / W; out[3 * i + 1] = sy / W; out[3 * i + 2] = sz / W; }
  }

  /** out[i] += the change of regular point i for `delta`, from `faces` (corners `involved`). */
  edit(i: number, delta: Float64Array, faces: Int32Array, involved: Int32Array, out: Float64Array): void {
    const d = this.change(i, delta, faces, involved);
    out[3 * i] += d[0]; out[3 * i + 1] += d[1]; out[3 * i + 2] += d[2];
  }

  /** The change of regular point i for `delta` (a view, valid until the next call). */
  change(i: number, delta: Float64Array, faces: Int32Array, involved: Int32Array): Float64Array {
    const { cage, points, scalar, tol } = this.state;
    const { vertices, triangles } = cage;
    const { edgeEnds, faceEdges } = this.edges, U = this.U, T = this.T, w = this.w;
    if (this.edgeFaces !== faces) { this.edgeList = edgesOf(faces, faceEdges, edgeEnds.length / 2); this.edgeFaces = faces; }
    const edgeList = this.edgeList!;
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
    const W = scalar[i], d = this.d;
    d[0] = sx / W; d[1] = sy / W; d[2] = sz / W;
    return d;
  }
}

/** The distinct edges of `faces`. */
function edgesOf(faces: Int32Array, faceEdges: Int32Array, edgeCount: number): Int32Array {
  const mark = new Uint8Array(edgeCount), out: number[] = [];
  for (const f of faces) for (let k = 0; k < 3; k++) { const e = faceEdges[3 * f + k]; if (!mark[e]) { mark[e] = 1; out.push(e); } }
  return Int32Array.from(out);
}
