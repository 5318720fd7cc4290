// Reading a .gltf/.glb with every file it references checked first: the URIs must name files in
// the glTF's own folder (or below it), after following symbolic links, and every declared size
// must fit the bytes present. gltf-transform then reads from memory (io.readJSON), so it never
// opens a file itself.
import type { Document, NodeIO } from '@gltf-transform/core';
import { readFile, realpath } from 'node:fs/promises';
import { dirname, join, sep } from 'node:path';
import { FfdError } from '../core/errors.js';
import { MeshFormatError } from '../io/formatError.js';
import {
  checkDeclaredSizes, checkDecodableExtensions, externalResources, GLB_BIN_RESOURCE, parseGltfContainer, type GltfJson,
} from '../io/gltfJson.js';
import { blamingFile, readInputFile } from './cliFiles.js';
import { describeFsError, InputError } from './cliErrors.js';
import { commandFiles } from './commandFiles.js';

export interface GltfInput {
  readonly document: Document;
  /** Real paths of the glTF file and of every file it references (never overwritten by an output). */
  readonly files: ReadonlySet<string>;
  /** The image URIs that named files in the input (kept for the output where possible). */
  readonly imageUris: ReadonlySet<string>;
}

/** Whether `path` is `folder` or inside it (both real paths). */
export function isInside(folder: string, path: string): boolean {
  return path === folder || path.startsWith(folder.endsWith(sep) ? folder : folder + sep);
}

export async function readGltfFile(path: string, io: NodeIO): Promise<GltfInput> {
  const bytes = await readInputFile(path);
  const { json, bin } = await blamingFile(path, () => parseGltfContainer(bytes));
  const resources = await blamingFile(path, () => {
    checkDecodableExtensions(json);
    return externalResources(json);
  });
  const folder = await realpath(dirname(path));
  const files = new Set<string>([await realpath(path)]);
  const data: Record<string, Uint8Array> = {};
  if (bin) data[GLB_BIN_RESOURCE] = bin;
  for (const resource of resources) {
    if (resource.uri in data) continue;
    const where = `${resource.field}.uri "${resource.uri}"`;
    let real: string;
    try {
      real = await realpath(join(folder, ...resource.path.split('/')));
    } catch (error) {
      throw new InputError(path, `${where}: cannot read: ${describeFsError(error) ?? (error as Error).message}`);
    }
    if (!isInside(folder, real)) {
      throw new InputError(path, `${where} is a link to a file outside the glTF's folder; only files in the folder (or below it) are read`);
    }
    try {
      data[resource.uri] = await readFile(real);
    } catch (error) {
      throw new InputError(path, `${where}: cannot read: ${describeFsError(error) ?? (error as Error).message}`);
    }
    files.add(real);
    await commandFiles()?.recordRead(real, `${resource.path} (referenced by ${path})`);
  }
  await blamingFile(path, () => checkDeclaredSizes(json, bufferLengths(json, data, bin)));
  const document = await blamingFile(path, async () => {
    try {
      return await io.readJSON({ json: json as never, resources: data as Record<string, Uint8Array<ArrayBuffer>> });
    } catch (error) {
      if (error instanceof FfdError) throw error;
      // gltf-transform throws plain Errors for malformed files.
      throw new FfdError((error as Error).message);
    }
  });
  const imageUris = new Set(resources.filter((r) => r.field.startsWith('images')).map((r) => r.uri));
  return { document, files, imageUris };
}

/** The bytes present for each buffer: its file, its data: URI, the GLB chunk; -1 when it has none. */
function bufferLengths(json: GltfJson, data: Record<string, Uint8Array>, bin: Uint8Array | null): number[] {
  const buffers = Array.isArray(json.buffers) ? json.buffers : [];
  return buffers.map((buffer, i) => {
    const uri = (buffer as { uri?: unknown } | null)?.uri;
    if (typeof uri !== 'string') return i === 0 && bin ? bin.length : -1;
    if (uri in data) return data[uri].length;
    const comma = uri.indexOf(',');
    if (/^data:/i.test(uri) && comma > 0) {
      if (/;base64$/i.test(uri.slice(0, comma))) return Buffer.from(uri.slice(comma + 1), 'base64').length;
      try {
        return Buffer.from(decodeURIComponent(uri.slice(comma + 1)), 'latin1').length;
      } catch {
        throw new MeshFormatError(`buffers[${i}].uri: a data: URI with bad percent-encoding`);
      }
    }
    return -1;
  });
}
