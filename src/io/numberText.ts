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

/**
 * Shortest text whose float32 rounding is the float32 rounding of x: the first of x's roundings to
 * 1, 2, ... 8 significant digits (toPrecision) that rounds back, else its 9-digit rounding. Those
 * roundings are computed in float64 where that is exact (see float32Decimal); elsewhere as text.
 */
export function formatFloat32(x: number): string {
  const f = Math.fround(x);
  if (!Number.isFinite(f) || f === 0) return formatFloat64(f);
  const value = float32Decimal(Math.abs(f));
  if (value === undefined) return formatFloat32ByText(f);
  return formatFloat64(f < 0 ? -value : value);
}

/** formatFloat32 by its definition: every toPrecision parsed back. */
export function formatFloat32ByText(x: number): string {
  const f = Math.fround(x);
  if (!Number.isFinite(f) || f === 0) return formatFloat64(f);
  for (let digits = 1; digits < 9; digits++) {
    const candidate = Number(f.toPrecision(digits));
    if (Math.fround(candidate) === f) return formatFloat64(candidate);
  }
  return formatFloat64(Number(f.toPrecision(9)));
}

/** 10^0..10^22: exact doubles. */
const POWERS_OF_TEN: readonly number[] = Array.from({ length: 23 }, (_, k) => Number(`1e${k}`));

/** 2^k for k = −60..60 (index k + 60): exact doubles (2 ** k is a slow call where k varies). */
const POWERS_OF_TWO: readonly number[] = Array.from({ length: 121 }, (_, i) => 2 ** (i - 60));

/** 2^-50: above the few float64 roundings (2^-53 each, relative) in float32Decimal. */
const SLACK = 2 ** -50;

/** Adding and subtracting 1.5·2^52 rounds a double below 2^51 to an integer (ties to even). */
const ROUND = 1.5 * 2 ** 52;

/**
 * The double formatFloat32ByText's answer parses to, for a float32 magnitude a in 1e-14..1e15, or
 * undefined where this float64 arithmetic cannot be sure of it. Number(a.toPrecision(d)) is the
 * integer n nearest a·10^k (k = d − 1 − a's decimal exponent; ties up), scaled back: n / 10^k is one
 * correctly rounded division of exact doubles, as the parse of the text is. a·10^k itself is rounded
 * once, so n is certain unless its fraction is within that rounding of one half. A digit count whose
 * nearest decimal is farther from a than half a float32 step cannot round back and is skipped.
 */
function float32Decimal(a: number): number | undefined {
  const e10 = decimalExponent(a);
  if (e10 === undefined) return undefined;
  const halfStep = POWERS_OF_TWO[binaryExponent(a) - 24 + 60]; // half of float32's spacing above a (a normal float32)
  for (let digits = 1; digits <= 9; digits++) {
    const k = digits - 1 - e10, p = POWERS_OF_TEN[Math.abs(k)];
    const scaled = k >= 0 ? a * p : a / p, bound = k >= 0 ? halfStep * p : halfStep / p;
    // ties to even, not up as toPrecision: the same n wherever it is certain (near-ties are refused below)
    const n = (scaled + ROUND) - ROUND, off = Math.abs(scaled - n), slack = (scaled + bound) * SLACK;
    if (digits < 9 && off > bound + slack) continue; // farther than half a step: cannot round back
    if (Math.abs(off - 0.5) <= slack) return undefined; // a near-tie: which way toPrecision goes is not certain here
    const candidate = k >= 0 ? n / p : n * p;
    if (digits === 9 || Math.fround(candidate) === a) return candidate;
  }
  return undefined; // not reached: digits 9 returns
}

/**
 * The decimal exponent e of a (a = m·10^e, 1 ≤ m < 10), or undefined outside 1e-14..1e15 (the
 * powers of ten float32Decimal uses must be exact: 10^0..10^22) or with m within about 1e-9 of 1 or 10.
 */
function decimalExponent(a: number): number | undefined {
  if (!(a >= 1e-14 && a < 1e15)) return undefined;
  let e = Math.floor(Math.log10(a));
  let m = e >= 0 ? a / POWERS_OF_TEN[e] : a * POWERS_OF_TEN[-e];
  if (m < 1 || m >= 10) {
    e += m < 1 ? -1 : 1;
    m = e >= 0 ? a / POWERS_OF_TEN[e] : a * POWERS_OF_TEN[-e];
  }
  return m >= 1 + 1e-9 && m <= 10 - 1e-8 ? e : undefined;
}

/** floor(log2(a)), exactly, for a in 2^-59..2^59 (powers of two are exact). */
function binaryExponent(a: number): number {
  const e = Math.floor(Math.log2(a));
  return POWERS_OF_TWO[e + 60] > a ? e - 1 : POWERS_OF_TWO[e + 61] <= a ? e + 1 : e;
}
