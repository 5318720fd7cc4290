// formatFloat64 (String(x), shortest round-trip) written straight into a byte array, without a
// string per number: String() costs a few hundred ns for the 16–17 digit values a deformation
// gives, and the string is then copied byte by byte. For |x| in 1e-6..1e15 (not a power of two)
// the digits come from exact integer arithmetic on x = m·2^-q: for d = 16, 15 and 17 significant
// digits, n = round(m·5^k / 2^s) with k = d − 1 − e10 and s = q − k, computed in 24-bit limbs (every
// partial sum below 2^53, so exact), and n·10^-k parses back to x exactly when the rest
// r = m·5^k − n·2^s has 2|r| < 5^k (≤ where m is even: the parse rounds ties to even). The
// correctly rounded d-digit decimal is the one nearest x, so the shortest d that round-trips gives
// ECMAScript's digits (shortest, then nearest). Ties, powers of two and other ranges use String().

/** 2^k for k = −80..80 (index k + 80): exact doubles. */
const POWERS_OF_TWO: readonly number[] = Array.from({ length: 161 }, (_, i) => 2 ** (i - 80));

/** 10^0..10^9. */
const POWERS_OF_TEN: readonly number[] = Array.from({ length: 10 }, (_, k) => 10 ** k);

const BLOCK = 1e8;
const ZERO = 0x30, DOT = 0x2e, MINUS = 0x2d;

/** The longest text formatFloat64 gives ("-0.0000012345678901234567"; "-2.2250738585072014e-308" is 24). */
export const FLOAT64_TEXT_MAX = 25;

/**
 * Writes formatFloat64(x)'s characters (ASCII) into a byte array. One per output being built: it
 * holds the scratch of the digit search, so writing allocates nothing.
 */
export class Float64Writer {
  /** n of the last roundTrips: n[0]·10^8 + n[1]. */
  private readonly n = new Float64Array(2);

  /** Writes formatFloat64(x) into out[at..] (room for FLOAT64_TEXT_MAX bytes) and returns the index after it. */
  write(x: number, out: Uint8Array, at: number): number {
    const a = Math.abs(x);
    if (a >= 1e-6 && a < 1e15) {
      const end = this.writeDigits(a, x < 0, out, at);
      if (end >= 0) return end;
    }
    const text = Object.is(x, -0) ? '-0' : String(x);
    for (let c = 0; c < text.length; c++) out[at + c] = text.charCodeAt(c);
    return at + text.length;
  }

  /** The exact path for a in 1e-6..1e15; -1 where it cannot be sure (the caller uses String()). */
  private writeDigits(a: number, negative: boolean, out: Uint8Array, at: number): number {
    const log = Math.log10(a);
    const e2 = binaryExponent(a, Math.floor(log * LOG2_10)), q = 52 - e2; // a = m·2^-q, m in [2^52, 2^53)
    if (a === POWERS_OF_TWO[e2 + 80]) return -1; // a power of two: the interval below a is half as wide
    const n = this.n;
    let e10 = Math.floor(log);
    // log10 may be one off near powers of ten: the digit count of n settles it
    for (let tries = 0; tries < 2; tries++) {
      const d16 = roundTrips(a, q, 16, e10, n);
      if (d16 === TOO_FEW) { e10--; continue; }
      if (d16 === TOO_MANY) { e10++; continue; }
      if (d16 === NO) {
        // no 16-digit decimal round-trips (so none shorter): the nearest 17-digit one does
        return roundTrips(a, q, 17, e10, n) === YES ? place(n[0], n[1], 17, e10, negative, out, at) : -1;
      }
      if (d16 !== YES) return -1;
      // Shorter ones may round-trip too. Where d digits do not, no fewer do (the nearest d-digit
      // decimal is at least as near as any shorter one, padded), so stop at the first that fails.
      let d = 16, high = n[0], low = n[1];
      for (; d > MIN_DIGITS; d--) {
        const shorter = roundTrips(a, q, d - 1, e10, n);
        if (shorter === NO) break;
        if (shorter !== YES) return -1;
        high = n[0];
        low = n[1];
      }
      if (d === MIN_DIGITS) return -1; // short decimals: String() (they are seldom a deformation's)
      return place(high, low, d, e10, negative, out, at);
    }
    return -1;
  }
}

/** The fewest digits roundTrips handles (n has at least one digit above its low 10^8 block). */
const MIN_DIGITS = 9;

const YES = 0, NO = 1, UNSURE = 2, TOO_FEW = 3, TOO_MANY = 4;

/** Dekker's split: 2^27 + 1. */
const SPLITTER = 2 ** 27 + 1;

/** 10^0..10^22 (exact doubles) and their Dekker splits (high + low parts of 26 bits each). */
const TENS: readonly number[] = Array.from({ length: 23 }, (_, k) => 10 ** k);
const TENS_HIGH: readonly number[] = TENS.map((p) => { const t = SPLITTER * p; return t - (t - p); });
const TENS_LOW: readonly number[] = TENS.map((p, k) => p - TENS_HIGH[k]);

/** How close (relative) |r| may come to the half ulp before the answer is left to String(). */
const MARGIN = 2 ** -48;

/**
 * n = round(a·10^k) for the d-digit rounding of a = m·2^-q (k = d − 1 − e10), into `n` as two
 * base-10^8 blocks, and whether n·10^-k parses back to a. a·10^k is hi + lo exactly (Dekker's
 * product of two exact doubles); r = a·10^k − n is then known to within 2^-52 of itself, and a
 * parses back iff |r| < 10^k·2^-(q+1) (half an ulp, scaled). Answers within MARGIN of that bound or
 * of a tie are UNSURE; TOO_FEW / TOO_MANY when n has fewer or more than d digits (e10 was off).
 */
function roundTrips(a: number, q: number, d: number, e10: number, n: Float64Array): number {
  const k = d - 1 - e10;
  if (k < 0 || k > 22) return UNSURE;
  const p = TENS[k], ph = TENS_HIGH[k], pl = TENS_LOW[k];
  const t = SPLITTER * a, ah = t - (t - a), al = a - ah;
  const hi = a * p;
  const lo = ((ah * ph - hi) + ah * pl + al * ph) + al * pl;
  const base = Math.floor(hi), g = hi - base; // g exact: hi's fraction
  const c = Math.round(g + lo);
  const r = (g - c) + lo; // g − c exact (c is a small integer)
  const ar = Math.abs(r);
  if (Math.abs(ar - 0.5) <= MARGIN) return UNSURE; // near a tie between two d-digit decimals
  // n = base + c in base-10^8 blocks (high·10^8 is exact; so is base − high·10^8)
  let high = Math.floor(base / BLOCK), low = base - high * BLOCK + c;
  while (low < 0) { low += BLOCK; high--; }
  while (low >= BLOCK) { low -= BLOCK; high++; }
  // d digits: 10^(d−9) ≤ high < 10^(d−8)
  if (high < POWERS_OF_TEN[d - 9]) return TOO_FEW;
  if (high >= POWERS_OF_TEN[d - 8]) return TOO_MANY;
  n[0] = high;
  n[1] = low;
  const halfUlp = p * POWERS_OF_TWO[80 - q - 1];
  if (Math.abs(ar - halfUlp) <= MARGIN * halfUlp) return UNSURE;
  return ar < halfUlp ? YES : NO;
}

/** log2(10). */
const LOG2_10 = Math.log2(10);

/** floor(log2(a)), exactly, for a in 2^-79..2^79, from a guess e that is at most one off. */
function binaryExponent(a: number, e: number): number {
  return POWERS_OF_TWO[e + 80] > a ? e - 1 : POWERS_OF_TWO[e + 81] <= a ? e + 1 : e;
}

/** "00".."99": the two digits of each pair. */
const PAIRS = Uint8Array.from({ length: 200 }, (_, i) => ZERO + (i % 2 === 0 ? Math.floor(i / 20) : (i >> 1) % 10));

/** The 8 digits of v (an integer below 10^8, zero-padded) at out[i..i+8), in int32 arithmetic. */
function writeBlock(v: number, out: Uint8Array, i: number): void {
  const x = v | 0;
  const upper = (x / 10000) | 0, lower = x - upper * 10000;
  const u1 = (upper / 100) | 0, u2 = upper - u1 * 100, l1 = (lower / 100) | 0, l2 = lower - l1 * 100;
  out[i] = PAIRS[2 * u1]; out[i + 1] = PAIRS[2 * u1 + 1];
  out[i + 2] = PAIRS[2 * u2]; out[i + 3] = PAIRS[2 * u2 + 1];
  out[i + 4] = PAIRS[2 * l1]; out[i + 5] = PAIRS[2 * l1 + 1];
  out[i + 6] = PAIRS[2 * l2]; out[i + 7] = PAIRS[2 * l2 + 1];
}

/**
 * Writes n·10^(e10 + 1 − d) (n = high·10^8 + low, d digits) as Number::toString does for a value
 * from 1e-6 to 1e21 (ECMA-262: no exponent): trailing zeros dropped, "0.000ddd" below 1.
 */
function place(high: number, low: number, d: number, e10: number, negative: boolean, out: Uint8Array, at: number): number {
  const point = e10 + 1; // value = 0.digits × 10^point
  let i = at;
  if (negative) out[i++] = MINUS;
  if (point <= 0) {
    out[i++] = ZERO;
    out[i++] = DOT;
    for (let z = 0; z < -point; z++) out[i++] = ZERO;
  }
  // the d digits at out[i..i+d): high's d − 8, then low's 8
  const highDigits = d - 8;
  if (highDigits >= 8) {
    const h = high | 0, top = highDigits === 9 ? (h / 100000000) | 0 : 0;
    if (highDigits === 9) out[i] = ZERO + top;
    writeBlock(h - top * 100000000, out, i + highDigits - 8);
  } else {
    for (let j = highDigits - 1, h = high | 0; j >= 0; j--) {
      const rest = (h / 10) | 0;
      out[i + j] = ZERO + (h - rest * 10);
      h = rest;
    }
  }
  writeBlock(low, out, i + highDigits);
  let kept = d;
  while (out[i + kept - 1] === ZERO) kept--; // n ≥ 10^(d−1): its first digit is not 0
  if (point > 0 && point < kept) {
    for (let j = kept - 1; j >= point; j--) out[i + j + 1] = out[i + j];
    out[i + point] = DOT;
    return i + kept + 1;
  }
  let end = i + kept;
  for (let z = kept; z < point; z++) out[end++] = ZERO;
  return end;
}
