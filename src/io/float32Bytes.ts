// formatFloat32 written straight into a byte array (as Float64Writer does for formatFloat64): the
// digits n and scale k of float32Decimal, placed as Number::toString places them, with no string.
import { decimalDigits, decimalScale, decimalText, float32Decimal, formatFloat32 } from './numberText.js';

const ZERO = 0x30, DOT = 0x2e, MINUS = 0x2d;

/**
 * Writes formatFloat32(x) into out[at..] and returns the index after it: at most 22 bytes
 * (a negative 21-digit integer just below 1e21; "-3.4028235e+38" above), within the FLOAT64_TEXT_MAX (25)
 * a NumberSpans write is given room for.
 */
export function writeFloat32(x: number, out: Uint8Array, at: number): number {
  const f = Math.fround(x);
  const parts = Number.isFinite(f) && f !== 0 ? float32Decimal(Math.abs(f)) : -1;
  if (parts < 0) return writeText(formatFloat32(x), out, at);
  let n = decimalDigits(parts) | 0, k = decimalScale(parts);
  while (n % 10 === 0) { n = (n / 10) | 0; k--; } // n ≥ 1
  let digits = 1;
  for (let p = 10; p <= n; p *= 10) digits++;
  const point = digits - k; // value = 0.(digits of n) × 10^point
  // exponent notation outside 1e-6..1e21 (ECMA-262 Number::toString): as text
  if (point > 21 || point <= -6) return writeText(decimalText(n, k, f < 0), out, at);
  let i = at;
  if (f < 0) out[i++] = MINUS;
  if (point <= 0) {
    out[i++] = ZERO;
    out[i++] = DOT;
    for (let z = 0; z < -point; z++) out[i++] = ZERO;
  }
  const dot = point > 0 && point < digits ? 1 : 0;
  for (let j = digits - 1, v = n; j >= 0; j--) {
    const rest = (v / 10) | 0;
    out[i + j + (dot && j >= point ? 1 : 0)] = ZERO + (v - rest * 10);
    v = rest;
  }
  if (dot) out[i + point] = DOT;
  let end = i + digits + dot;
  for (let z = digits; z < point; z++) out[end++] = ZERO;
  return end;
}

function writeText(text: string, out: Uint8Array, at: number): number {
  for (let c = 0; c < text.length; c++) out[at + c] = text.charCodeAt(c);
  return at + text.length;
}
