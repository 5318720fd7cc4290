// Reading and writing mesh files: the fs side of src/io. glTF goes through gltf-transform's NodeIO
// (gltfMeshFile.ts: a .gltf can reference .bin and image files), loaded only for glTF input; the
// other formats are one byte array each.
import type { MeshDocument } from '../io/meshDocument.js';
import { isGltfFormat, parseMeshBytes, type MeshFormat } from '../io/meshFormat.js';
import { blamingFile, readInputFile, stageOutputFile, writeOutputFile } from './cliFiles.js';
import type { OutputBatch } from './outputBatch.js';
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
  /** The same output staged into `batch`, which the caller commits (or aborts) with the others. */
  stage(path: string, format: MeshFormat, batch: OutputBatch): Promise<void>;
}

export async function loadMesh(path: string, format: MeshFormat): Promise<LoadedMesh> {
  if (isGltfFormat(format)) return (await import('./gltfMeshFile.js')).loadGltf(path);
  const bytes = await readInputFile(path);
  const document = await blamingFile(path, () => parseMeshBytes(format, bytes));
  return {
    document,
    warnings: [],
    write: (out, _format, fs) => writeOutputFile(out, document.encode(), fs),
    stage: (out, _format, batch) => stageOutputFile(out, document.encode(), batch),
  };
}

/** World-space (for glTF) xyz of every vertex of a mesh file. */
export async function loadPositions(path: string, format: MeshFormat): Promise<{ positions: Float64Array; warnings: readonly string[] }> {
  const mesh = await loadMesh(path, format);
  return { positions: mesh.document.positions, warnings: mesh.warnings };
}
