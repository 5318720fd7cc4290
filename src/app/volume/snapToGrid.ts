/** Rounds every coordinate to a grid of 2^-20 of the bounding box diagonal. */
export function snapToGrid(positions: Float32Array): Float32Array {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let a = 0; a < 3; a++) { const v = positions[i + a]!; if (v < lo[a]!) lo[a] = v; if (v > hi[a]!) hi[a] = v; }
  }
  const size = positions.length ? Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!) : 0;
  const out = new Float32Array(positions.length);
  if (!(size > 0)) { out.set(positions); return out; }
  const q = size * 2 ** -20;
  for (let i = 0; i < positions.length; i++) out[i] = Math.round(positions[i]! / q) * q;
  return out;
}
