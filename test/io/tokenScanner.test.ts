import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { TokenScanner } from '../../src/io/tokenScanner.js';

describe('TokenScanner.restOfLineHas', () => {
  it('says whether the byte is on the rest of the cursor\'s line (comments included), and does not move', () => {
    const text = fc.string({ unit: fc.constantFrom('f', ' ', '1', '/', '#', '\n', '\t'), maxLength: 40 });
    fc.assert(fc.property(text, fc.nat(10), (source, tokens) => {
      const scanner = new TokenScanner(source, { hashComments: true });
      for (let t = 0; t < tokens; t++) if (!scanner.next()) return; // past the end: nothing to ask
      const { start, end, line } = scanner;
      // the cursor is after the current token (or at 0 before any)
      const from = tokens === 0 ? 0 : end;
      const newline = source.indexOf('\n', from);
      const expected = source.slice(from, newline < 0 ? source.length : newline).includes('/');
      expect(scanner.restOfLineHas(0x2f)).toBe(expected);
      expect([scanner.start, scanner.end, scanner.line]).toEqual([start, end, line]);
    }));
  });
});
