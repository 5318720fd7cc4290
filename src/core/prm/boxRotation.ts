// PyGeM's box rotation: R = Rx(a)·Ry(b)·Rz(c) from `rotation angle x|y|z` (degrees), each factor the
// counter-clockwise (right-hand) rotation about its axis (pygem/utils.py angles2matrix, called as
// angles2matrix(z, y, x), which multiplies Rx·Ry·Rz). Row-major 3×3; the box edges are its columns.
import type { Vec3 } from '../types.js';

const RADIANS = Math.PI / 180;

/** R = Rx·Ry·Rz for angles in degrees, row-major. */
export function rotationFromAngles(degrees: Vec3): Float64Array {
  const [a, b, c] = degrees.map((d) => d * RADIANS);
  const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cc = Math.cos(c), sc = Math.sin(c);
  // Ry·Rz, then Rx on the left (PyGeM multiplies (Rx·Ry)·Rz: the same matrix up to rounding).
  const m = [cb * cc, -cb * sc, sb, sc, cc, 0, -sb * cc, sb * sc, cb];
  return Float64Array.of(
    m[0], m[1], m[2],
    ca * m[3] - sa * m[6], ca * m[4] - sa * m[7], ca * m[5] - sa * m[8],
    sa * m[3] + ca * m[6], sa * m[4] + ca * m[7], sa * m[5] + ca * m[8],
  );
}

/**
 * Angles (degrees) with R = Rx(a)·Ry(b)·Rz(c) for a rotation matrix (row-major), b in [−90°, 90°].
 * R = [[cb·cc, −cb·sc, sb], [·, ·, −sa·cb], [·, ·, ca·cb]]. b from atan2(sb, |cb|) keeps its accuracy
 * at ±90°; a from the last column; c then from Rx(a)ᵀ·R = Ry·Rz, whose middle row is [sc, cc, 0], so
 * the three angles rebuild R even where a and c are not separately determined (gimbal lock).
 */
export function anglesFromRotation(r: ArrayLike<number>): Vec3 {
  const cb = Math.hypot(r[5], r[8]);
  const b = Math.atan2(r[2], cb);
  const a = Math.atan2(-r[5], r[8]);
  const ca = Math.cos(a), sa = Math.sin(a);
  const c = Math.atan2(ca * r[3] + sa * r[6], ca * r[4] + sa * r[7]);
  return [clean(a / RADIANS), clean(b / RADIANS), clean(c / RADIANS)];
}

/** −0 is written as 0. */
function clean(x: number): number {
  return x === 0 ? 0 : x;
}
