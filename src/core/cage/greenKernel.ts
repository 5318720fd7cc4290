// The fast path's Green terms: the same integrals as greenReference.ts (the paper's GCTriInt),
// in the closed form of the single-layer potential of a triangle (Wilton et al. 1984):
//   ∫_f 1/‖ξ - η‖ dξ = Σ_edges t_e E_e - |h| |Ω_f|,
// t_e the in-plane distance from η's projection to the edge's line (positive inside), h the height
// of η over the face, Ω_f its solid angle (van Oosterom–Strackee) and E_e = ln((R_b + t_b)/(R_a + t_a))
// a per-edge log (R: distances to the ends, t: their positions along the edge) that the edge's two
// faces and the side triangles (η, edge) of Algorithm 1 share: one log per edge and one atan2 per
// face, instead of GCTriInt's six per face. On typed arrays, no allocation.
import { GREEN_EPSILON } from './greenReference.js';

export const GREEN_NORMAL = 0;
/** The point is on the face (in its plane, inside it): φ is zero, out[4..6] are barycentric coordinates. */
export const GREEN_ON = 1;
/** The point is in the face's plane outside it: φ is zero. */
export const GREEN_PLANE = 2;

const FOUR_PI = 4 * Math.PI;

/** The rest cage's per-face and per-edge constants the kernel uses. */
export interface GreenGeometry {
  /** Unit outward normal per face (3 per face). */
  readonly normals: Float64Array;
  /** Ends of each undirected edge (2 per edge). */
  readonly edgeEnds: Int32Array;
  /** Unit direction of each edge, from its first end to its second (3 per edge), and its length. */
  readonly edgeDir: Float64Array;
  readonly edgeLength: Float64Array;
  /** Per face, the edge from corner l to corner l + 1 (3 per face). */
  readonly faceEdges: Int32Array;
  /** Per face and corner l, the in-plane outward normal of edge l → l + 1 (9 per face). */
  readonly edgeNormals: Float64Array;
}

export function greenGeometry(vertices: Float64Array, triangles: Uint32Array, normals: Float64Array): GreenGeometry {
  const n = vertices.length / 3, ids = new Map<number, number>(), ends: number[] = [];
  const faceEdges = new Int32Array(triangles.length), edgeNormals = new Float64Array(3 * triangles.length);
  for (let t = 0; t < triangles.length; t++) {
    const f = t - (t % 3), a = triangles[t], b = triangles[f + ((t + 1) % 3)];
    const key = Math.min(a, b) * n + Math.max(a, b);
    let e = ids.get(key);
    if (e === undefined) { e = ends.length / 2; ids.set(key, e); ends.push(a, b); }
    faceEdges[t] = e;
    const dx = vertices[3 * b] - vertices[3 * a], dy = vertices[3 * b + 1] - vertices[3 * a + 1], dz = vertices[3 * b + 2] - vertices[3 * a + 2];
    const l = Math.hypot(dx, dy, dz), nx = normals[f], ny = normals[f + 1], nz = normals[f + 2];
    // (edge direction) × n points away from the face
    edgeNormals[3 * t] = (dy * nz - dz * ny) / l; edgeNormals[3 * t + 1] = (dz * nx - dx * nz) / l; edgeNormals[3 * t + 2] = (dx * ny - dy * nx) / l;
  }
  const edgeEnds = Int32Array.from(ends), edgeCount = edgeEnds.length / 2;
  const edgeDir = new Float64Array(3 * edgeCount), edgeLength = new Float64Array(edgeCount);
  for (let e = 0; e < edgeCount; e++) {
    const a = 3 * edgeEnds[2 * e], b = 3 * edgeEnds[2 * e + 1];
    const dx = vertices[b] - vertices[a], dy = vertices[b + 1] - vertices[a + 1], dz = vertices[b + 2] - vertices[a + 2];
    const l = Math.hypot(dx, dy, dz);
    edgeLength[e] = l; edgeDir[3 * e] = dx / l; edgeDir[3 * e + 1] = dy / l; edgeDir[3 * e + 2] = dz / l;
  }
  return { normals, edgeEnds, edgeDir, edgeLength, faceEdges, edgeNormals };
}

/** P[4j..4j+3] = vertex j minus (x, y, z) and its length, for the vertices `list` (all when null). */
export function greenVertexTerms(vertices: Float64Array, x: number, y: number, z: number, list: Int32Array | null, count: number, P: Float64Array): void {
  for (let k = 0; k < count; k++) {
    const j = list === null ? k : list[k];
    const dx = vertices[3 * j] - x, dy = vertices[3 * j + 1] - y, dz = vertices[3 * j + 2] - z, o = 4 * j;
    P[o] = dx; P[o + 1] = dy; P[o + 2] = dz; P[o + 3] = Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
}

/** E[e] = the edge's log term for the edges `list` (all when null); 0 when the point is on the edge within `tol`. */
export function greenEdgeTerms(g: GreenGeometry, P: Float64Array, list: Int32Array | null, count: number, tol: number, E: Float64Array): void {
  const { edgeEnds, edgeDir } = g;
  for (let k = 0; k < count; k++) {
    const e = list === null ? k : list[k];
    const a = 4 * edgeEnds[2 * e], b = 4 * edgeEnds[2 * e + 1];
    const ux = edgeDir[3 * e], uy = edgeDir[3 * e + 1], uz = edgeDir[3 * e + 2];
    const ta = P[a] * ux + P[a + 1] * uy + P[a + 2] * uz, tb = P[b] * ux + P[b + 1] * uy + P[b + 2] * uz;
    const Ra = P[a + 3], Rb = P[b + 3];
    // the form without cancellation: R + t is small where t ≈ -R (the point beyond the end)
    if (Ra <= tol || Rb <= tol) E[e] = 0; // at an end: the terms it multiplies vanish
    else if (ta >= 0) E[e] = Math.log((Rb + tb) / (Ra + ta));
    else if (tb <= 0) E[e] = Math.log((Ra - ta) / (Rb - tb));
    else {
      const cx = P[a + 1] * uz - P[a + 2] * uy, cy = P[a + 2] * ux - P[a] * uz, cz = P[a] * uy - P[a + 1] * ux;
      const d2 = cx * cx + cy * cy + cz * cz;
      E[e] = d2 <= tol * tol ? 0 : Math.log(((Rb + tb) * (Ra - ta)) / d2);
    }
  }
}

/**
 * Face f = (a, b, c) for the point whose vertex and edge terms are in P and E: out[0..2] = φ shares
 * of a, b, c; out[3] = ψ_f; returns GREEN_NORMAL, GREEN_ON or GREEN_PLANE.
 */
export function greenFace(g: GreenGeometry, P: Float64Array, E: Float64Array, a: number, b: number, c: number, f: number, tol: number, out: Float64Array): number {
  const { normals, faceEdges, edgeNormals, edgeLength } = g;
  const oa = 4 * a, ob = 4 * b, oc = 4 * c;
  const v0x = P[oa], v0y = P[oa + 1], v0z = P[oa + 2], r0 = P[oa + 3];
  const v1x = P[ob], v1y = P[ob + 1], v1z = P[ob + 2], r1 = P[ob + 3];
  const v2x = P[oc], v2y = P[oc + 1], v2z = P[oc + 2], r2 = P[oc + 3];
  const nx = normals[3 * f], ny = normals[3 * f + 1], nz = normals[3 * f + 2];
  const h = v0x * nx + v0y * ny + v0z * nz;
  const e0 = faceEdges[3 * f], e1 = faceEdges[3 * f + 1], e2 = faceEdges[3 * f + 2];
  const E0 = E[e0], E1 = E[e1], E2 = E[e2], m = 9 * f;
  const t0 = v0x * edgeNormals[m] + v0y * edgeNormals[m + 1] + v0z * edgeNormals[m + 2];
  const t1 = v1x * edgeNormals[m + 3] + v1y * edgeNormals[m + 4] + v1z * edgeNormals[m + 5];
  const t2 = v2x * edgeNormals[m + 6] + v2y * edgeNormals[m + 7] + v2z * edgeNormals[m + 8];
  // solid angle (van Oosterom–Strackee): tan(Ω/2) = det / (r0 r1 r2 + Σ (vi·vj) rk)
  const det = v0x * (v1y * v2z - v1z * v2y) - v0y * (v1x * v2z - v1z * v2x) + v0z * (v1x * v2y - v1y * v2x);
  const denom = r0 * r1 * r2 + (v0x * v1x + v0y * v1y + v0z * v1z) * r2 + (v0x * v2x + v0y * v2y + v0z * v2z) * r1 + (v1x * v2x + v1y * v2y + v1z * v2z) * r0;
  const omega = Math.abs(2 * Math.atan2(det, denom));
  // t_l = (v_l - η)·û_l: the in-plane distance from η's projection to edge l's line, ≥ 0 inside
  const psi = (t0 * E0 + t1 * E1 + t2 * E2 - Math.abs(h) * omega) / FOUR_PI;
  out[3] = psi;
  if (Math.abs(h) <= tol) {
    out[0] = 0; out[1] = 0; out[2] = 0;
    const area = dotCross(v1x - v0x, v1y - v0y, v1z - v0z, v2x - v0x, v2y - v0y, v2z - v0z, nx, ny, nz);
    const b0 = dotCross(v1x, v1y, v1z, v2x, v2y, v2z, nx, ny, nz) / area;
    const b1 = dotCross(v2x, v2y, v2z, v0x, v0y, v0z, nx, ny, nz) / area;
    const b2 = 1 - b0 - b1;
    out[4] = b0; out[5] = b1; out[6] = b2;
    return b0 >= -GREEN_EPSILON && b1 >= -GREEN_EPSILON && b2 >= -GREEN_EPSILON ? GREEN_ON : GREEN_PLANE;
  }
  // side triangles (η, v_l, v_l+1): N_l II_l = -(E_l / (4π L_l)) (v_l+1 × v_l)
  const q0x = v1y * v0z - v1z * v0y, q0y = v1z * v0x - v1x * v0z, q0z = v1x * v0y - v1y * v0x;
  const q1x = v2y * v1z - v2z * v1y, q1y = v2z * v1x - v2x * v1z, q1z = v2x * v1y - v2y * v1x;
  const q2x = v0y * v2z - v0z * v2y, q2y = v0z * v2x - v0x * v2z, q2z = v0x * v2y - v0y * v2x;
  const k0 = E0 / (FOUR_PI * edgeLength[e0]), k1 = E1 / (FOUR_PI * edgeLength[e1]), k2 = E2 / (FOUR_PI * edgeLength[e2]);
  const wx = -psi * nx - k0 * q0x - k1 * q1x - k2 * q2x;
  const wy = -psi * ny - k0 * q0y - k1 * q1y - k2 * q2y;
  const wz = -psi * nz - k0 * q0z - k1 * q1z - k2 * q2z;
  // corner l's share: (q_l+1 · w) / (q_l+1 · v_l)
  out[0] = (q1x * wx + q1y * wy + q1z * wz) / (q1x * v0x + q1y * v0y + q1z * v0z);
  out[1] = (q2x * wx + q2y * wy + q2z * wz) / (q2x * v1x + q2y * v1y + q2z * v1z);
  out[2] = (q0x * wx + q0y * wy + q0z * wz) / (q0x * v2x + q0y * v2y + q0z * v2z);
  return GREEN_NORMAL;
}

function dotCross(ax: number, ay: number, az: number, bx: number, by: number, bz: number, nx: number, ny: number, nz: number): number {
  return (ay * bz - az * by) * nx + (az * bx - ax * bz) * ny + (ax * by - ay * bx) * nz;
}
