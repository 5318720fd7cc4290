import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FLOAT64_TEXT_MAX, Float64Writer } from '../../src/io/float64Bytes.js';
import { formatFloat64, parseDecimal } from '../../src/io/numberText.js';

/** The bytes the writer gives for x, as text; also checks it writes only its own bytes. */
function written(writer: Float64Writer, x: number): string {
  const out = new Uint8Array(3 + FLOAT64_TEXT_MAX + 3).fill(0x7e);
  const end = writer.write(x, out, 3);
  expect(end - 3).toBeLessThanOrEqual(FLOAT64_TEXT_MAX);
  expect([...out.subarray(0, 3), ...out.subarray(end)].every((b) => b === 0x7e)).toBe(true);
  return String.fromCharCode(...out.subarray(3, end));
}

/** The double next to x towards +∞ (step 1) or −∞ (step −1), for x > 0. */
function nextDouble(x: number, step: number): number {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  view.setBigUint64(0, view.getBigUint64(0) + BigInt(step));
  return view.getFloat64(0);
}

describe('Float64Writer', () => {
  const writer = new Float64Writer();
  const same = (x: number): void => {
    const text = written(writer, x);
    expect(text).toBe(formatFloat64(x));
    if (Number.isFinite(x)) expect(Object.is(parseDecimal(text), x)).toBe(true);
  };

  it('writes the bytes of formatFloat64 (String(x)) for any double', () => {
    fc.assert(fc.property(fc.double({ noNaN: true }), same), { numRuns: 8000 });
    // the exact path's range, where a deformation's coordinates fall: 16- and 17-digit values
    fc.assert(fc.property(fc.double({ min: -1e15, max: 1e15, noNaN: true }), same), { numRuns: 10000 });
    fc.assert(fc.property(fc.double({ min: 1e-6, max: 10, noNaN: true }), same), { numRuns: 10000 });
    for (const x of [NaN, Infinity, -Infinity, 0, -0, 1, -1, 0.1, 0.5, 1e-6, 1e15, 0.30000000000000004, 5e-324, Number.MAX_VALUE, -1.2345678901234567e-6]) same(x);
  });

  it('agrees near powers of ten and of two, at short decimals and at exact binary fractions', () => {
    const edges = fc.tuple(fc.integer({ min: -7, max: 16 }), fc.integer({ min: -40, max: 40 }), fc.boolean(), fc.boolean()).map(([e, ulps, two, negative]) => {
      let x = two ? 2 ** (Math.round(e * 3.32)) : 10 ** e;
      for (let i = 0; i < Math.abs(ulps); i++) x = nextDouble(x, Math.sign(ulps));
      return negative ? -x : x;
    });
    fc.assert(fc.property(edges, same), { numRuns: 8000 });
    // decimals of every length from 1 to 17 digits, and their neighbours
    fc.assert(fc.property(fc.bigInt({ min: 1n, max: 10n ** 17n }), fc.integer({ min: -22, max: 0 }), fc.integer({ min: -2, max: 2 }), (m, e, ulps) => {
      let x = Number(`${m}e${e}`);
      for (let i = 0; i < Math.abs(ulps); i++) x = nextDouble(x, Math.sign(ulps));
      same(x);
    }), { numRuns: 8000 });
    // halves and other dyadic values (exact ties of a decimal rounding)
    fc.assert(fc.property(fc.integer({ min: -(2 ** 30), max: 2 ** 30 }), fc.integer({ min: 0, max: 60 }), (m, shift) => { same(m / 2 ** shift); }), { numRuns: 8000 });
  });

  it('writes a deformation-like sequence into one buffer back to back', () => {
    const values = Array.from({ length: 5000 }, (_, i) => Math.sin(i) * 1.2345 + (i % 7) * 1e-9);
    const out = new Uint8Array(values.length * (FLOAT64_TEXT_MAX + 1));
    let at = 0;
    for (const x of values) { at = writer.write(x, out, at); out[at++] = 0x20; }
    expect(String.fromCharCode(...out.subarray(0, at))).toBe(values.map((x) => `${formatFloat64(x)} `).join(''));
  });
});
