// Reading and writing mesh files: the fs side of src/io. glTF goes through gltf-transform's NodeIO
// (a .gltf can reference .bin and image files); the other formats are one byte array each.
import { NodeIO } from '@gltf-transform/core';
import { gltfMeshDocument } from '../io/gltf.js';
import { encodeGlb, gltfIO } from '../io/meshBytes.js';
import type { MeshDocument } from '../io/meshDocument.js';
import { isGltfFormat, parseMeshBytes, type MeshFormat } from '../io/meshFormat.js';
import { blamingFile, readInputFile, writeOutputFile } from './cliFiles.js';
import { describeFsError, InputError } from './cliErrors.js';
import { readGltfFile } from './gltfFiles.js';
import { writeGltfSet } from './gltfOutput.js';
import type { WriteFs } from './outputSet.js';

export interface LoadedMesh {
  readonly document: MeshDocument;
  /** Things to tell the user on stderr (shared glTF meshes, dropped extensions...). */
  readonly warnings: readonly string[];
  /**
   * Serialises the (deformed) document and writes it to `path`, in `format`, so that it lands
   * whole (atomicWrite.ts, gltfOutput.ts). `fs` is the seam tests use to inject write failures.
   */
  write(path: string, format: MeshFormat, fs?: WriteFs): Promise<void>;
}

export async function loadMesh(path: string, format: MeshFormat): Promise<LoadedMesh> {
  if (isGltfFormat(format)) return loadGltf(path);
  const bytes = await readInputFile(path);
  const document = await blamingFile(path, () => parseMeshBytes(format, bytes));
  return {
    document,
    warnings: [],
    write: (out, _format, fs) => writeOutputFile(out, document.encode(), fs),
  };
}

async function loadGltf(path: string): Promise<LoadedMesh> {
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
  return {
    document: mesh,
    warnings,
    write: async (out, format, fs) => {
      mesh.apply();
      if (format === 'glb') {
        await writeOutputFile(out, await blamingFile(out, () => encodeGlb(io, document)), fs);
        return;
      }
      await naming(out, () => writeGltfSet(io, document, out, {
        inputFile, inputResources, imageUris: input.imageUris,
      }, fs));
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

/** World-space (for glTF) xyz of every vertex of a mesh file. */
export async function loadPositions(path: string, format: MeshFormat): Promise<{ positions: Float64Array; warnings: readonly string[] }> {
  const mesh = await loadMesh(path, format);
  return { positions: mesh.document.positions, warnings: mesh.warnings };
}
