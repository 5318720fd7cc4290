// Rewrites a text by replacing token spans, copying everything between them verbatim.

/**
 * Builds the text with span i (starts[i]..ends[i]) replaced by format(values[i]) wherever
 * values[i] differs from rest[i]; unchanged values keep their original spelling, so writing a
 * document back without changes gives the identical text. Spans must be increasing.
 */
export function patchNumbers(
  text: string,
  starts: ArrayLike<number>,
  ends: ArrayLike<number>,
  values: ArrayLike<number>,
  rest: ArrayLike<number>,
  format: (value: number, index: number) => string,
): string {
  const parts: string[] = [];
  let copied = 0;
  let patched = false;
  for (let i = 0; i < values.length; i++) {
    if (Object.is(values[i], rest[i])) continue;
    parts.push(text.slice(copied, starts[i]), format(values[i], i));
    copied = ends[i];
    patched = true;
  }
  if (!patched) return text;
  parts.push(text.slice(copied));
  return parts.join('');
}

/** One set of numbers to patch: spans in increasing order, each formatted by `format`. */
export interface NumberSpans {
  readonly starts: ArrayLike<number>;
  readonly ends: ArrayLike<number>;
  readonly values: ArrayLike<number>;
  readonly rest: ArrayLike<number>;
  readonly format: (value: number, index: number) => string;
  /**
   * format's characters written straight into out[at..] (room for FLOAT64_TEXT_MAX bytes), returning the index
   * after them: patchNumberSpanBytes uses it where given, so no string is built per number.
   */
  readonly write?: (value: number, index: number, out: Uint8Array, at: number) => number;
}

/**
 * The set whose next changed value comes first in the text (-1 when none is left); `cursor[s]`
 * is moved past set s's unchanged values, which keep their original spelling.
 */
export function nextChangedSet(sets: readonly NumberSpans[], cursor: number[]): number {
  let pick = -1;
  for (let s = 0; s < sets.length; s++) {
    const set = sets[s];
    while (cursor[s] < set.values.length && Object.is(set.values[cursor[s]], set.rest[cursor[s]])) cursor[s]++;
    if (cursor[s] < set.values.length && (pick < 0 || set.starts[cursor[s]] < sets[pick].starts[cursor[pick]])) pick = s;
  }
  return pick;
}

/**
 * patchNumbers over several span sets whose spans interleave in the text (OBJ `v` and `vn`
 * lines, PLY x y z and nx ny nz tokens): patches are applied in text order across the sets.
 */
export function patchNumberSpans(text: string, sets: readonly NumberSpans[]): string {
  const cursor = sets.map(() => 0);
  const parts: string[] = [];
  let copied = 0;
  let patched = false;
  for (;;) {
    const pick = nextChangedSet(sets, cursor);
    if (pick < 0) break;
    const set = sets[pick], i = cursor[pick]++;
    parts.push(text.slice(copied, set.starts[i]), set.format(set.values[i], i));
    copied = set.ends[i];
    patched = true;
  }
  if (!patched) return text;
  parts.push(text.slice(copied));
  return parts.join('');
}
