// The fast path's mean value terms (the same math as mvcReference.ts, on typed arrays, no
// allocation): per point the unit vectors and distances to the cage vertices, then per face the
// three unnormalised weights of Ju, Schaefer and Warren's robust formulation, with the angles per
// edge (shared by its two faces).
import { MVC_EPSILON } from './mvcReference.js';

export const FACE_NORMAL = 0;
/** The point is on the face: `out` holds its barycentric coordinates. */
export const FACE_ON = 1;
/** The point is in the face's plane outside it: the face adds nothing. */
export const FACE_SKIP = 2;

/**
 * U[4j..4j+3] = unit vector from (x, y, z) to vertex j and the distance, for the vertices `list`
 * (all when null). Returns the first vertex closer than `tol`, or -1.
 */
export function mvcVertexTerms(vertices: Float64Array, x: number, y: number, z: number, list: Int32Array | null, count: number, tol: number, U: Float64Array): number {
  for (let k = 0; k < count; k++) {
    const j = list === null ? k : list[k];
    const dx = vertices[3 * j] - x, dy = vertices[3 * j + 1] - y, dz = vertices[3 * j + 2] - z;
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (d < tol) return j;
    const o = 4 * j;
    U[o] = dx / d; U[o + 1] = dy / d; U[o + 2] = dz / d; U[o + 3] = d;
  }
  return -1;
}

/**
 * T[2e] = chord between the unit vectors of edge e's ends (at most 2), T[2e+1] = the angle it
 * subtends, θ = 2 asin(chord / 2) (robust for small angles), for the edges `list` (all when null).
 * Each edge is shared by two faces, so this halves the arcsines.
 */
export function mvcEdgeTerms(U: Float64Array, edgeEnds: Int32Array, list: Int32Array | null, count: number, T: Float64Array): void {
  for (let k = 0; k < count; k++) {
    const e = list === null ? k : list[k];
    const a = 4 * edgeEnds[2 * e], b = 4 * edgeEnds[2 * e + 1];
    const l = Math.min(2, Math.sqrt((U[a] - U[b]) ** 2 + (U[a + 1] - U[b + 1]) ** 2 + (U[a + 2] - U[b + 2]) ** 2));
    T[2 * e] = l;
    T[2 * e + 1] = 2 * Math.asin(0.5 * l);
  }
}

/**
 * The face (a, b, c)'s unnormalised weights of its three corners into out[0..2], or FACE_ON (out:
 * barycentric coordinates) / FACE_SKIP. e0, e1, e2: the edges opposite a, b, c (terms in T).
 * With φ = θ/2: sin φ = l/2, cos φ = sqrt(1 - l²/4), so sin θ, cos θ and sin h, cos h (h = Σφ)
 * follow from products, without more trigonometry.
 */
export function mvcFace(U: Float64Array, T: Float64Array, a: number, b: number, c: number, e0: number, e1: number, e2: number, out: Float64Array): number {
  const oa = 4 * a, ob = 4 * b, oc = 4 * c;
  const l0 = T[2 * e0], l1 = T[2 * e1], l2 = T[2 * e2];
  const t0 = T[2 * e0 + 1], t1 = T[2 * e1 + 1], t2 = T[2 * e2 + 1];
  const da = U[oa + 3], db = U[ob + 3], dc = U[oc + 3];
  const h = 0.5 * (t0 + t1 + t2);
  const p0 = 0.5 * l0, p1 = 0.5 * l1, p2 = 0.5 * l2; // sin φ_i
  const q0 = Math.sqrt(1 - p0 * p0), q1 = Math.sqrt(1 - p1 * p1), q2 = Math.sqrt(1 - p2 * p2); // cos φ_i
  const s0 = 2 * p0 * q0, s1 = 2 * p1 * q1, s2 = 2 * p2 * q2; // sin θ_i
  if (Math.PI - h < MVC_EPSILON) {
    const w0 = s0 * dc * db, w1 = s1 * da * dc, w2 = s2 * db * da;
    const sum = w0 + w1 + w2;
    out[0] = w0 / sum; out[1] = w1 / sum; out[2] = w2 / sum;
    return FACE_ON;
  }
  // sin h, cos h of h = φ0 + φ1 + φ2 by the addition formulas
  const s01 = p0 * q1 + q0 * p1, c01 = q0 * q1 - p0 * p1;
  const sinH = s01 * q2 + c01 * p2, cosH = c01 * q2 - s01 * p2, sh = 2 * sinH;
  const k0 = 1 - 2 * p0 * p0, k1 = 1 - 2 * p1 * p1, k2 = 1 - 2 * p2 * p2; // cos θ_i
  const c0 = (sh * (sinH * k0 - cosH * s0)) / (s1 * s2) - 1;
  const c1 = (sh * (sinH * k1 - cosH * s1)) / (s2 * s0) - 1;
  const c2 = (sh * (sinH * k2 - cosH * s2)) / (s0 * s1) - 1;
  const ax = U[oa], ay = U[oa + 1], az = U[oa + 2], bx = U[ob], by = U[ob + 1], bz = U[ob + 2], cx = U[oc], cy = U[oc + 1], cz = U[oc + 2];
  const det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  const sign = det > 0 ? 1 : det < 0 ? -1 : 0;
  const r0 = sign * Math.sqrt(Math.max(0, 1 - c0 * c0));
  const r1 = sign * Math.sqrt(Math.max(0, 1 - c1 * c1));
  const r2 = sign * Math.sqrt(Math.max(0, 1 - c2 * c2));
  if (Math.abs(r0) <= MVC_EPSILON || Math.abs(r1) <= MVC_EPSILON || Math.abs(r2) <= MVC_EPSILON) return FACE_SKIP;
  out[0] = (t0 - c1 * t2 - c2 * t1) / (da * s1 * r2);
  out[1] = (t1 - c2 * t0 - c0 * t2) / (db * s2 * r0);
  out[2] = (t2 - c0 * t1 - c1 * t0) / (dc * s0 * r1);
  return FACE_NORMAL;
}

/** The cage's undirected edges (ends, 2 per edge) and per face the edge opposite each corner. */
export function cageEdges(n: number, triangles: Uint32Array): { edgeEnds: Int32Array; faceEdges: Int32Array } {
  const ids = new Map<number, number>(), ends: number[] = [];
  const faceEdges = new Int32Array(triangles.length);
  for (let t = 0; t < triangles.length; t++) {
    const f = t - (t % 3), i = t % 3;
    const a = triangles[f + ((i + 1) % 3)], b = triangles[f + ((i + 2) % 3)]; // opposite corner i
    const key = Math.min(a, b) * n + Math.max(a, b);
    let e = ids.get(key);
    if (e === undefined) { e = ends.length / 2; ids.set(key, e); ends.push(a, b); }
    faceEdges[t] = e;
  }
  return { edgeEnds: Int32Array.from(ends), faceEdges };
}
