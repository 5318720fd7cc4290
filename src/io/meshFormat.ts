// Picks a mesh format by file extension (case-insensitive) and parses the self-contained ones.
import { MeshFormatError } from './formatError.js';
import type { EncodableMeshDocument } from './meshDocument.js';
import { parseObj } from './obj.js';
import { parsePly } from './ply.js';
import { parseStl } from './stl.js';
import { parseXyz } from './xyz.js';

export type MeshFormat = 'obj' | 'stl' | 'ply' | 'xyz' | 'gltf' | 'glb';
/** Formats whose whole file is one byte array (glTF can reference other files: see gltf.ts). */
export type ByteMeshFormat = Exclude<MeshFormat, 'gltf' | 'glb'>;

const FORMAT_OF_EXTENSION: Readonly<Record<string, MeshFormat>> = {
  '.obj': 'obj', '.stl': 'stl', '.ply': 'ply', '.xyz': 'xyz', '.gltf': 'gltf', '.glb': 'glb',
};
/** Every extension `ffd` reads and writes (lower case, with the dot). */
export const MESH_EXTENSIONS: readonly string[] = Object.keys(FORMAT_OF_EXTENSION);
/** Formats that hold surfaces (faces), not just points: what the editor imports, shows and exports. */
export const SURFACE_FORMATS: readonly MeshFormat[] = Object.freeze(['obj', 'stl', 'ply', 'gltf', 'glb']);
/** The extensions of SURFACE_FORMATS: the editor's import list (one list with the CLI's). */
export const SURFACE_EXTENSIONS: readonly string[] = MESH_EXTENSIONS.filter((e) => SURFACE_FORMATS.includes(FORMAT_OF_EXTENSION[e]));

/** The format of a file name or path by its extension; throws naming an unsupported one. */
export function meshFormatOf(path: string): MeshFormat {
  const name = path.slice(Math.max(path.lastIndexOf('/'), path.lastIndexOf('\\')) + 1);
  const dot = name.lastIndexOf('.');
  const extension = dot > 0 ? name.slice(dot).toLowerCase() : '';
  const format = Object.prototype.hasOwnProperty.call(FORMAT_OF_EXTENSION, extension) ? FORMAT_OF_EXTENSION[extension] : undefined;
  if (format) return format;
  const supported = MESH_EXTENSIONS.join(', ');
  throw new MeshFormatError(extension
    ? `unsupported mesh format "${extension}" (supported: ${supported})`
    : `no file extension to tell the mesh format by (supported: ${supported})`);
}

export function isGltfFormat(format: MeshFormat): format is 'gltf' | 'glb' {
  return format === 'gltf' || format === 'glb';
}

/** Formats that hold the same data, so one can be written as the other (.gltf <-> .glb). */
export function meshFormatFamily(format: MeshFormat): string {
  return isGltfFormat(format) ? 'gltf' : format;
}

/** Parses a self-contained format from its bytes; `encode()` gives the file back. */
export function parseMeshBytes(format: ByteMeshFormat, bytes: Uint8Array): EncodableMeshDocument {
  switch (format) {
    case 'stl': return parseStl(bytes);
    case 'ply': return parsePly(bytes);
    // bytes, not a string: OBJ and XYZ files can pass the string size limit
    case 'obj': return parseObj(bytes);
    case 'xyz': return parseXyz(bytes);
  }
}
