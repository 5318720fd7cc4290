import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parseXyz } from '../../src/io/xyz.js';

const CLOUD = '# scan 3\n1.5 2.5 3.5 255 0 0\n\n  -1,-2,-3\n0.1 0.2 0.3\t# tail\n';

describe('XYZ', () => {
  it('writes an unchanged document back identically', () => {
    expect(parseXyz(CLOUD).write()).toBe(CLOUD);
  });

  it('rewrites only x y z with float64 round-trip precision, keeping extra columns and comments', () => {
    const doc = parseXyz(CLOUD);
    expect(Array.from(doc.positions)).toEqual([1.5, 2.5, 3.5, -1, -2, -3, 0.1, 0.2, 0.3]);
    const moved = [1 / 3, 2.5, 3.5, 1e21, -2, -3, 0.1 + 0.2, 0.2, 5e-324];
    doc.positions.set(moved);
    const text = doc.write();
    expect(text).toBe('# scan 3\n0.3333333333333333 2.5 3.5 255 0 0\n\n  1e+21,-2,-3\n0.30000000000000004 0.2 5e-324\t# tail\n');
    expect(Array.from(parseXyz(text).positions)).toEqual(moved);
  });

  it('reports bad lines and empty files', () => {
    expect(() => parseXyz('1 2 3\n4 5\n')).toThrow('line 2: point 2 has 2 coordinates, expected 3');
    expect(() => parseXyz('1 2 Infinity\n')).toThrow('line 1: point 1 has a non-finite coordinate "Infinity"');
    expect(() => parseXyz('# only\n\n')).toThrow('no points');
  });
});

/** A plain reference parser: split lines, drop comments, split on whitespace or commas, first three numbers. */
function referencePositions(text: string): number[] {
  const out: number[] = [];
  for (const line of text.split('\n')) {
    const fields = line.replace(/#.*$/, '').split(/[\s,]+/).filter((f) => f !== '');
    if (fields.length > 0) out.push(...fields.slice(0, 3).map(Number));
  }
  return out;
}

const latin1 = (text: string): Uint8Array => Uint8Array.from(text, (c) => c.charCodeAt(0));

describe('XYZ from bytes (no whole-file string)', () => {
  // lines of uneven width, so tokens straddle the scanner's 64 KiB windows many times
  const lines: string[] = [];
  for (let i = 0; i < 12_000; i++) {
    const x = (i * 0.1234567).toFixed(1 + (i % 9)), y = String(-i / 7), z = (i % 13 === 0 ? '1e-3' : String(i));
    lines.push(i % 17 === 0 ? `# comment ${i}` : i % 19 === 0 ? '' : i % 2 ? `${x} ${y} ${z} 255 0 0` : `${x},${y},\t${z}`);
  }
  const text = `${lines.join('\n')}\n`;

  it('parses a file across many 64 KiB windows as a plain line-by-line reader does, and as from a string', () => {
    expect(text.length).toBeGreaterThan(4 * 65_536);
    const fromBytes = parseXyz(latin1(text));
    expect(Array.from(fromBytes.positions)).toEqual(referencePositions(text));
    expect(Array.from(parseXyz(text).positions)).toEqual(Array.from(fromBytes.positions));
    expect(fromBytes.encode()).toEqual(latin1(text)); // unchanged: the same bytes
    expect(fromBytes.write()).toBe(text);
  });

  it('rewrites moved points across the windows, every other byte kept', () => {
    const doc = parseXyz(latin1(text));
    const moved = doc.positions.map((v, i) => (i % 5 === 0 ? v + 0.5 : v));
    doc.positions.set(moved);
    const out = doc.encode();
    expect(Array.from(parseXyz(out).positions)).toEqual(Array.from(moved));
    const outLines = new TextDecoder('latin1').decode(out).split('\n');
    expect(outLines.length).toBe(lines.length + 1);
    expect(outLines.filter((l) => l.startsWith('#'))).toEqual(lines.filter((l) => l.startsWith('#')));
  });

  it('names the line of a bad point past the first windows', () => {
    const bad = `${text}1 2\n`;
    expect(() => parseXyz(latin1(bad))).toThrow(`line ${lines.length + 1}: point ${referencePositions(text).length / 3 + 1} has 2 coordinates, expected 3`);
    const nan = text.replace(/\n([^\n#]*)\n/, '\n$1\n1 NaN 3\n');
    const line = nan.split('\n').indexOf('1 NaN 3') + 1;
    expect(line).toBeGreaterThan(1);
    expect(() => parseXyz(latin1(nan))).toThrow(new RegExp(`^line ${line}: point \\d+ has a non-finite coordinate "NaN"`));
  });

  it('any cloud (separators, comments, blank lines, CRLF) parses from bytes as the reference reads it', () => {
    const num = fc.double({ min: -1e6, max: 1e6, noNaN: true }).map((v) => String(v));
    const sep = fc.constantFrom(' ', '  ', '\t', ',', ', ');
    const line = fc.oneof(
      fc.tuple(num, sep, num, sep, num, fc.constantFrom('', ' 1 2 3', ' # c')).map(([a, s, b, t, c, e]) => `${a}${s}${b}${t}${c}${e}`),
      fc.constantFrom('', '# note', '   '),
    );
    fc.assert(fc.property(fc.array(line, { minLength: 1, maxLength: 60 }), fc.constantFrom('\n', '\r\n'), (ls, eol) => {
      const t = ls.join(eol) + eol;
      const expected = referencePositions(t.replace(/\r/g, ''));
      fc.pre(expected.length > 0);
      expect(Array.from(parseXyz(latin1(t)).positions)).toEqual(expected);
    }));
  });
});
