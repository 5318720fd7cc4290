// The fast path's Green terms (the same math as greenReference.ts, on scalars, no allocation):
// per face and point, the face's φ share of its three corners and its ψ.
import { GREEN_EPSILON } from './greenReference.js';

export const GREEN_NORMAL = 0;
/** The point is on the face (in its plane, inside it): φ is zero, out[4..6] are barycentric coordinates. */
export const GREEN_ON = 1;
/** The point is in the face's plane outside it: φ is zero. */
export const GREEN_PLANE = 2;

/**
 * Face f = (a, b, c) with unit outward normal normals[3f..], for the point (x, y, z): out[0..2] =
 * φ shares of a, b, c; out[3] = ψ_f; returns GREEN_NORMAL, GREEN_ON or GREEN_PLANE. `tol`: distance
 * below which the point is in the plane (and sub-triangles are degenerate).
 */
export function greenFace(vertices: Float64Array, normals: Float64Array, a: number, b: number, c: number, f: number,
  x: number, y: number, z: number, tol: number, out: Float64Array): number {
  const v0x = vertices[3 * a] - x, v0y = vertices[3 * a + 1] - y, v0z = vertices[3 * a + 2] - z;
  const v1x = vertices[3 * b] - x, v1y = vertices[3 * b + 1] - y, v1z = vertices[3 * b + 2] - z;
  const v2x = vertices[3 * c] - x, v2y = vertices[3 * c + 1] - y, v2z = vertices[3 * c + 2] - z;
  const nx = normals[3 * f], ny = normals[3 * f + 1], nz = normals[3 * f + 2];
  const h = v0x * nx + v0y * ny + v0z * nz;
  const px = h * nx, py = h * ny, pz = h * nz, cc = h * h;
  // ∫_t G as the signed sum over the sub-triangles (p, v_l, v_l+1)
  const sum = side(px, py, pz, v0x, v0y, v0z, v1x, v1y, v1z, nx, ny, nz) * triInt(px, py, pz, v0x, v0y, v0z, v1x, v1y, v1z, cc, tol)
    + side(px, py, pz, v1x, v1y, v1z, v2x, v2y, v2z, nx, ny, nz) * triInt(px, py, pz, v1x, v1y, v1z, v2x, v2y, v2z, cc, tol)
    + side(px, py, pz, v2x, v2y, v2z, v0x, v0y, v0z, nx, ny, nz) * triInt(px, py, pz, v2x, v2y, v2z, v0x, v0y, v0z, cc, tol);
  const I = -Math.abs(sum);
  out[3] = -I;
  if (Math.abs(h) <= tol) {
    out[0] = 0; out[1] = 0; out[2] = 0;
    const area = dotCross(v1x - v0x, v1y - v0y, v1z - v0z, v2x - v0x, v2y - v0y, v2z - v0z, nx, ny, nz);
    const b0 = dotCross(v1x, v1y, v1z, v2x, v2y, v2z, nx, ny, nz) / area;
    const b1 = dotCross(v2x, v2y, v2z, v0x, v0y, v0z, nx, ny, nz) / area;
    const b2 = 1 - b0 - b1;
    out[4] = b0; out[5] = b1; out[6] = b2;
    return b0 >= -GREEN_EPSILON && b1 >= -GREEN_EPSILON && b2 >= -GREEN_EPSILON ? GREEN_ON : GREEN_PLANE;
  }
  // II_l over the side triangles (η, v_l+1, v_l), N_l their unit normals v_l+1 × v_l
  const i0 = triInt(0, 0, 0, v1x, v1y, v1z, v0x, v0y, v0z, 0, tol);
  const i1 = triInt(0, 0, 0, v2x, v2y, v2z, v1x, v1y, v1z, 0, tol);
  const i2 = triInt(0, 0, 0, v0x, v0y, v0z, v2x, v2y, v2z, 0, tol);
  let n0x = v1y * v0z - v1z * v0y, n0y = v1z * v0x - v1x * v0z, n0z = v1x * v0y - v1y * v0x;
  let n1x = v2y * v1z - v2z * v1y, n1y = v2z * v1x - v2x * v1z, n1z = v2x * v1y - v2y * v1x;
  let n2x = v0y * v2z - v0z * v2y, n2y = v0z * v2x - v0x * v2z, n2z = v0x * v2y - v0y * v2x;
  const l0 = Math.sqrt(n0x * n0x + n0y * n0y + n0z * n0z), l1 = Math.sqrt(n1x * n1x + n1y * n1y + n1z * n1z), l2 = Math.sqrt(n2x * n2x + n2y * n2y + n2z * n2z);
  n0x /= l0; n0y /= l0; n0z /= l0; n1x /= l1; n1y /= l1; n1z /= l1; n2x /= l2; n2y /= l2; n2z /= l2;
  const wx = nx * I + n0x * i0 + n1x * i1 + n2x * i2;
  const wy = ny * I + n0y * i0 + n1y * i1 + n2y * i2;
  const wz = nz * I + n0z * i0 + n1z * i1 + n2z * i2;
  // corner l's share: (N_l+1 · w) / (N_l+1 · v_l)
  out[0] = (n1x * wx + n1y * wy + n1z * wz) / (n1x * v0x + n1y * v0y + n1z * v0z);
  out[1] = (n2x * wx + n2y * wy + n2z * wz) / (n2x * v1x + n2y * v1y + n2z * v1z);
  out[2] = (n0x * wx + n0y * wy + n0z * wz) / (n0x * v2x + n0y * v2y + n0z * v2z);
  return GREEN_NORMAL;
}

/** sign(((a - p) × (b - p)) · n). */
function side(px: number, py: number, pz: number, ax: number, ay: number, az: number, bx: number, by: number, bz: number, nx: number, ny: number, nz: number): number {
  const s = dotCross(ax - px, ay - py, az - pz, bx - px, by - py, bz - pz, nx, ny, nz);
  return s > 0 ? 1 : s < 0 ? -1 : 0;
}

function dotCross(ax: number, ay: number, az: number, bx: number, by: number, bz: number, nx: number, ny: number, nz: number): number {
  return (ay * bz - az * by) * nx + (az * bx - ax * bz) * ny + (ax * by - ay * bx) * nz;
}

/**
 * The paper's GCTriInt(p, v1, v2, η) with η at the origin and c = ‖p‖²; 0 for a degenerate triangle.
 * Both angles θ = π - α and π - α - β lie in (0, π), so sign(S) = 1, and S, C come from cos α, sin α,
 * cos β, sin β (dot and cross products) instead of acos then sin and cos; the two logs are one.
 */
function triInt(px: number, py: number, pz: number, ax: number, ay: number, az: number, bx: number, by: number, bz: number, c: number, tol: number): number {
  const ex = bx - ax, ey = by - ay, ez = bz - az; // v2 - v1
  const fx = px - ax, fy = py - ay, fz = pz - az; // p - v1
  const gx = px - bx, gy = py - by, gz = pz - bz; // p - v2
  const le = Math.sqrt(ex * ex + ey * ey + ez * ez), lf = Math.sqrt(fx * fx + fy * fy + fz * fz), lg = Math.sqrt(gx * gx + gy * gy + gz * gz);
  if (lf <= tol || lg <= tol) return 0;
  const crx = ey * fz - ez * fy, cry = ez * fx - ex * fz, crz = ex * fy - ey * fx;
  const cross = Math.sqrt(crx * crx + cry * cry + crz * crz);
  if (cross <= tol * le) return 0;
  const ca = (ex * fx + ey * fy + ez * fz) / (le * lf), sa = cross / (le * lf);
  const hx = fy * gz - fz * gy, hy = fz * gx - fx * gz, hz = fx * gy - fy * gx;
  const cb = (fx * gx + fy * gy + fz * gz) / (lf * lg), sb = Math.sqrt(hx * hx + hy * hy + hz * hz) / (lf * lg);
  const lambda = (cross * cross) / (le * le), sl = cross / le;
  const S1 = sa, C1 = -ca; // θ = π - α
  const S2 = sa * cb + ca * sb, C2 = sa * sb - ca * cb; // θ = π - α - β
  const log = Math.log(logArgument(S1, C1, c, lambda, sl) / logArgument(S2, C2, c, lambda, sl));
  if (c === 0) return (-1 / (4 * Math.PI)) * Math.abs(-0.5 * sl * log);
  const sc = Math.sqrt(c), beta = Math.atan2(sb, cb);
  const atans = Math.atan((sc * C1) / Math.sqrt(lambda + S1 * S1 * c)) - Math.atan((sc * C2) / Math.sqrt(lambda + S2 * S2 * c));
  return (-1 / (4 * Math.PI)) * Math.abs(-0.5 * (2 * sc * atans + sl * log) - sc * beta);
}

/** The argument of the paper's log at the angle with sine S and cosine C. */
function logArgument(S: number, C: number, c: number, lambda: number, sl: number): number {
  const oneMinusC = 1 - C;
  return ((2 * sl * S * S) / (oneMinusC * oneMinusC)) * (1 - (2 * c * C) / (c * (1 + C) + lambda + Math.sqrt(lambda * lambda + lambda * c * S * S)));
}

