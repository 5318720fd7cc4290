import type { Vec3 } from '../../core/index.js';

/**
 * What typing one field of an x / y / z group writes: the stored vector with that component replaced.
 * The fields show 3 decimals; the other components are written as stored, never as the rounded text they
 * show (writing those back moved y and z by up to 5e-4 when x was typed).
 */
export function withComponent(stored: Vec3, axis: 0 | 1 | 2, value: number): Vec3 {
  const v: Vec3 = [stored[0], stored[1], stored[2]];
  v[axis] = value;
  return v;
}
