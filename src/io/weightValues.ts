// Per-vertex weights as files store them: checked (one finite number in [0, 1] per vertex) and
// quantised into the integer types that hold them normalised (unsigned: 0 -> 0, 1 -> the type's
// largest value, as glTF's normalised UNSIGNED_BYTE / UNSIGNED_SHORT).
import { MeshFormatError } from './formatError.js';

/** The largest value of each unsigned integer type: what weight 1 is stored as. */
export const UNSIGNED_MAX: Readonly<Record<string, number>> = { uint8: 255, uint16: 65535, uint32: 4294967295 };

/** Throws naming the first weight that is not a number in [0, 1], or a count that is not `count`. */
export function checkWeights(weights: ArrayLike<number>, count: number): void {
  if (weights.length !== count) throw new MeshFormatError(`${weights.length} weights for the mesh's ${count} vertices (one per vertex is needed)`);
  for (let v = 0; v < count; v++) {
    const w = weights[v];
    if (!(w >= 0 && w <= 1)) throw new MeshFormatError(`weight of vertex ${v + 1} is ${w}, expected a number in [0, 1]`);
  }
}

/** `w` as an unsigned integer type of largest value `max` stores it (the nearest step). */
export function quantiseWeight(w: number, max: number): number {
  return Math.round(w * max);
}
