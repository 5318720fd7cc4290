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
  const parts = float32Decimal(Math.abs(f));
  return parts >= 0 ? decimalText(decimalDigits(parts), decimalScale(parts), f < 0) : formatFloat32ByText(f);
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

/** float32Decimal's answer packs n and k into one number (no object per value): n·64 + (k + 32). */
const SCALE_SLOTS = 64, SCALE_OFFSET = 32;

/** n of a float32Decimal answer (a whole number of at most 9 digits). */
export function decimalDigits(parts: number): number {
  return Math.floor(parts / SCALE_SLOTS);
}

/** k of a float32Decimal answer: the value is n·10^-k. */
export function decimalScale(parts: number): number {
  return parts - decimalDigits(parts) * SCALE_SLOTS - SCALE_OFFSET;
}

/**
 * formatFloat32ByText's answer for a float32 magnitude a in 1e-14..1e15 as n·10^-k, packed (see
 * decimalDigits, decimalScale), or -1 where this float64 arithmetic cannot be sure of it. Number(a.toPrecision(d)) is the
 * integer n nearest a·10^k (k = d − 1 − a's decimal exponent; ties up), scaled back: n / 10^k is one
 * correctly rounded division of exact doubles, as the parse of the text is. a·10^k itself is rounded
 * once, so n is certain unless its fraction is within that rounding of one half. A digit count whose
 * nearest decimal is farther from a than half a float32 step cannot round back and is skipped.
 */
export function float32Decimal(a: number): number {
  const e10 = decimalExponent(a);
  if (e10 === undefined) return -1;
  const halfStep = POWERS_OF_TWO[binaryExponent(a) - 24 + 60]; // half of float32's spacing above a (a normal float32)
  for (let digits = 1; digits <= 9; digits++) {
    const k = digits - 1 - e10, p = POWERS_OF_TEN[Math.abs(k)];
    const scaled = k >= 0 ? a * p : a / p, bound = k >= 0 ? halfStep * p : halfStep / p;
    // ties to even, not up as toPrecision: the same n wherever it is certain (near-ties are refused below)
    const n = (scaled + ROUND) - ROUND, off = Math.abs(scaled - n), slack = (scaled + bound) * SLACK;
    if (digits < 9 && off > bound + slack) continue; // farther than half a step: cannot round back
    if (Math.abs(off - 0.5) <= slack) return -1; // a near-tie: which way toPrecision goes is not certain here
    const candidate = k >= 0 ? n / p : n * p;
    if (digits === 9 || Math.fround(candidate) === a) return n * SCALE_SLOTS + k + SCALE_OFFSET;
  }
  return -1; // not reached: digits 9 returns
}

/**
 * String(n·10^-k) (negated) for a whole n ≥ 1 of at most 15 digits, written from n's digits: the
 * double nearest n·10^-k has no shorter decimal that parses to it (two decimals of ≤ 15 digits are
 * further apart than a double's spacing), so its shortest text is those digits, placed as
 * Number::toString places them (ECMA-262: plain from 1e-6 to 1e21, exponent form outside).
 */
export function decimalText(n: number, k: number, negative: boolean): string {
  let digits = String(n);
  const point = digits.length - k; // value = 0.digits × 10^point
  let end = digits.length;
  while (digits.charCodeAt(end - 1) === 0x30) end--;
  digits = digits.slice(0, end);
  const sign = negative ? '-' : '';
  if (digits.length <= point && point <= 21) return sign + digits + '0'.repeat(point - digits.length);
  if (point > 0 && point <= 21) return `${sign}${digits.slice(0, point)}.${digits.slice(point)}`;
  if (point > -6 && point <= 0) return `${sign}0.${'0'.repeat(-point)}${digits}`;
  const e = point - 1, exponent = e < 0 ? `e-${-e}` : `e+${e}`;
  return digits.length === 1 ? sign + digits + exponent : `${sign}${digits[0]}.${digits.slice(1)}${exponent}`;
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
