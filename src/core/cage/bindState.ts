// What a cage binding keeps per point, and the codes it classifies points by. 12 bytes a point:
// one float64 (MVC: the normalisation W = Σ_j w_j; Green on the cage: the double layer's jump)
// and one int32 code.
import type { Cage } from './cage.js';

/** A point off the cage, inside (Green) or anywhere (MVC). */
export const CODE_REGULAR = 0;
/** Green: a point outside the cage, left where it is. */
export const CODE_OUTSIDE = -1;
// f + 1 (> 0): the point is on face f; -(j + 2) (< -1): the point is at vertex j (MVC)

export interface BindState {
  readonly cage: Cage;
  readonly points: Float64Array;
  readonly scalar: Float64Array;
  readonly code: Int32Array;
  /** Distances below this are zero (a fraction of the cage diagonal). */
  readonly tol: number;
}

/**
 * Barycentric coordinates of point i on face f (rest cage) into out[0..2]: the point's projection,
 * by the sub-triangle areas against the face's area vector.
 */
export function restBarycentric(state: BindState, i: number, f: number, out: Float64Array): void {
  const { vertices, triangles } = state.cage;
  const p = state.points, x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
  const a = 3 * triangles[3 * f], b = 3 * triangles[3 * f + 1], c = 3 * triangles[3 * f + 2];
  const ax = vertices[a] - x, ay = vertices[a + 1] - y, az = vertices[a + 2] - z;
  const bx = vertices[b] - x, by = vertices[b + 1] - y, bz = vertices[b + 2] - z;
  const cx = vertices[c] - x, cy = vertices[c + 1] - y, cz = vertices[c + 2] - z;
  const ux = bx - ax, uy = by - ay, uz = bz - az, vx = cx - ax, vy = cy - ay, vz = cz - az;
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const nn = nx * nx + ny * ny + nz * nz;
  const b0 = ((by * cz - bz * cy) * nx + (bz * cx - bx * cz) * ny + (bx * cy - by * cx) * nz) / nn;
  const b1 = ((cy * az - cz * ay) * nx + (cz * ax - cx * az) * ny + (cx * ay - cy * ax) * nz) / nn;
  out[0] = b0; out[1] = b1; out[2] = 1 - b0 - b1;
}
