// Strict decimal parsing and round-trip formatting of coordinates.

// Number() alone would also accept '', '0x1f', '1_0'-free forms like ' 12 ', 'Infinity'.
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const NON_FINITE_WORD = /^[+-]?(?:nan|inf|infinity)(?:\(.*\))?$/i;

/** The value of a decimal token, NaN when it is not decimal syntax (overflow gives ±Infinity). */
export function parseDecimal(token: string): number {
  return DECIMAL.test(token) ? Number(token) : NaN;
}

/** True for spellings of NaN / infinity that C printf and friends write ('nan', '-inf', 'NaN'...). */
export function isNonFiniteWord(token: string): boolean {
  return NON_FINITE_WORD.test(token);
}

/**
 * Describes why `token` is not a usable coordinate, or returns null when `value` (its parse) is fine.
 * Phrased to follow "... has a": `non-numeric coordinate "abc"`.
 */
export function coordinateProblem(token: string, value: number): string | null {
  if (Number.isFinite(value)) return null;
  if (Number.isNaN(value) && !isNonFiniteWord(token)) return `non-numeric coordinate "${token}"`;
  return `non-finite coordinate "${token}"`;
}

/** Shortest text that parses back to exactly this double (String() does that, except for -0). */
export function formatFloat64(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

/** Shortest text whose float32 rounding is the float32 rounding of x. */
export function formatFloat32(x: number): string {
  const f = Math.fround(x);
  if (!Number.isFinite(f) || f === 0) return formatFloat64(f);
  for (let digits = 1; digits < 9; digits++) {
    const candidate = Number(f.toPrecision(digits));
    if (Math.fround(candidate) === f) return formatFloat64(candidate);
  }
  return formatFloat64(Number(f.toPrecision(9)));
}
