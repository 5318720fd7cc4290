import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FLOAT64_TEXT_MAX } from '../../src/io/float64Bytes.js';
import { writeFloat32 } from '../../src/io/float32Bytes.js';
import { formatFloat32 } from '../../src/io/numberText.js';

describe('writeFloat32', () => {
  const same = (x: number): void => {
    const out = new Uint8Array(40).fill(0x7e);
    const end = writeFloat32(x, out, 5);
    expect(end - 5).toBeLessThanOrEqual(FLOAT64_TEXT_MAX);
    expect([...out.subarray(0, 5), ...out.subarray(end)].every((b) => b === 0x7e)).toBe(true);
    expect(String.fromCharCode(...out.subarray(5, end))).toBe(formatFloat32(x));
  };

  it('writes the bytes of formatFloat32 for any float32 and double', () => {
    fc.assert(fc.property(fc.float(), same), { numRuns: 10000 });
    fc.assert(fc.property(fc.double(), same), { numRuns: 10000 });
    fc.assert(fc.property(fc.double({ min: -10, max: 10, noNaN: true }), same), { numRuns: 10000 });
    // short decimals, large integers and the plain/exponent boundaries (1e-6, 1e21)
    fc.assert(fc.property(fc.integer({ min: -999999999, max: 999999999 }), fc.integer({ min: -30, max: 25 }), (m, e) => { same(Number(`${m}e${e}`)); }), { numRuns: 10000 });
    for (const x of [NaN, Infinity, -Infinity, 0, -0, 1, 0.1, 1e-6, 9.99999e-7, 1e21, 1e20, 3.4028235e38, 1.4e-45, -1.23456789e-6, 100, 120000]) same(x);
  });
});
