// XYZ point lists: `x y z [extra columns]` per line, whitespace or comma separated; blank lines
// and '#' comments kept. Only the first three numbers of a line are ever rewritten. Parsed from
// the file's bytes line by line (TokenScanner), never one string, so files past V8's ~512 MB
// string limit work, as OBJ does.
import { MeshFormatError } from './formatError.js';
import { FloatList, OffsetList } from './growableArrays.js';
import { bytesToLatin1 } from './latin1.js';
import { patchNumberSpanBytes } from './bytePatch.js';
import { Float64Writer } from './float64Bytes.js';
import type { MeshDocument } from './meshDocument.js';
import { coordinateProblem, formatFloat64 } from './numberText.js';
import { TokenScanner } from './tokenScanner.js';

export class XyzDocument implements MeshDocument {
  readonly positions: Float64Array;
  readonly normals = null;
  readonly normalRefs = null;

  /** @internal use parseXyz */
  constructor(
    /** The file's bytes (a string given to parseXyz, as its latin1 bytes). */
    private readonly bytes: Uint8Array,
    private readonly restPositions: Float64Array,
    private readonly starts: Uint32Array,
    private readonly ends: Uint32Array,
  ) {
    this.positions = restPositions.slice();
  }

  /** The text with the current positions (shortest round-trip decimals). */
  write(): string {
    return bytesToLatin1(this.encode());
  }

  /** The file's bytes with the current positions; works past the string size limit. */
  encode(): Uint8Array {
    const writer = new Float64Writer();
    return patchNumberSpanBytes(this.bytes, [{
      starts: this.starts, ends: this.ends, values: this.positions, rest: this.restPositions, format: formatFloat64,
      write: (x, _, out, at) => writer.write(x, out, at),
    }]);
  }
}

/**
 * Parses XYZ text, or the file's bytes (any size a Uint8Array can hold; each byte is one latin1
 * character). Throws MeshFormatError naming the line of a malformed point.
 */
export function parseXyz(source: string | Uint8Array): XyzDocument {
  const scanner = new TokenScanner(source, { hashComments: true, commaSeparates: true });
  // byte offsets: Uint32, so files past 2 GiB (up to the 4 GiB a Uint8Array holds) work
  const positions = new FloatList(), starts = new OffsetList(), ends = new OffsetList();
  for (;;) {
    if (scanner.nextInLine()) {
      const ordinal = positions.length / 3 + 1;
      for (let axis = 0; axis < 3; axis++) {
        if (axis > 0 && !scanner.nextInLine()) {
          throw new MeshFormatError(`line ${scanner.line}: point ${ordinal} has ${axis} coordinate${axis === 1 ? '' : 's'}, expected 3`);
        }
        const value = scanner.decimal();
        if (!Number.isFinite(value)) throw new MeshFormatError(`line ${scanner.line}: point ${ordinal} has a ${coordinateProblem(scanner.token(), value)}`);
        positions.push(value);
        starts.push(scanner.start);
        ends.push(scanner.end);
      }
    }
    if (!scanner.skipLine()) break;
  }
  if (positions.length === 0) throw new MeshFormatError('no points (every line is blank or a comment)');
  return new XyzDocument(scanner.bytes, positions.toArray(), starts.toArray(), ends.toArray());
}

export function readXyzPositions(source: string | Uint8Array): Float64Array {
  return parseXyz(source).positions;
}
