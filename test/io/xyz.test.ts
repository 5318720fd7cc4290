import { describe, expect, it } from 'vitest';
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
