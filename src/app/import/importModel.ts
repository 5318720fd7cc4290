import * as THREE from 'three';
import { importInWorker } from './importInWorker.js';
import { describe, ImportCancelled, ModelImportError } from './modelImportError.js';
import {
  checkReadableByIo, disposeTree, extensionOf, finishMeshes, gltfParsesInWorker, isGltf, parseModelBytes, rejectEarly,
} from './parseModel.js';
import { rebuildScene } from '../assets/sceneArrays.js';
import { pauseEvery } from '../jobs/pause.js';

export { IMPORT_EXTENSIONS } from './parseModel.js';
export { rejectTruncatedGlb } from './parseModel.js';
export { ImportCancelled, ModelImportError };

export interface ImportOptions {
  /** Aborting stops the import (ImportCancelled); nothing it made is left behind. */
  signal?: AbortSignal;
  /** Force the single-thread path (Node, tests); the default uses a worker wherever `Worker` exists. */
  synchronous?: boolean;
}

/**
 * Parse one dropped/picked file into a Group of meshes (materials, hierarchy and node transforms kept).
 * Every mesh has normals. Anything that is not a usable triangle mesh is rejected with a ModelImportError;
 * on failure all parsed geometry is disposed, so no half-loaded model escapes.
 *
 * Where: OBJ, STL, PLY and plain glTF/GLB (no textures, skins, morph targets, cameras or lights:
 * gltfParsesInWorker) are parsed, checked, given normals and checked against src/io in a Web Worker; the
 * page only wraps the arrays that come back. Other glTF/GLB keep three's GLTFLoader on the page (textures
 * need the page's image decoding), its checks in slices that yield, while src/io's read of the same bytes
 * runs in a worker beside it.
 */
export async function importModel(
  fileName: string,
  bytes: ArrayBuffer,
  onProgress?: (fraction: number) => void,
  options: ImportOptions = {},
): Promise<THREE.Group> {
  const extension = rejectEarly(fileName, extensionOf(fileName), bytes);
  const { signal } = options;
  onProgress?.(0);
  const useWorker = !options.synchronous && typeof Worker !== 'undefined';
  let root: THREE.Group;
  if (useWorker && (!isGltf(extension) || gltfParsesInWorker(extension, bytes))) {
    const scene = await importInWorker({ fileName, extension, bytes, mode: 'parse' }, (f) => onProgress?.(f), signal);
    root = asGroup(rebuildScene(scene!));
  } else {
    const check = useWorker
      ? importInWorker({ fileName, extension, bytes, mode: 'check' }, () => undefined, signal)
      : null;
    check?.catch(() => undefined); // awaited below; a failure must not go unhandled meanwhile
    root = await parseModelBytes(fileName, extension, bytes);
    onProgress?.(0.5);
    const pause = pauseEvery(20, signal, () => new ImportCancelled());
    try {
      await finishMeshes(fileName, root, pause);
      onProgress?.(0.7);
      if (check) await check;
      else await checkReadableByIo(fileName, extension, bytes);
      if (signal?.aborted) throw new ImportCancelled();
    } catch (error) {
      disposeTree(root);
      if (error instanceof ImportCancelled || error instanceof ModelImportError) throw error;
      throw new ModelImportError(fileName, describe(error), { cause: error });
    }
  }
  root.name = root.name || fileName;
  onProgress?.(1);
  return root;
}

/** The rebuilt tree as the Group importModel returns (the parse's root is one; else wrapped). */
function asGroup(root: THREE.Object3D): THREE.Group {
  if ((root as THREE.Group).isGroup) return root as THREE.Group;
  const group = new THREE.Group();
  group.add(root);
  return group;
}
