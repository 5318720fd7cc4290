import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatFloat32, formatFloat64, parseDecimal } from '../../src/io/numberText.js';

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

  it('accepts only decimal syntax', () => {
    for (const bad of ['', ' 1', '0x10', '1,5', 'Infinity', '1e', '.', '+-1']) expect(parseDecimal(bad)).toBeNaN();
    for (const [text, value] of [['1.', 1], ['.5', 0.5], ['-2E3', -2000], ['+1e-2', 0.01]] as const) expect(parseDecimal(text)).toBe(value);
  });
});
