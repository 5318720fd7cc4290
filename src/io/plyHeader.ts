// The PLY header: format, elements and their properties, and where the body starts.
import { MeshFormatError } from './formatError.js';
import { bytesToLatin1 } from './latin1.js';
import { PLY_TYPE_SIZE, plyScalarType, type PlyScalarType } from './plyTypes.js';

export type PlyFormat = 'ascii' | 'binary_little_endian' | 'binary_big_endian';

export interface PlyProperty {
  readonly name: string;
  /** The value type, or for a list the item type. */
  readonly type: PlyScalarType;
  /** For list properties, the type of the leading item count. */
  readonly countType: PlyScalarType | null;
}

export interface PlyElement {
  readonly name: string;
  readonly count: number;
  readonly properties: readonly PlyProperty[];
}

export interface PlyHeader {
  readonly format: PlyFormat;
  readonly elements: readonly PlyElement[];
  /** Byte offset of the first body byte (just after `end_header` and its line break). */
  readonly bodyStart: number;
  /** Number of header lines, so ASCII body errors can give file line numbers. */
  readonly lineCount: number;
}

const END_HEADER = 'end_header';

export function parsePlyHeader(bytes: Uint8Array): PlyHeader {
  // The header is ASCII; look for it in a bounded prefix so binary bodies are never decoded.
  const prefix = bytesToLatin1(bytes.subarray(0, Math.min(bytes.length, 1 << 16)));
  if (!/^ply\r?\n/.test(prefix)) throw new MeshFormatError('not a PLY file: it must start with a "ply" line');
  const endMatch = /(^|\n)end_header[ \t]*\r?\n/.exec(prefix) ?? /(^|\n)end_header[ \t]*$/.exec(prefix);
  if (!endMatch) throw new MeshFormatError('PLY header has no "end_header" line');
  const bodyStart = endMatch.index + endMatch[0].length;
  const lines = prefix.slice(0, endMatch.index + endMatch[1].length + END_HEADER.length).split('\n');

  let format: PlyFormat | null = null;
  const elements: { name: string; count: number; properties: PlyProperty[] }[] = [];
  for (let l = 1; l < lines.length - 1; l++) {
    const line = l + 1;
    const words = lines[l].trim().split(/\s+/);
    switch (words[0]) {
      case '':
      case 'comment':
      case 'obj_info':
        break;
      case 'format':
        if (words[1] !== 'ascii' && words[1] !== 'binary_little_endian' && words[1] !== 'binary_big_endian') {
          throw new MeshFormatError(`line ${line}: unknown PLY format "${words[1] ?? ''}"`);
        }
        format = words[1];
        break;
      case 'element': {
        const count = Number(words[2]);
        if (words.length !== 3 || !/^\d+$/.test(words[2])) {
          throw new MeshFormatError(`line ${line}: expected "element <name> <count>", found "${lines[l].trim()}"`);
        }
        if (!Number.isSafeInteger(count)) throw new MeshFormatError(`line ${line}: element ${words[1]} count ${words[2]} is too large`);
        elements.push({ name: words[1], count, properties: [] });
        break;
      }
      case 'property': {
        const element = elements[elements.length - 1];
        if (!element) throw new MeshFormatError(`line ${line}: property before any element`);
        element.properties.push(parseProperty(words, line));
        break;
      }
      default:
        throw new MeshFormatError(`line ${line}: unknown PLY header keyword "${words[0]}"`);
    }
  }
  if (!format) throw new MeshFormatError('PLY header has no "format" line');
  checkCountsFit(format, elements, bytes.length - bodyStart);
  return { format, elements, bodyStart, lineCount: lines.length };
}

/**
 * Every record takes at least some bytes (binary: its scalars and list counts; ASCII: one
 * character and a separator per value), so the counts a header declares must fit in the body
 * that is there. Checked before anything is allocated or looped, so a tiny file claiming 10^14
 * records fails at once instead of looping or allocating.
 */
function checkCountsFit(format: PlyFormat, elements: readonly PlyElement[], bodyBytes: number): void {
  let needed = 0;
  for (const element of elements) {
    if (element.count === 0) continue;
    if (element.properties.length === 0) {
      throw new MeshFormatError(`element ${element.name} declares ${element.count} records but has no properties`);
    }
    let record = 0;
    for (const property of element.properties) {
      record += format === 'ascii' ? 2 : PLY_TYPE_SIZE[property.countType ?? property.type];
    }
    needed += element.count * record;
    const least = format === 'ascii' ? needed - 1 : needed;
    if (least > bodyBytes) {
      throw new MeshFormatError(`PLY body is too short: element ${element.name} declares ${element.count} records, which need at least ${least} bytes, but the body holds ${bodyBytes}`);
    }
  }
}

function parseProperty(words: string[], line: number): PlyProperty {
  const typeName = (name: string | undefined): PlyScalarType => {
    const type = name === undefined ? undefined : plyScalarType(name);
    if (!type) throw new MeshFormatError(`line ${line}: unknown PLY property type "${name ?? ''}"`);
    return type;
  };
  if (words[1] === 'list') {
    if (words.length !== 5) throw new MeshFormatError(`line ${line}: expected "property list <count type> <item type> <name>"`);
    return { name: words[4], countType: typeName(words[2]), type: typeName(words[3]) };
  }
  if (words.length !== 3) throw new MeshFormatError(`line ${line}: expected "property <type> <name>"`);
  return { name: words[2], type: typeName(words[1]), countType: null };
}
