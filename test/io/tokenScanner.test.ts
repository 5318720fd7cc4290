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

describe('TokenScanner lines', () => {
  it('gives every token with its line, as splitting the text into lines and words does (long lines and comments included)', () => {
    const word = fc.string({ unit: fc.constantFrom('a', '1', '.', '-'), minLength: 1, maxLength: 12 });
    const line = fc.tuple(fc.array(word, { maxLength: 8 }), fc.constantFrom('', ' ', '\t', ' #', ' # a comment past the first 32 bytes of its line', '\r'));
    fc.assert(fc.property(fc.array(line, { maxLength: 12 }), fc.boolean(), (lines, finalNewline) => {
      const texts = lines.map(([words, tail]) => words.join(' ') + tail);
      const source = texts.join('\n') + (finalNewline ? '\n' : '');
      const expected: [string, number][] = [];
      texts.forEach((text, i) => {
        for (const w of text.split(/[ \t\r]+/)) {
          if (w.startsWith('#')) break;
          if (w !== '') expected.push([w, i + 1]);
        }
      });
      const scanner = new TokenScanner(source, { hashComments: true });
      const got: [string, number][] = [];
      while (scanner.next()) got.push([scanner.token(), scanner.line]);
      expect(got).toEqual(expected);
    }));
  });
});
