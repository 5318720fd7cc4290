// Reading and writing mesh files: the fs side of src/io. glTF goes through gltf-transform's NodeIO
// (a .gltf can reference .bin and image files); the other formats are one byte array each.
import { NodeIO, type Document, type ILogger } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { readFile } from 'node:fs/promises';
import { basename, dirname, resolve } from 'node:path';
import { FfdError } from '../core/index.js';
import { gltfMeshDocument } from '../io/gltf.js';
import type { MeshDocument } from '../io/meshDocument.js';
import { isGltfFormat, parseMeshBytes, type MeshFormat } from '../io/meshFormat.js';
import { blamingFile, readInputFile, writeOutputFile } from './cliFiles.js';
import { describeFsError } from './cliErrors.js';

export interface LoadedMesh {
  readonly document: MeshDocument;
  /** Things to tell the user on stderr (shared glTF meshes, dropped extensions...). */
  readonly warnings: readonly string[];
  /** Serialises the (deformed) document and writes it atomically to `path`, in `format`. */
  write(path: string, format: MeshFormat): Promise<void>;
}

export async function loadMesh(path: string, format: MeshFormat): Promise<LoadedMesh> {
  if (isGltfFormat(format)) return loadGltf(path);
  const bytes = await readInputFile(path);
  const document = await blamingFile(path, () => parseMeshBytes(format, bytes));
  return {
    document,
    warnings: [],
    write: (out) => writeOutputFile(out, document.encode()),
  };
}

/** gltf-transform logs what it drops (unknown optional extensions); collect that for the user. */
function collectingLogger(into: string[]): ILogger {
  return {
    debug: () => undefined,
    info: () => undefined,
    warn: (text) => void into.push(text),
    error: (text) => void into.push(text),
  };
}

async function loadGltf(path: string): Promise<LoadedMesh> {
  const warnings: string[] = [];
  // every Khronos/EXT extension gltf-transform knows is read and written back, not dropped
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS).setLogger(collectingLogger(warnings));
  await readInputFile(path); // fs errors first, with the friendly wording
  const document = await blamingFile(path, async () => {
    try {
      return await io.read(path);
    } catch (error) {
      if (error instanceof FfdError) throw error;
      const problem = describeFsError(error);
      // gltf-transform throws plain Errors for malformed files and missing resources.
      throw new FfdError(problem ? `a file it references cannot be read: ${problem}` : (error as Error).message);
    }
  });
  const mesh = await blamingFile(path, () => gltfMeshDocument(document));
  warnings.push(...mesh.warnings);
  return {
    document: mesh,
    warnings,
    write: async (out, format) => {
      mesh.apply();
      if (format === 'glb') await writeOutputFile(out, await blamingFile(out, () => glbBytes(io, document)));
      else await writeGltfJson(io, document, out);
    },
  };
}

async function glbBytes(io: NodeIO, document: Document): Promise<Uint8Array> {
  // A GLB holds one binary buffer: merge (a .gltf may have several).
  const [first, ...others] = document.getRoot().listBuffers();
  if (first) {
    for (const accessor of document.getRoot().listAccessors()) accessor.setBuffer(first);
    for (const buffer of others) buffer.dispose();
  }
  return io.writeBinary(document);
}

/**
 * Writes a .gltf and its resources. Buffers get names from the output file, so writing next to
 * the input never overwrites the input's .bin; images keep their URIs (identical files are not
 * rewritten). Resources are written first and the .gltf last, each atomically.
 */
async function writeGltfJson(io: NodeIO, document: Document, out: string): Promise<void> {
  const stem = basename(out).replace(/\.gltf$/i, '');
  const buffers = document.getRoot().listBuffers();
  buffers.forEach((buffer, i) => buffer.setURI(buffers.length === 1 ? `${stem}.bin` : `${stem}_${i + 1}.bin`));
  const { json, resources } = await blamingFile(out, () => io.writeJSON(document));
  for (const [uri, data] of Object.entries(resources)) {
    const target = resolve(dirname(out), decodeURIComponent(uri));
    const existing = await readFile(target).catch(() => null);
    if (existing && Buffer.compare(existing, data) === 0) continue;
    await writeOutputFile(target, data);
  }
  await writeOutputFile(out, `${JSON.stringify(json, null, 2)}\n`);
}

/** World-space (for glTF) xyz of every vertex of a mesh file. */
export async function loadPositions(path: string, format: MeshFormat): Promise<{ positions: Float64Array; warnings: readonly string[] }> {
  const mesh = await loadMesh(path, format);
  return { positions: mesh.document.positions, warnings: mesh.warnings };
}
