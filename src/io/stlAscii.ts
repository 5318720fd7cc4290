// ASCII STL: `solid` / `facet normal` / `outer loop` / 3 x `vertex` / `endloop` / `endfacet` /
// `endsolid`, several solids allowed. Vertex and normal numbers are patched in place.
import { MeshFormatError } from './formatError.js';
import { FloatList, OffsetList } from './growableArrays.js';
import { bytesToLatin1 } from './latin1.js';
import { patchNumberSpanBytes } from './bytePatch.js';
import { Float64Writer } from './float64Bytes.js';
import type { EncodableMeshDocument } from './meshDocument.js';
import { coordinateProblem, formatFloat64 } from './numberText.js';
import { TokenScanner } from './tokenScanner.js';
import { triangleNormal } from './triangleNormal.js';

export class AsciiStlDocument implements EncodableMeshDocument {
  readonly flavour = 'ascii' as const;
  readonly positions: Float64Array;
  readonly normals = null;
  readonly normalRefs = null;
  readonly repeatsPositions = true;

  /** @internal use parseAsciiStl */
  constructor(
    /** The file's bytes (a string given to parseAsciiStl, as its latin1 bytes). */
    private readonly bytes: Uint8Array,
    private readonly restPositions: Float64Array,
    private readonly restNormals: Float64Array,
    /** Spans per triangle: 3 normal numbers then 9 corner numbers, in text order. */
    private readonly starts: Uint32Array,
    private readonly ends: Uint32Array,
  ) {
    this.positions = restPositions.slice();
  }

  write(): string {
    return bytesToLatin1(this.encode());
  }

  /** The file's bytes with the moved facets patched; works past the string size limit. */
  encode(): Uint8Array {
    const triangles = this.restPositions.length / 9;
    const values = new Float64Array(triangles * 12), rest = new Float64Array(triangles * 12);
    for (let t = 0; t < triangles; t++) {
      let moved = false;
      for (let c = 0; c < 9; c++) {
        values[t * 12 + 3 + c] = this.positions[t * 9 + c];
        rest[t * 12 + 3 + c] = this.restPositions[t * 9 + c];
        if (!Object.is(this.positions[t * 9 + c], this.restPositions[t * 9 + c])) moved = true;
      }
      for (let c = 0; c < 3; c++) rest[t * 12 + c] = this.restNormals[t * 3 + c];
      // A facet that moved gets the normal of its new triangle; the others keep their text.
      if (moved) triangleNormal(this.positions, t * 3, values, t * 12);
      else for (let c = 0; c < 3; c++) values[t * 12 + c] = rest[t * 12 + c];
    }
    const writer = new Float64Writer();
    return patchNumberSpanBytes(this.bytes, [{ starts: this.starts, ends: this.ends, values, rest, format: formatFloat64, write: (x, _, out, at) => writer.write(x, out, at) }]);
  }
}

/** Parses ASCII STL text, or the file's bytes (each byte one latin1 character). */
export function parseAsciiStl(source: string | Uint8Array): AsciiStlDocument {
  const s = new TokenScanner(source);
  const positions = new FloatList(), normals = new FloatList();
  const starts = new OffsetList(), ends = new OffsetList();

  const expect = (word: string, context: string): void => {
    if (!s.next()) throw new MeshFormatError(`line ${s.line}: file ends ${context}, expected "${word}"`);
    if (!s.tokenIsIgnoringCase(word)) {
      throw new MeshFormatError(`line ${s.line}: expected "${word}" ${context}, found "${s.token()}"`);
    }
  };
  const readNumber = (into: FloatList, what: string): void => {
    if (!s.next()) throw new MeshFormatError(`line ${s.line}: file ends inside ${what}`);
    const value = s.decimal();
    if (!Number.isFinite(value)) throw new MeshFormatError(`line ${s.line}: ${what} has a ${coordinateProblem(s.token(), value)}`);
    into.push(value);
    starts.push(s.start);
    ends.push(s.end);
  };

  if (!s.next() || !s.tokenIsIgnoringCase('solid')) {
    throw new MeshFormatError('ASCII STL must start with "solid"');
  }
  let facet = 0;
  for (;;) {
    // The rest of a `solid` or `endsolid` line is a free-text name.
    s.skipLine();
    for (;;) {
      if (!s.next()) throw new MeshFormatError(`line ${s.line}: file ends inside a solid, expected "endsolid"`);
      if (!s.tokenIsIgnoringCase('facet')) break;
      facet++;
      expect('normal', `after "facet" (facet ${facet})`);
      for (let c = 0; c < 3; c++) readNumber(normals, `facet ${facet} normal`);
      expect('outer', `in facet ${facet}`);
      expect('loop', `in facet ${facet}`);
      for (let corner = 1; corner <= 3; corner++) {
        expect('vertex', `in facet ${facet} (a facet has 3 vertices)`);
        for (let c = 0; c < 3; c++) readNumber(positions, `facet ${facet} vertex ${corner}`);
      }
      expect('endloop', `after 3 vertices of facet ${facet}`);
      expect('endfacet', `to close facet ${facet}`);
    }
    if (!s.tokenIsIgnoringCase('endsolid')) {
      throw new MeshFormatError(`line ${s.line}: expected "facet" or "endsolid", found "${s.token()}"`);
    }
    s.skipLine();
    if (!s.next()) break;
    if (!s.tokenIsIgnoringCase('solid')) {
      throw new MeshFormatError(`line ${s.line}: expected "solid" or the end of the file, found "${s.token()}"`);
    }
  }
  if (facet === 0) throw new MeshFormatError('ASCII STL has no facets');
  return new AsciiStlDocument(s.bytes, positions.toArray(), normals.toArray(), starts.toArray(), ends.toArray());
}
