// The byte scanner's numbers against the plain reference: parseDecimal (Number of the text) and Number().
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseCountBytes, parseDecimalBytes } from '../../src/io/decimalBytes.js';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { parseDecimal } from '../../src/io/numberText.js';

const digits = (min: number, max: number): fc.Arbitrary<string> => fc.string({ unit: fc.constantFrom(...'0123456789'), minLength: min, maxLength: max });

/** Decimal-looking text: sign, integer digits, point, fraction digits, exponent, each optional. */
const decimalText = fc.tuple(
  fc.constantFrom('', '+', '-'), digits(0, 20), fc.constantFrom('', '.'), digits(0, 20),
  fc.option(fc.tuple(fc.constantFrom('e', 'E'), fc.constantFrom('', '+', '-'), digits(0, 7)), { nil: undefined }),
).map(([sign, int, point, frac, exp]) => sign + int + point + frac + (exp ? exp.join('') : ''));

/** Text as exporters write it: shortest round trip, fixed decimals, exponents. */
const writtenText = fc.oneof(
  fc.double({ noNaN: true }).map(String),
  fc.tuple(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.integer({ min: 0, max: 12 })).map(([x, d]) => x.toFixed(d)),
  fc.tuple(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: 0, max: 20 })).map(([x, d]) => x.toExponential(d)),
  fc.float({ noNaN: true }).map((x) => Math.fround(x).toPrecision(9)),
);

/** Anything made of the characters numbers (and near misses) are made of. */
const junkText = fc.string({ unit: fc.constantFrom(...'0123456789+-.eExXnaif_,'), maxLength: 12 });

/** The scanner on `text` placed inside other bytes, as a token of a file. */
function scanned(text: string, scan: (bytes: Uint8Array, start: number, end: number) => number): number {
  const bytes = latin1ToBytes(`v 7${text === '' ? '' : ' '}${text} 9\n`);
  const start = text === '' ? 3 : 4;
  return scan(bytes, start, start + text.length);
}

describe('parseDecimalBytes', () => {
  it('equals parseDecimal of the token text, -0 and NaN included', () => {
    for (const arb of [decimalText, writtenText, junkText]) {
      fc.assert(fc.property(arb, (text) => {
        expect(Object.is(scanned(text, parseDecimalBytes), parseDecimal(text))).toBe(true);
      }), { numRuns: 20000 });
    }
  });

  it('takes the float64 path for the numbers files hold', () => {
    // checked through the result only (the text path gives the same): these must simply be right
    for (const [text, value] of [['-0', -0], ['0.000000', 0], ['-0.500000', -0.5], ['123456789012345', 123456789012345], ['1e22', 1e22], ['1.5e-7', 1.5e-7], ['.5', 0.5], ['5.', 5]] as const) {
      expect(Object.is(scanned(text, parseDecimalBytes), value)).toBe(true);
    }
    for (const bad of ['', '.', '-', 'e5', '1e', '1e+', '1.2.3', '0x10', '1_0', 'nan', '-inf']) expect(scanned(bad, parseDecimalBytes)).toBeNaN();
  });
});

describe('parseCountBytes', () => {
  it('equals Number() of the token text', () => {
    fc.assert(fc.property(fc.oneof(digits(1, 20), junkText.filter((t) => t.length > 0)), (text) => {
      expect(Object.is(scanned(text, parseCountBytes), Number(text))).toBe(true);
    }), { numRuns: 20000 });
  });
});
