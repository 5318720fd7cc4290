// STL, ASCII or binary: read in either flavour and written back in the same one.
import { bytesToLatin1 } from './latin1.js';
import { AsciiStlDocument, parseAsciiStl } from './stlAscii.js';
import {
  BinaryStlDocument, binaryStlDeclaredCount, parseBinaryStl, STL_HEADER_BYTES, STL_TRIANGLE_BYTES,
} from './stlBinary.js';

export type StlFlavour = 'ascii' | 'binary';

/**
 * Which flavour the bytes are. Many binary exporters start the header with "solid" too, so a file
 * whose size matches its binary triangle count is binary whatever its first bytes say; otherwise
 * a leading "solid" followed by ASCII keywords means ASCII (a padded binary file with a "solid"
 * header has no "facet"/"endsolid" near its start).
 */
export function detectStlFlavour(bytes: Uint8Array): StlFlavour {
  const declared = binaryStlDeclaredCount(bytes);
  if (declared !== null && bytes.length === STL_HEADER_BYTES + declared * STL_TRIANGLE_BYTES) return 'binary';
  let i = 0;
  while (i < bytes.length && (bytes[i] === 0x20 || bytes[i] === 0x09 || bytes[i] === 0x0d || bytes[i] === 0x0a)) i++;
  const start = bytesToLatin1(bytes.subarray(i, i + 512)).toLowerCase();
  return start.startsWith('solid') && /\s(facet|endsolid)\s/.test(start) ? 'ascii' : 'binary';
}

/** An STL document of either flavour; `encode()` writes the same flavour back. */
export type StlDocument = AsciiStlDocument | BinaryStlDocument;

export function parseStl(bytes: Uint8Array): StlDocument {
  return detectStlFlavour(bytes) === 'binary' ? parseBinaryStl(bytes) : parseAsciiStl(bytes);
}

/** xyz of every triangle corner (3 per triangle, in file order). */
export function readStlPositions(bytes: Uint8Array): Float64Array {
  return parseStl(bytes).positions;
}
