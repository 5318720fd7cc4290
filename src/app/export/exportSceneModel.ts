import type * as THREE from 'three';
import { parseLattice } from '../../core/index.js';
import { meshFormatFamily, meshFormatOf } from '../../io/meshFormat.js';
import type { SceneModel } from '../model/sceneModel.js';
import { EXPORT_FORMATS, MIME_TYPES, type ExportFormat } from './formats.js';
import { meshOnlyCopy, writeModel } from './writeModel.js';

export { EXPORT_FORMATS, type ExportFormat };

/**
 * What the editor's Export writes. A model imported from a file, unsubdivided, exported in the
 * file's own format (.gltf/.glb count as one) is the file deformed through src/io with the lattice
 * text the editor saves: byte for byte what `ffd deform --lattice saved.json file --out out` writes,
 * with everything but the coordinates kept (groups, materials, comments, extra vertex properties,
 * extras). Anything else (built-in models, subdivided models, another format) goes through the
 * three.js exporters, with the meshes as the editor shows them (indexed, shared vertices).
 *
 * This runs on the calling thread; the editor runs the same steps in a worker (export/exportOffThread.ts)
 * and writes the same bytes.
 */
export async function exportSceneModel(model: SceneModel, latticeText: string, format: ExportFormat): Promise<Blob> {
  if (ownFormatExport(model, format)) {
    const blob = await exportImportedFile(model.ref as { name: string; bytes: ArrayBuffer }, latticeText, format);
    if (blob) return blob;
  }
  return model.deformer.withExportGeometry(() => exportMeshes(model.root, format));
}

/**
 * One object of the scene, deformed, as `format`: an imported file, unsubdivided, in its own format family
 * is its own bytes deformed through src/io (as a one-object scene's export); anything else the three.js
 * exporters' copy of its branch (in root space: the holder's offset applied), on this thread.
 */
export async function exportSceneObject(model: SceneModel, id: string, latticeText: string, format: ExportFormat): Promise<Blob> {
  const object = model.objects.find((o) => o.id === id);
  if (!object) throw new Error(`no object '${id}' in the scene`);
  const ref = object.ref;
  // (with weights the evaluated geometry is written: the file's own path deforms by the lattice alone)
  if (ref.kind === 'file' && model.subdivision === 0 && !model.weights?.bindOptions() && !model.stacked && meshFormatFamily(meshFormatOf(ref.name)) === meshFormatFamily(format)) {
    const blob = await exportImportedFile(ref, latticeText, format);
    if (blob) return blob;
  }
  return model.deformer.withExportGeometry(async () => {
    // shown or hidden in the view, the object asked for is written
    const visible = object.holder.visible;
    object.holder.visible = true;
    try {
      const meshesOnly = meshOnlyCopy(object.holder);
      if (!meshesOnly) throw new Error(`nothing to export: '${object.name}' contains no mesh`);
      return new Blob([await writeModel(meshesOnly, format)], { type: MIME_TYPES[format] });
    } finally {
      object.holder.visible = visible;
    }
  });
}

/** Whether `model` (a one-object scene) exports as its own file deformed through src/io (an unsubdivided import, its own format family). */
export function ownFormatExport(model: SceneModel, format: ExportFormat): boolean {
  // a scene of several objects is written by the three.js exporters (one file for all of them); the file's
  // own bytes are deformed by the lattice alone: weights and lattice stacks go the evaluated-geometry way
  return model.objects.length === 1 && model.ref.kind === 'file' && model.subdivision === 0 && !model.weights?.bindOptions() && !model.stacked
    && meshFormatFamily(meshFormatOf(model.ref.name)) === meshFormatFamily(format);
}

/**
 * The imported file's original bytes deformed with the lattice (JSON text) and written in `format`,
 * or null when `format` is not the file's own (then only the three.js exporters can convert it).
 */
export async function exportImportedFile(file: { name: string; bytes: ArrayBuffer }, latticeText: string, format: ExportFormat): Promise<Blob | null> {
  const inFormat = meshFormatOf(file.name);
  if (meshFormatFamily(inFormat) !== meshFormatFamily(format)) return null;
  const { deformMeshBytes } = await import('../../io/meshBytes.js'); // a chunk of its own (gltf-transform)
  const { bytes } = await deformMeshBytes(parseLattice(latticeText), inFormat, new Uint8Array(file.bytes), format);
  return new Blob([bytes as Uint8Array<ArrayBuffer>], { type: MIME_TYPES[format] });
}

/**
 * Serialise the meshes under `root` exactly as their attributes hold them now (deformed positions,
 * normals, uv), through their world transforms. Only Mesh descendants are exported: lattice lines,
 * points and other helpers parented under root are left out (the three exporters would include them).
 */
export async function exportMeshes(root: THREE.Object3D, format: ExportFormat): Promise<Blob> {
  if (!EXPORT_FORMATS.includes(format)) throw new RangeError(`unknown export format '${String(format)}' (expected ${EXPORT_FORMATS.join(', ')})`);
  const meshesOnly = meshOnlyCopy(root);
  if (!meshesOnly) throw new Error(`nothing to export: '${root.name || 'model'}' contains no mesh`);
  return new Blob([await writeModel(meshesOnly, format)], { type: MIME_TYPES[format] });
}
