// glTF and GLB files for the commands, through gltf-transform's NodeIO: a .gltf can reference .bin
// and image files. Its own module so that other formats never load gltf-transform (meshFiles.ts).
import { NodeIO, type Document, type ILogger } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { gltfMeshDocument } from '../io/gltf.js';
import { blamingFile, writeOutputFile } from './cliFiles.js';
import { describeFsError, InputError } from './cliErrors.js';
import { readGltfFile } from './gltfFiles.js';
import { writeGltfSet } from './gltfOutput.js';
import type { LoadedMesh } from './meshFiles.js';

/** gltf-transform logs what it drops (unknown optional extensions); collect that for the user. */
function collectingLogger(into: string[]): ILogger {
  return {
    debug: () => undefined,
    info: () => undefined,
    warn: (text) => void into.push(text),
    error: (text) => void into.push(text),
  };
}

export async function loadGltf(path: string): Promise<LoadedMesh> {
  const warnings: string[] = [];
  // every Khronos/EXT extension gltf-transform knows is read and written back, not dropped
  // (Draco and meshopt are refused before this: their decoders are not bundled, see gltfJson.ts)
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS).setLogger(collectingLogger(warnings));
  const input = await readGltfFile(path, io);
  const { document } = input;
  const mesh = await blamingFile(path, () => gltfMeshDocument(document));
  warnings.push(...mesh.warnings);
  const [inputFile, ...referenced] = input.files;
  const inputResources = new Set(referenced);
  return {
    document: mesh,
    warnings,
    write: async (out, format, fs) => {
      mesh.apply();
      if (format === 'glb') {
        await writeOutputFile(out, await blamingFile(out, () => glbBytes(io, document)), fs);
        return;
      }
      await naming(out, () => writeGltfSet(io, document, out, {
        inputFile, inputResources, imageUris: input.imageUris,
      }, fs));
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

/** fs and format failures while writing a .gltf set name the output. */
async function naming(out: string, work: () => Promise<void>): Promise<void> {
  try {
    await blamingFile(out, work);
  } catch (error) {
    const problem = describeFsError(error);
    throw problem ? new InputError(out, `cannot write: ${problem}`) : error;
  }
}
