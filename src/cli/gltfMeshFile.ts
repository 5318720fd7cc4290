// glTF and GLB files for the commands, through gltf-transform's NodeIO: a .gltf can reference .bin
// and image files. Its own module so that other formats never load gltf-transform (meshFiles.ts).
import { NodeIO } from '@gltf-transform/core';
import { gltfMeshDocument } from '../io/gltf.js';
import { encodeGlb, gltfIO } from '../io/meshBytes.js';
import { blamingFile, stageOutputFile, writeOutputFile } from './cliFiles.js';
import { describeFsError, InputError } from './cliErrors.js';
import { readGltfFile } from './gltfFiles.js';
import { stageGltfSet, writeGltfSet } from './gltfOutput.js';
import type { LoadedMesh } from './meshFiles.js';

export async function loadGltf(path: string): Promise<LoadedMesh> {
  const warnings: string[] = [];
  // every Khronos/EXT extension gltf-transform knows is read and written back, not dropped, and what it
  // drops (unknown optional extensions) is told (Draco and meshopt are refused before this: see gltfJson.ts)
  const io = gltfIO(new NodeIO(), warnings);
  const input = await readGltfFile(path, io);
  const { document } = input;
  const mesh = await blamingFile(path, () => gltfMeshDocument(document));
  warnings.push(...mesh.warnings);
  const [inputFile, ...referenced] = input.files;
  const inputResources = new Set(referenced);
  const source = { inputFile, inputResources, imageUris: input.imageUris };
  return {
    document: mesh,
    warnings,
    write: async (out, format, fs) => {
      mesh.apply();
      if (format === 'glb') {
        await writeOutputFile(out, await blamingFile(out, () => encodeGlb(io, document)), fs);
        return;
      }
      await naming(out, () => writeGltfSet(io, document, out, source, fs));
    },
    stage: async (out, format, batch) => {
      mesh.apply();
      if (format === 'glb') {
        await stageOutputFile(out, await blamingFile(out, () => encodeGlb(io, document)), batch);
        return;
      }
      await naming(out, () => stageGltfSet(io, document, out, source, batch));
    },
  };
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
