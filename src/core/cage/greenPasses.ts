// Green coordinates over all points: the full pass (classifies each point: inside, outside, on a
// face with its jump; with a posed cage, writes Σ φ_i v'_i + Σ ψ_f s_f n'_f; the fast kernel, and
// the robust path for the points it flags) and the edit pass (plain JS),
// which adds the φ δ of the moved vertices and the ψ Δ(s n') of their faces, from those faces only.
import { CODE_OUTSIDE, CODE_REGULAR, restBarycentric, type BindState } from './bindState.js';
import { GREEN_NORMAL, GREEN_ON, greenEdgeTerms, greenFace, greenVertexTerms, type GreenGeometry } from './greenKernel.js';
import { greenRunFaces, type GreenCageRun, type GreenKernel } from '../wasm/greenLayout.js';

/** Unit outward normal per face of the rest cage. */
export function faceNormals(vertices: Float64Array, triangles: Uint32Array): Float64Array {
  const out = new Float64Array(triangles.length);
  for (let f = 0; f < triangles.length / 3; f++) {
    const n = areaVector(vertices, triangles, f);
    const l = Math.hypot(n[0], n[1], n[2]);
    out[3 * f] = n[0] / l; out[3 * f + 1] = n[1] / l; out[3 * f + 2] = n[2] / l;
  }
  return out;
}

/** s_f n'_f (the paper's stretch times the posed unit normal) for the faces `list` (all when null). */
export function greenFaceTerms(rest: Float64Array, posed: Float64Array, triangles: Uint32Array, list: Int32Array | null, into: Float64Array): void {
  const count = list === null ? triangles.length / 3 : list.length;
  for (let q = 0; q < count; q++) {
    const f = list === null ? q : list[q];
    const i = 3 * triangles[3 * f], j = 3 * triangles[3 * f + 1], k = 3 * triangles[3 * f + 2];
    const ux = rest[j] - rest[i], uy = rest[j + 1] - rest[i + 1], uz = rest[j + 2] - rest[i + 2];
    const vx = rest[k] - rest[i], vy = rest[k + 1] - rest[i + 1], vz = rest[k + 2] - rest[i + 2];
    const px = posed[j] - posed[i], py = posed[j + 1] - posed[i + 1], pz = posed[j + 2] - posed[i + 2];
    const qx = posed[k] - posed[i], qy = posed[k + 1] - posed[i + 1], qz = posed[k + 2] - posed[i + 2];
    const area2 = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    const uu = ux * ux + uy * uy + uz * uz, vv = vx * vx + vy * vy + vz * vz, uv = ux * vx + uy * vy + uz * vz;
    const pp = px * px + py * py + pz * pz, qq = qx * qx + qy * qy + qz * qz, pq = px * qx + py * qy + pz * qz;
    const s = Math.sqrt(Math.max(0, pp * vv - 2 * pq * uv + qq * uu)) / (Math.SQRT2 * area2); // sqrt(8)·area = sqrt(2)·|u×v|
    const nx = py * qz - pz * qy, ny = pz * qx - px * qz, nz = px * qy - py * qx;
    const l = Math.hypot(nx, ny, nz);
    const k2 = l > 0 ? s / l : 0;
    into[3 * f] = nx * k2; into[3 * f + 1] = ny * k2; into[3 * f + 2] = nz * k2;
  }
}

/** Points per call of the fast kernel. */
const BLOCK = 16384;
/** Heights over a face, distances to a vertex or an edge's line below this many `tol` take the robust path. */
const NEAR = 1e3;

/**
 * Classifies every point (code, scalar) and, with `posed`, `terms` and `out`, writes its deformed
 * position: the fast kernel (wasm or its twin, src/core/wasm/greenLayout.ts) over blocks of points,
 * then the robust per-point path for the points it flags.
 */
export function greenFullPass(state: BindState, geometry: GreenGeometry, kernel: GreenKernel, posed: Float64Array | null, terms: Float64Array | null, out: Float64Array | null): void {
  const { cage, points, scalar, code, tol } = state;
  const count = points.length / 3;
  const run: GreenCageRun = {
    vertices: cage.vertices, values: posed ?? cage.vertices, edgeEnds: geometry.edgeEnds, edgeDir: geometry.edgeDir,
    ...greenRunFaces(cage.triangles, geometry.faceEdges, geometry.normals, geometry.edgeNormals, geometry.edgeLength, posed ? terms : null),
    near: NEAR * tol,
  };
  const T = new Float64Array(BLOCK), S = new Float64Array(3 * BLOCK), flag = new Uint8Array(BLOCK), robust = new GreenRobust(state, geometry);
  for (let first = 0; first < count; first += BLOCK) {
    const m = Math.min(BLOCK, count - first);
    kernel.run(run, points.subarray(3 * first, 3 * (first + m)), T, S, flag);
    for (let k = 0; k < m; k++) {
      const i = first + k;
      if (flag[k]) { robust.full(i, posed, terms, out); continue; }
      scalar[i] = 0;
      if (T[k] > 0.5) {
        code[i] = CODE_REGULAR;
        if (posed && out) { out[3 * i] = S[3 * k]; out[3 * i + 1] = S[3 * k + 1]; out[3 * i + 2] = S[3 * k + 2]; }
      } else {
        code[i] = CODE_OUTSIDE;
        if (out) { out[3 * i] = points[3 * i]; out[3 * i + 1] = points[3 * i + 1]; out[3 * i + 2] = points[3 * i + 2]; }
      }
    }
  }
}

/** The robust per-point full pass (greenKernel.ts on typed arrays), for the points the fast kernel flags. */
export class GreenRobust {
  private readonly g = new Float64Array(7);
  private readonly bary = new Float64Array(3);
  private readonly P: Float64Array;
  private readonly E: Float64Array;

  constructor(private readonly state: BindState, private readonly geometry: GreenGeometry) {
    this.P = new Float64Array(state.cage.vertices.length / 3 * 4);
    this.E = new Float64Array(geometry.edgeEnds.length / 2);
  }

  full(i: number, posed: Float64Array | null, terms: Float64Array | null, out: Float64Array | null): void {
    const { cage, points, scalar, code, tol } = this.state;
    const { vertices, triangles } = cage;
    const geometry = this.geometry, g = this.g, bary = this.bary, P = this.P, E = this.E;
    const faceCount = triangles.length / 3;
    const x = points[3 * i], y = points[3 * i + 1], z = points[3 * i + 2];
    greenVertexTerms(vertices, x, y, z, null, vertices.length / 3, P);
    greenEdgeTerms(geometry, P, null, E.length, tol, E);
    let total = 0, on = -1, sx = 0, sy = 0, sz = 0;
    for (let f = 0; f < faceCount; f++) {
      const a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
      const kind = greenFace(geometry, P, E, a, b, c, f, tol, g);
      if (kind === GREEN_ON && on < 0) { on = f; bary[0] = g[4]; bary[1] = g[5]; bary[2] = g[6]; }
      if (kind === GREEN_NORMAL) total += g[0] + g[1] + g[2];
      if (posed && terms) {
        const psi = g[3];
        sx += g[0] * posed[3 * a] + g[1] * posed[3 * b] + g[2] * posed[3 * c] + psi * terms[3 * f];
        sy += g[0] * posed[3 * a + 1] + g[1] * posed[3 * b + 1] + g[2] * posed[3 * c + 1] + psi * terms[3 * f + 1];
        sz += g[0] * posed[3 * a + 2] + g[1] * posed[3 * b + 2] + g[2] * posed[3 * c + 2] + psi * terms[3 * f + 2];
      }
    }
    if (on >= 0) {
      // on the cage: the jump 1 - Σφ goes to the face's corners by barycentric coordinates
      const missing = 1 - total;
      code[i] = on + 1; scalar[i] = missing;
      if (posed && out) {
        const a = 3 * triangles[3 * on], b = 3 * triangles[3 * on + 1], c = 3 * triangles[3 * on + 2];
        out[3 * i] = sx + missing * (bary[0] * posed[a] + bary[1] * posed[b] + bary[2] * posed[c]);
        out[3 * i + 1] = sy + missing * (bary[0] * posed[a + 1] + bary[1] * posed[b + 1] + bary[2] * posed[c + 1]);
        out[3 * i + 2] = sz + missing * (bary[0] * posed[a + 2] + bary[1] * posed[b + 2] + bary[2] * posed[c + 2]);
      }
      return;
    }
    scalar[i] = 0;
    if (total > 0.5) {
      code[i] = CODE_REGULAR;
      if (posed && out) { out[3 * i] = sx; out[3 * i + 1] = sy; out[3 * i + 2] = sz; }
    } else {
      code[i] = CODE_OUTSIDE;
      if (out) { out[3 * i] = x; out[3 * i + 1] = y; out[3 * i + 2] = z; }
    }
  }
}

/** out += the change for the moved vertices' `delta` and their faces' change of s_f n'_f, `dTerms`. */
export function greenEditPass(state: BindState, geometry: GreenGeometry, delta: Float64Array, faces: Int32Array, involved: Int32Array, dTerms: Float64Array, out: Float64Array): void {
  const { cage, points, scalar, code, tol } = state;
  const { vertices, triangles } = cage;
  const count = points.length / 3;
  const g = new Float64Array(7);
  const P = new Float64Array(vertices.length / 3 * 4), E = new Float64Array(geometry.edgeEnds.length / 2);
  const edgeList = edgesOf(faces, geometry.faceEdges, E.length);
  for (let i = 0; i < count; i++) {
    const kind = code[i];
    if (kind === CODE_OUTSIDE) continue;
    greenVertexTerms(vertices, points[3 * i], points[3 * i + 1], points[3 * i + 2], involved, involved.length, P);
    greenEdgeTerms(geometry, P, edgeList, edgeList.length, tol, E);
    let sx = 0, sy = 0, sz = 0;
    for (let q = 0; q < faces.length; q++) {
      const f = faces[q];
      const a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
      greenFace(geometry, P, E, a, b, c, f, tol, g);
      const psi = g[3];
      sx += g[0] * delta[3 * a] + g[1] * delta[3 * b] + g[2] * delta[3 * c] + psi * dTerms[3 * f];
      sy += g[0] * delta[3 * a + 1] + g[1] * delta[3 * b + 1] + g[2] * delta[3 * c + 1] + psi * dTerms[3 * f + 1];
      sz += g[0] * delta[3 * a + 2] + g[1] * delta[3 * b + 2] + g[2] * delta[3 * c + 2] + psi * dTerms[3 * f + 2];
    }
    if (kind > 0) {
      const f = kind - 1, missing = scalar[i];
      restBarycentric(state, i, f, g);
      const a = 3 * triangles[3 * f], b = 3 * triangles[3 * f + 1], c = 3 * triangles[3 * f + 2];
      sx += missing * (g[0] * delta[a] + g[1] * delta[b] + g[2] * delta[c]);
      sy += missing * (g[0] * delta[a + 1] + g[1] * delta[b + 1] + g[2] * delta[c + 1]);
      sz += missing * (g[0] * delta[a + 2] + g[1] * delta[b + 2] + g[2] * delta[c + 2]);
    }
    out[3 * i] += sx; out[3 * i + 1] += sy; out[3 * i + 2] += sz;
  }
}

function areaVector(v: Float64Array, t: Uint32Array, f: number): [number, number, number] {
  const a = 3 * t[3 * f], b = 3 * t[3 * f + 1], c = 3 * t[3 * f + 2];
  const ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
  const vx = v[c] - v[a], vy = v[c + 1] - v[a + 1], vz = v[c + 2] - v[a + 2];
  return [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
}

/** The distinct edges of `faces`. */
function edgesOf(faces: Int32Array, faceEdges: Int32Array, edgeCount: number): Int32Array {
  const mark = new Uint8Array(edgeCount), out: number[] = [];
  for (const f of faces) for (let k = 0; k < 3; k++) { const e = faceEdges[3 * f + k]; if (!mark[e]) { mark[e] = 1; out.push(e); } }
  return Int32Array.from(out);
}
