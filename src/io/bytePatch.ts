// patchNumberSpans (textPatch.ts) over bytes instead of a string, for files too big for one
// JavaScript string (V8 caps strings near 512 MB): the result is built as one byte array.
import { FLOAT64_TEXT_MAX } from './float64Bytes.js';
import { nextChangedSet, type NumberSpans } from './textPatch.js';

/** Gaps between numbers shorter than this are copied byte by byte (a subarray per gap costs more). */
const SHORT_GAP = 64;

/** The longest text formatFloat64 / formatPlyScalar give ("-0.0000012345678901234567"), the room a `write` gets. */
const LONGEST_NUMBER = FLOAT64_TEXT_MAX;

/**
 * `bytes` with every changed value's span replaced by its formatted text (ASCII), every other
 * byte copied. Unchanged documents give `bytes` itself back.
 */
export function patchNumberSpanBytes(bytes: Uint8Array, allSets: readonly NumberSpans[]): Uint8Array {
  // empty sets (an OBJ without normals) would only be looked at again for every value
  const sets = allSets.filter((set) => set.values.length > 0);
  const cursor = sets.map(() => 0);
  // One output, no object per piece: a file with millions of changed numbers would otherwise hold
  // millions of subarray views at once. Sized for every number at its longest (pages never written
  // are never touched), so it rarely grows.
  let out: Uint8Array | null = null, at = 0, copied = 0;
  const reserve = (more: number): Uint8Array => {
    if (!out) out = firstOutput(bytes.length, sets, more);
    if (at + more > out.length) {
      const grown = new Uint8Array(Math.max(at + more, Math.ceil(out.length * 1.5)));
      grown.set(out.subarray(0, at));
      out = grown;
    }
    return out;
  };
  for (;;) {
    const pick = nextChangedSet(sets, cursor);
    if (pick < 0) break;
    const set = sets[pick], i = cursor[pick]++;
    const write = set.write;
    const text = write ? '' : set.format(set.values[i], i);
    const start = set.starts[i];
    const target = reserve(start - copied + (write ? LONGEST_NUMBER : text.length));
    if (start - copied < SHORT_GAP) {
      for (let b = copied; b < start; b++) target[at++] = bytes[b];
    } else {
      target.set(bytes.subarray(copied, start), at);
      at += start - copied;
    }
    if (write) at = write(set.values[i], i, target, at);
    else {
      for (let c = 0; c < text.length; c++) target[at + c] = text.charCodeAt(c);
      at += text.length;
    }
    copied = set.ends[i];
  }
  if (!out) return bytes;
  const target = reserve(bytes.length - copied);
  target.set(bytes.subarray(copied), at);
  at += bytes.length - copied;
  return target.subarray(0, at);
}

/** Room for every number at its longest; where the platform refuses that much, 1.25 times the input. */
function firstOutput(length: number, sets: readonly NumberSpans[], more: number): Uint8Array {
  const values = sets.reduce((sum, set) => sum + set.values.length, 0);
  try {
    return new Uint8Array(Math.max(1024, length + LONGEST_NUMBER * values + more));
  } catch (error) {
    if (!(error instanceof RangeError)) throw error;
    return new Uint8Array(Math.max(1024, Math.ceil(length * 1.25) + more));
  }
}
