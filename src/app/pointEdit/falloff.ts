/**
 * Proportional editing (soft selection) weights, Blender's falloff shapes. Pure maths, no three.js.
 * A point at distance d from the nearest selected point (in the lattice's rest space) gets the weight
 * `falloffWeight(shape, d / radius)`: 1 at the selection, 0 at and beyond the radius.
 */
export const FALLOFF_SHAPES = ['smooth', 'sphere', 'root', 'sharp', 'linear', 'constant'] as const;
export type FalloffShape = (typeof FALLOFF_SHAPES)[number];

/** Weight for a normalised distance t = d / radius (Blender's `calculatePropRatio`, x = 1 - t). */
export function falloffWeight(shape: FalloffShape, t: number): number {
  if (!(t < 1)) return 0; // also NaN
  if (t <= 0) return 1;
  const x = 1 - t;
  switch (shape) {
    // 3x² − 2x³ can round past 1 just inside the selection (x = 1 − 3e-16): clamp, weights stay in [0, 1]
    case 'smooth': return Math.min(1, 3 * x * x - 2 * x * x * x);
    case 'sphere': return Math.min(1, Math.sqrt(2 * x - x * x));
    case 'root': return Math.sqrt(x);
    case 'sharp': return x * x;
    case 'linear': return x;
    case 'constant': return 1;
  }
}

/**
 * Writes into `out` (one weight per point) the proportional weights of every point: 1 for the selected
 * ones, the falloff of the distance to the nearest selected point otherwise. `rest` is flat xyz of all
 * points (rest space, so the weights do not change as the points move). Returns `out`.
 */
export function proportionalWeights(
  out: Float64Array, rest: ArrayLike<number>, selected: readonly number[], radius: number, shape: FalloffShape,
): Float64Array {
  const n = out.length;
  if (rest.length < 3 * n) throw new RangeError(`proportionalWeights: ${rest.length / 3} rest points for ${n} weights`);
  if (!(radius >= 0)) throw new RangeError(`proportionalWeights: radius ${radius} is not a non-negative number`);
  const r2 = radius * radius;
  for (let j = 0; j < n; j++) {
    const x = rest[3 * j]!, y = rest[3 * j + 1]!, z = rest[3 * j + 2]!;
    let best = Infinity;
    for (let s = 0; s < selected.length; s++) {
      const i = selected[s]!;
      const dx = rest[3 * i]! - x, dy = rest[3 * i + 1]! - y, dz = rest[3 * i + 2]! - z;
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best) best = d2;
    }
    out[j] = best === 0 ? 1 : best >= r2 ? 0 : falloffWeight(shape, Math.sqrt(best) / radius);
  }
  for (const i of selected) out[i] = 1;
  return out;
}
