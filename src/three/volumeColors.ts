/**
 * Volume-change colours from det J (ratio of deformed to rest volume at a point):
 * blue where the volume shrinks, white where it is unchanged, orange where it grows,
 * red where det J <= 0 (the lattice folded over itself: inverted volume).
 */
const SHRINK: readonly [number, number, number] = [0.15, 0.4, 1.0];
const GROW: readonly [number, number, number] = [1.0, 0.5, 0.05];
const FOLDED: readonly [number, number, number] = [0.9, 0.0, 0.0];

/** Writes the colour for one det J value into out[offset..offset+2]. `range` = log2 ratio mapped to full colour. */
export function volumeColor(detJ: number, out: Float32Array | number[], offset = 0, range = 1): void {
  if (!(detJ > 0)) {
    out[offset] = FOLDED[0];
    out[offset + 1] = FOLDED[1];
    out[offset + 2] = FOLDED[2];
    return;
  }
  let t = Math.log2(detJ) / range;
  if (t > 1) t = 1;
  else if (t < -1) t = -1;
  const c = t < 0 ? SHRINK : GROW;
  const a = Math.abs(t);
  out[offset] = 1 + (c[0] - 1) * a;
  out[offset + 1] = 1 + (c[1] - 1) * a;
  out[offset + 2] = 1 + (c[2] - 1) * a;
}

/** Fills a 3*n colour array from n det J values. */
export function volumeColors(detJ: ArrayLike<number>, out: Float32Array, range = 1): void {
  const n = detJ.length;
  for (let i = 0; i < n; i++) volumeColor(detJ[i]!, out, 3 * i, range);
}
