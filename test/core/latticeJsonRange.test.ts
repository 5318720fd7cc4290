// Lattice files with numbers float64 cannot hold: JSON.parse reads 1e400 as Infinity.
import { describe, expect, it } from 'vitest';
import { parseLattice } from '../../src/core/index.js';

const GOOD = {
  format: 'latticework/lattice', version: 1, origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], counts: [2, 2, 2],
  basis: 'bernstein', outside: 'keep',
  points: [[0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 1, 1], [1, 0, 0], [1, 0, 1], [1, 1, 0], [1, 1, 1]],
};

function withNumber(path: (string | number)[], text: string): string {
  const marker = 12345.678;
  const json = structuredClone(GOOD) as Record<string, unknown>;
  let at: Record<string | number, unknown> = json;
  for (const key of path.slice(0, -1)) at = at[key] as Record<string | number, unknown>;
  at[path[path.length - 1]] = marker;
  return JSON.stringify(json).replace(String(marker), text);
}

describe('lattice JSON numbers out of float64 range', () => {
  it('parses the file the numbers are spliced into', () => {
    expect(parseLattice(withNumber(['points', 7, 2], '1')).count).toBe(8);
  });

  for (const [path, field] of [[['points', 7, 2], 'points[7][2]'], [['origin', 1], 'origin[1]'], [['axes', 2, 0], 'axes[2][0]']] as const) {
    for (const text of ['1e400', '-1e400', '1e999999']) {
      it(`${field} = ${text} is reported as out of range, not as null`, () => {
        const parse = (): unknown => parseLattice(withNumber([...path], text), 'L.json');
        expect(parse).toThrow(`L.json: ${field}: a ${text.startsWith('-') ? 'negative ' : ''}number out of float64 range`);
        expect(parse).not.toThrow(/null/);
      });
    }
  }

  it('counts = 1e400 says out of range', () => {
    expect(() => parseLattice(withNumber(['counts', 0], '1e400'))).toThrow('counts[0]: expected an integer from 2 to 64, got a number out of float64 range');
  });
});
