import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatFloat32, formatFloat32ByText, formatFloat64, parseDecimal } from '../../src/io/numberText.js';

describe('number text', () => {
  it('float64 formatting parses back to the same double', () => {
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
      expect(Object.is(parseDecimal(formatFloat64(x)), x)).toBe(true);
    }));
  });

  it('float32 formatting is the shortest text that rounds to the same float32', () => {
    fc.assert(fc.property(fc.float({ noNaN: true, noDefaultInfinity: true }), (x) => {
      const text = formatFloat32(x);
      expect(Object.is(Math.fround(parseDecimal(text)), Math.fround(x))).toBe(true);
      const significant = text.replace(/^-|e.*$|\./g, '').replace(/^0+|0+$/g, '');
      expect(significant.length).toBeLessThanOrEqual(9);
    }));
    expect(formatFloat32(0.1)).toBe('0.1');
    expect(formatFloat32(Math.fround(0.1))).toBe('0.1');
  });

  it('float32 formatting in float64 arithmetic gives the text of its toPrecision definition', () => {
    const same = (x: number): void => { expect(formatFloat32(x)).toBe(formatFloat32ByText(x)); };
    fc.assert(fc.property(fc.float({ noNaN: true }), same), { numRuns: 20000 });
    fc.assert(fc.property(fc.double({ noNaN: true, min: -1e6, max: 1e6 }), same), { numRuns: 20000 });
    // near powers of ten and of two (where the decimal and binary exponents change), short
    // decimals and binary fractions (exact ties of a rounding), the ends of the fast range
    const edges = fc.tuple(fc.integer({ min: -46, max: 39 }), fc.integer({ min: -64, max: 64 }), fc.boolean()).map(([e, ulps, two]) => {
      const base = Math.fround(two ? 2 ** e : 10 ** e);
      let f = base;
      const step = Math.sign(ulps);
      for (let i = 0; i < Math.abs(ulps); i++) f = nextFloat32(f, step);
      return f;
    });
    fc.assert(fc.property(edges, same), { numRuns: 20000 });
    fc.assert(fc.property(fc.integer({ min: -(2 ** 24), max: 2 ** 24 }), fc.integer({ min: 0, max: 40 }), (m, shift) => { same(m / 2 ** shift); }), { numRuns: 20000 });
    fc.assert(fc.property(fc.integer({ min: -999999999, max: 999999999 }), fc.integer({ min: -20, max: 20 }), (m, e) => { same(Number(`${m}e${e}`)); }), { numRuns: 20000 });
    for (const x of [1e-14, 1e15, 9.999999e14, 1.0000001e-14, 3.4028235e38, 1.4e-45, 1.17549435e-38, 0.5, 0.25, 0.125, 2.5, 1e-7, 123456.5]) same(x);
  });

  it('accepts only decimal syntax', () => {
    for (const bad of ['', ' 1', '0x10', '1,5', 'Infinity', '1e', '.', '+-1']) expect(parseDecimal(bad)).toBeNaN();
    for (const [text, value] of [['1.', 1], ['.5', 0.5], ['-2E3', -2000], ['+1e-2', 0.01]] as const) expect(parseDecimal(text)).toBe(value);
  });
});

/** The float32 next to f (f finite and nonzero, or 0), toward +∞ (step 1) or −∞ (−1). */
function nextFloat32(f: number, step: number): number {
  const bits = new Float32Array([f]);
  const u = new Uint32Array(bits.buffer);
  if (f === 0) { u[0] = step > 0 ? 1 : 0x80000001; return bits[0]; }
  u[0] += (f > 0) === (step > 0) ? 1 : -1;
  return bits[0];
}
