import { FfdError } from './errors.js';
import { dualRows, type Frame } from './frame.js';

/**
 * Local coordinates (s,t,u) of world points in a lattice frame, written into `out` (3 per point, float64):
 * s = row0·(X − X0) with the dual rows of the frame, in exactly the operation order FfdBinding uses at
 * bind time, so a consumer that needs the binding's coordinates without the binding (the GPU backend's
 * per-vertex attribute) gets the same bits. `out.length / 3` points are converted, starting at point
 * `firstPoint` of `positions` (xyz interleaved), so big meshes can go through a small scratch buffer.
 */
export function localCoordinates(out: Float64Array, frame: Frame, positions: ArrayLike<number>, firstPoint = 0): Float64Array {
  if (out.length % 3 !== 0) throw new FfdError(`out: length ${out.length} is not a multiple of 3`);
  const count = out.length / 3;
  if (!Number.isInteger(firstPoint) || firstPoint < 0 || 3 * (firstPoint + count) > positions.length) {
    throw new FfdError(`firstPoint: points ${firstPoint}..${firstPoint + count - 1} are not all in positions (${Math.floor(positions.length / 3)} points)`);
  }
  const m = dualRows(frame);
  const o0 = frame.origin[0], o1 = frame.origin[1], o2 = frame.origin[2];
  for (let p = 0; p < count; p++) {
    const q = 3 * (firstPoint + p);
    // Number(): positions may be a Float32Array; the binding widens the same way (Float64Array.from)
    const x = Number(positions[q]) - o0, y = Number(positions[q + 1]) - o1, z = Number(positions[q + 2]) - o2;
    out[3 * p] = m[0] * x + m[1] * y + m[2] * z;
    out[3 * p + 1] = m[3] * x + m[4] * y + m[5] * z;
    out[3 * p + 2] = m[6] * x + m[7] * y + m[8] * z;
  }
  return out;
}
