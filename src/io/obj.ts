// Wavefront OBJ: `v` and `vn` lines are rewritten in place, every other byte is kept.
import { MeshFormatError } from './formatError.js';
import { FloatList, IntList, OffsetList } from './growableArrays.js';
import type { MeshDocument, NormalRefs } from './meshDocument.js';
import { coordinateProblem, formatFloat64 } from './numberText.js';
import { bytesToLatin1 } from './latin1.js';
import { patchNumberSpanBytes } from './bytePatch.js';
import { Float64Writer } from './float64Bytes.js';
import { TokenScanner } from './tokenScanner.js';

const SLASH = 0x2f;

export class ObjDocument implements MeshDocument {
  readonly positions: Float64Array;
  readonly normals: Float64Array | null;
  readonly normalRefs: NormalRefs | null;

  /** @internal use parseObj */
  constructor(
    /** The file's bytes (a string given to parseObj, as its latin1 bytes). */
    private readonly bytes: Uint8Array,
    private readonly restPositions: Float64Array,
    private readonly positionSpans: { starts: Uint32Array; ends: Uint32Array },
    private readonly restNormals: Float64Array,
    private readonly normalSpans: { starts: Uint32Array; ends: Uint32Array },
    normalRefs: NormalRefs,
  ) {
    this.positions = restPositions.slice();
    this.normals = restNormals.length > 0 ? restNormals.slice() : null;
    this.normalRefs = this.normals ? normalRefs : null;
  }

  /** The OBJ text with the current positions and normals (shortest round-trip decimals). */
  write(): string {
    return bytesToLatin1(this.encode());
  }

  /** The file's bytes with the current positions and normals; works past the string size limit. */
  encode(): Uint8Array {
    const writer = new Float64Writer(), write = (x: number, _: number, out: Uint8Array, at: number): number => writer.write(x, out, at);
    return patchNumberSpanBytes(this.bytes, [
      { ...this.positionSpans, values: this.positions, rest: this.restPositions, format: formatFloat64, write },
      { ...this.normalSpans, values: this.normals ?? this.restNormals, rest: this.restNormals, format: formatFloat64, write },
    ]);
  }
}

/**
 * Parses OBJ text, or the file's bytes (any size a Uint8Array can hold; each byte is one latin1
 * character). Throws MeshFormatError naming the line for malformed v / vn / f data.
 */
export function parseObj(source: string | Uint8Array): ObjDocument {
  const scanner = new TokenScanner(source, { hashComments: true });
  // byte offsets: Uint32, so files past 2 GiB (up to the 4 GiB a Uint8Array holds) work
  const positionStarts = new OffsetList(), positionEnds = new OffsetList();
  const normalStarts = new OffsetList(), normalEnds = new OffsetList();
  const positions = new FloatList(), normals = new FloatList();
  // Face corners that name a normal: (normal index, vertex index), 0-based, resolved.
  const cornerNormal = new IntList(), cornerVertex = new IntList(), cornerLine = new IntList();

  for (;;) {
    if (scanner.nextInLine()) {
      if (scanner.tokenIs('v')) {
        readTriple(scanner, positions, positionStarts, positionEnds, 'vertex', positions.length / 3 + 1);
      } else if (scanner.tokenIs('vn')) {
        readTriple(scanner, normals, normalStarts, normalEnds, 'normal', normals.length / 3 + 1);
      } else if (scanner.tokenIs('f') || scanner.tokenIs('fo')) {
        readFaceNormals(scanner, positions.length / 3, normals.length / 3, cornerNormal, cornerVertex, cornerLine);
      }
    }
    if (!scanner.skipLine()) break;
  }

  const vertexCount = positions.length / 3;
  if (vertexCount === 0) throw new MeshFormatError('no vertices (no "v" lines)');
  const refs = distinctRefs(cornerNormal.toArray(), cornerVertex.toArray(), cornerLine.toArray(),
    vertexCount, normals.length / 3);
  return new ObjDocument(
    scanner.bytes,
    positions.toArray(),
    { starts: positionStarts.toArray(), ends: positionEnds.toArray() },
    normals.toArray(),
    { starts: normalStarts.toArray(), ends: normalEnds.toArray() },
    refs,
  );
}

/** Just the vertex positions of an OBJ text. */
export function readObjPositions(source: string | Uint8Array): Float64Array {
  return parseObj(source).positions;
}

function readTriple(
  scanner: TokenScanner, into: FloatList, starts: OffsetList, ends: OffsetList, what: string, ordinal: number,
): void {
  for (let axis = 0; axis < 3; axis++) {
    if (!scanner.nextInLine()) {
      throw new MeshFormatError(`line ${scanner.line}: ${what} ${ordinal} has ${axis} coordinate${axis === 1 ? '' : 's'}, expected 3`);
    }
    const value = scanner.decimal();
    // the token's text only for the message
    if (!Number.isFinite(value)) throw new MeshFormatError(`line ${scanner.line}: ${what} ${ordinal} has a ${coordinateProblem(scanner.token(), value)}`);
    into.push(value);
    starts.push(scanner.start);
    ends.push(scanner.end);
  }
  // Anything after xyz (w, vertex colours) is left as it is in the text.
}

/** Reads the v and vn indices of every `v/vt/vn` or `v//vn` corner of a face line. */
function readFaceNormals(
  scanner: TokenScanner, vertexCount: number, normalCount: number,
  cornerNormal: IntList, cornerVertex: IntList, cornerLine: IntList,
): void {
  const text = scanner.bytes;
  // `f 1 2 3` (no normals): nothing to read, and the line is passed over in one loop
  if (!scanner.restOfLineHas(SLASH)) return;
  while (scanner.nextInLine()) {
    // Searched within the token only: an unbounded indexOf runs to the next '/' in the file,
    // which for `f 1 2 3` files is the end: quadratic in the file size.
    const firstSlash = slashIn(text, scanner.start, scanner.end);
    if (firstSlash < 0) continue;
    const secondSlash = slashIn(text, firstSlash + 1, scanner.end);
    if (secondSlash < 0) continue;
    const v = parseIndex(text, scanner.start, firstSlash);
    const vn = parseIndex(text, secondSlash + 1, scanner.end);
    if (Number.isNaN(v) || Number.isNaN(vn)) {
      throw new MeshFormatError(`line ${scanner.line}: face corner "${scanner.token()}" is not v/vt/vn indices`);
    }
    // Negative indices count back from the elements defined so far.
    cornerVertex.push(v < 0 ? vertexCount + v : v - 1);
    cornerNormal.push(vn < 0 ? normalCount + vn : vn - 1);
    cornerLine.push(scanner.line);
  }
}

/** Index of the first '/' in text[from..end), or -1. */
function slashIn(text: Uint8Array, from: number, end: number): number {
  for (let i = from; i < end; i++) if (text[i] === SLASH) return i;
  return -1;
}

/** A nonzero integer from text[start..end), NaN otherwise. */
function parseIndex(text: Uint8Array, start: number, end: number): number {
  let i = start, sign = 1;
  if (i < end && text[i] === 0x2d) { sign = -1; i++; }
  if (i >= end) return NaN;
  let value = 0;
  for (; i < end; i++) {
    const d = text[i] - 0x30;
    if (d < 0 || d > 9 || text[i] === SLASH) return NaN;
    value = value * 10 + d;
  }
  return value === 0 ? NaN : sign * value;
}

/**
 * The distinct (normal, vertex) pairs of the face corners, in order of first use. No hash set
 * (a Set holds at most 2^24 entries; a flat-shaded 5.7M-triangle file has more pairs): the
 * corners are bucketed by normal (a counting sort), and within a bucket a per-vertex stamp marks
 * the vertices already paired with that normal. Memory is O(corners + vertices).
 */
function distinctRefs(
  normal: Int32Array, vertex: Int32Array, line: Int32Array, vertexCount: number, normalCount: number,
): NormalRefs {
  const corners = normal.length;
  for (let c = 0; c < corners; c++) {
    const n = normal[c], v = vertex[c];
    if (v < 0 || v >= vertexCount) {
      throw new MeshFormatError(`line ${line[c]}: face refers to vertex ${v + 1}, but the file defines ${vertexCount}`);
    }
    if (n < 0 || n >= normalCount) {
      throw new MeshFormatError(`line ${line[c]}: face refers to normal ${n + 1}, but the file defines ${normalCount}`);
    }
  }
  const bucketStart = new Int32Array(normalCount + 1);
  for (let c = 0; c < corners; c++) bucketStart[normal[c] + 1]++;
  for (let n = 0; n < normalCount; n++) bucketStart[n + 1] += bucketStart[n];
  const fill = bucketStart.slice(0, normalCount), byNormal = new Int32Array(corners);
  for (let c = 0; c < corners; c++) byNormal[fill[normal[c]]++] = c; // stable: corner order within a bucket
  const stamp = new Int32Array(vertexCount).fill(-1), first = new Uint8Array(corners);
  let distinct = 0;
  for (let n = 0; n < normalCount; n++) {
    for (let k = bucketStart[n]; k < bucketStart[n + 1]; k++) {
      const c = byNormal[k], v = vertex[c];
      if (stamp[v] === n) continue;
      stamp[v] = n;
      first[c] = 1;
      distinct++;
    }
  }
  const outNormal = new Int32Array(distinct), outVertex = new Int32Array(distinct);
  for (let c = 0, r = 0; c < corners; c++) {
    if (!first[c]) continue;
    outNormal[r] = normal[c];
    outVertex[r++] = vertex[c];
  }
  return { normal: outNormal, vertex: outVertex };
}
