/**
 * Where the modal transform's one-line header goes so it does not cover what is being transformed: its
 * usual place near the top of the canvas, unless one of `avoid` (canvas px: the moved selection, the
 * mouse) is in that band; then at the bottom, unless that band is taken too (then the top, as before).
 */
export function modalHeaderPlace(
  avoid: readonly (readonly [number, number])[], canvasHeight: number, headerHeight: number,
  top: number, bottom: number, margin = 10,
): 'top' | 'bottom' {
  const inBand = (from: number, to: number) => avoid.some(([, y]) => y >= from - margin && y <= to + margin);
  if (!inBand(top, top + headerHeight)) return 'top';
  const low = canvasHeight - bottom;
  return inBand(low - headerHeight, low) ? 'top' : 'bottom';
}
