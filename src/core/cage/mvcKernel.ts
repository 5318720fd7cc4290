// The fast path's mean value terms (the same math as mvcReference.ts, on typed arrays, no
// allocation): per point the unit vectors and distances to the cage vertices, then per face the
// three unnormalised weights of Ju, Schaefer and Warren's robust formulation.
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

/** The face (a, b, c)'s unnormalised weights of its three corners into out[0..2], or FACE_ON / FACE_SKIP. */
export function mvcFace(U: Float64Array, a: number, b: number, c: number, out: Float64Array): number {
  const oa = 4 * a, ob = 4 * b, oc = 4 * c;
  const ax = U[oa], ay = U[oa + 1], az = U[oa + 2], da = U[oa + 3];
  const bx = U[ob], by = U[ob + 1], bz = U[ob + 2], db = U[ob + 3];
  const cx = U[oc], cy = U[oc + 1], cz = U[oc + 2], dc = U[oc + 3];
  // θ_i opposite corner i, from the chord between the other two (robust for small angles)
  const t0 = 2 * Math.asin(Math.min(1, 0.5 * Math.sqrt((bx - cx) ** 2 + (by - cy) ** 2 + (bz - cz) ** 2)));
  const t1 = 2 * Math.asin(Math.min(1, 0.5 * Math.sqrt((cx - ax) ** 2 + (cy - ay) ** 2 + (cz - az) ** 2)));
  const t2 = 2 * Math.asin(Math.min(1, 0.5 * Math.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2)));
  const h = 0.5 * (t0 + t1 + t2);
  const s0 = Math.sin(t0), s1 = Math.sin(t1), s2 = Math.sin(t2);
  if (Math.PI - h < MVC_EPSILON) {
    const w0 = s0 * dc * db, w1 = s1 * da * dc, w2 = s2 * db * da;
    const sum = w0 + w1 + w2;
    out[0] = w0 / sum; out[1] = w1 / sum; out[2] = w2 / sum;
    return FACE_ON;
  }
  const sh = 2 * Math.sin(h);
  const c0 = (sh * Math.sin(h - t0)) / (s1 * s2) - 1;
  const c1 = (sh * Math.sin(h - t1)) / (s2 * s0) - 1;
  const c2 = (sh * Math.sin(h - t2)) / (s0 * s1) - 1;
  const det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  const sign = det > 0 ? 1 : det < 0 ? -1 : 0;
  const q0 = sign * Math.sqrt(Math.max(0, 1 - c0 * c0));
  const q1 = sign * Math.sqrt(Math.max(0, 1 - c1 * c1));
  const q2 = sign * Math.sqrt(Math.max(0, 1 - c2 * c2));
  if (Math.abs(q0) <= MVC_EPSILON || Math.abs(q1) <= MVC_EPSILON || Math.abs(q2) <= MVC_EPSILON) return FACE_SKIP;
  out[0] = (t0 - c1 * t2 - c2 * t1) / (da * s1 * q2);
  out[1] = (t1 - c2 * t0 - c0 * t2) / (db * s2 * q0);
  out[2] = (t2 - c0 * t1 - c1 * t0) / (dc * s0 * q1);
  return FACE_NORMAL;
}
