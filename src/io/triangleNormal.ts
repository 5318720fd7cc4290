/**
 * Unit normal of triangle (a, b, c) — corners 3*first.. of `positions` — written to out[o..o+2];
 * zero for a degenerate triangle. Counter-clockwise corners face the viewer (STL convention).
 */
export function triangleNormal(positions: ArrayLike<number>, first: number, out: Float64Array, o: number): void {
  const a = first * 3;
  const ux = positions[a + 3] - positions[a], uy = positions[a + 4] - positions[a + 1], uz = positions[a + 5] - positions[a + 2];
  const vx = positions[a + 6] - positions[a], vy = positions[a + 7] - positions[a + 1], vz = positions[a + 8] - positions[a + 2];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const length = Math.hypot(nx, ny, nz);
  const scale = length > 0 ? 1 / length : 0;
  // + 0 turns -0 into 0, so flat facets do not print "-0".
  out[o] = nx * scale + 0;
  out[o + 1] = ny * scale + 0;
  out[o + 2] = nz * scale + 0;
}
