// Numbers read straight from a file's bytes, with no string per token: parseDecimal and Number()
// of the text, bit for bit. A decimal of at most 15 significant digits whose power of ten is at
// most 22 in size is one correctly rounded float64 operation on two exact doubles (the mantissa,
// below 2^53, and 10^p), which is what parsing the text gives; anything else is parsed as text.
import { bytesToLatin1 } from './latin1.js';
import { parseDecimal } from './numberText.js';

const ZERO = 0x30, NINE = 0x39, DOT = 0x2e, PLUS = 0x2b, MINUS = 0x2d, E = 0x65, E_UPPER = 0x45;

/** 10^0..10^22: exact doubles. */
const POWERS_OF_TEN: readonly number[] = Array.from({ length: 23 }, (_, k) => Number(`1e${k}`));

/** Significant digits a double holds exactly as an integer (10^15 < 2^53). */
const MAX_DIGITS = 15;

/** parseDecimal(text of bytes[start..end)): NaN unless decimal syntax, ±Infinity on overflow. */
export function parseDecimalBytes(bytes: Uint8Array, start: number, end: number): number {
  let i = start, negative = false;
  if (i < end && (bytes[i] === PLUS || bytes[i] === MINUS)) negative = bytes[i++] === MINUS;
  let mantissa = 0, digits = 0, point = 0, seen = false, c = 0;
  // integer part, then fraction; leading zeros are not significant digits
  for (; i < end && (c = bytes[i]) >= ZERO && c <= NINE; i++) {
    seen = true;
    if (mantissa !== 0 || c !== ZERO) { mantissa = mantissa * 10 + (c - ZERO); digits++; }
  }
  if (i < end && bytes[i] === DOT) {
    for (i++; i < end && (c = bytes[i]) >= ZERO && c <= NINE; i++) {
      seen = true;
      point++;
      if (mantissa !== 0 || c !== ZERO) { mantissa = mantissa * 10 + (c - ZERO); digits++; }
    }
  }
  let exponent = 0;
  if (seen && i < end && (bytes[i] === E || bytes[i] === E_UPPER)) {
    i++;
    let exponentNegative = false, exponentDigits = 0;
    if (i < end && (bytes[i] === PLUS || bytes[i] === MINUS)) exponentNegative = bytes[i++] === MINUS;
    for (; i < end && (c = bytes[i]) >= ZERO && c <= NINE && exponentDigits < 6; i++, exponentDigits++) exponent = exponent * 10 + (c - ZERO);
    if (exponentDigits === 0 || exponentDigits === 6) return asText(bytes, start, end);
    if (exponentNegative) exponent = -exponent;
  }
  if (!seen || i !== end || digits > MAX_DIGITS) return asText(bytes, start, end);
  if (mantissa === 0) return negative ? -0 : 0;
  const p = exponent - point;
  if (p < -22 || p > 22) return asText(bytes, start, end);
  const value = p >= 0 ? mantissa * POWERS_OF_TEN[p] : mantissa / POWERS_OF_TEN[-p];
  return negative ? -value : value;
}

function asText(bytes: Uint8Array, start: number, end: number): number {
  return parseDecimal(bytesToLatin1(bytes.subarray(start, end)));
}

/** Number(text of bytes[start..end)) for a list count; plain digits without a string. */
export function parseCountBytes(bytes: Uint8Array, start: number, end: number): number {
  let value = 0;
  if (end - start > MAX_DIGITS) return Number(bytesToLatin1(bytes.subarray(start, end)));
  for (let i = start; i < end; i++) {
    const c = bytes[i];
    if (c < ZERO || c > NINE) return Number(bytesToLatin1(bytes.subarray(start, end)));
    value = value * 10 + (c - ZERO);
  }
  return end > start ? value : Number('');
}
