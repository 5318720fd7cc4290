// XYZ point lists: `x y z [extra columns]` per line, whitespace or comma separated; blank lines
// and '#' comments kept. Only the first three numbers of a line are ever rewritten.
import { MeshFormatError } from './formatError.js';
import { FloatList, IntList } from './growableArrays.js';
import type { MeshDocument } from './meshDocument.js';
import { coordinateProblem, formatFloat64, parseDecimal } from './numberText.js';
import { patchNumbers } from './textPatch.js';
import { TokenScanner } from './tokenScanner.js';

export class XyzDocument implements MeshDocument {
  readonly positions: Float64Array;
  readonly normals = null;
  readonly normalRefs = null;

  /** @internal use parseXyz */
  constructor(
    private readonly text: string,
    private readonly restPositions: Float64Array,
    private readonly starts: Int32Array,
    private readonly ends: Int32Array,
  ) {
    this.positions = restPositions.slice();
  }

  /** The text with the current positions (shortest round-trip decimals). */
  write(): string {
    return patchNumbers(this.text, this.starts, this.ends, this.positions, this.restPositions, formatFloat64);
  }
}

export function parseXyz(text: string): XyzDocument {
  const scanner = new TokenScanner(text, { hashComments: true, commaSeparates: true });
  const positions = new FloatList(), starts = new IntList(), ends = new IntList();
  for (;;) {
    if (scanner.nextInLine()) {
      const ordinal = positions.length / 3 + 1;
      for (let axis = 0; axis < 3; axis++) {
        if (axis > 0 && !scanner.nextInLine()) {
          throw new MeshFormatError(`line ${scanner.line}: point ${ordinal} has ${axis} coordinate${axis === 1 ? '' : 's'}, expected 3`);
        }
        const token = scanner.token();
        const value = parseDecimal(token);
        const problem = coordinateProblem(token, value);
        if (problem) throw new MeshFormatError(`line ${scanner.line}: point ${ordinal} has a ${problem}`);
        positions.push(value);
        starts.push(scanner.start);
        ends.push(scanner.end);
      }
    }
    if (!scanner.skipLine()) break;
  }
  if (positions.length === 0) throw new MeshFormatError('no points (every line is blank or a comment)');
  return new XyzDocument(text, positions.toArray(), starts.toArray(), ends.toArray());
}

export function readXyzPositions(text: string): Float64Array {
  return parseXyz(text).positions;
}
