import * as THREE from 'three';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { STLExporter } from 'three/addons/exporters/STLExporter.js';
import { PLYExporter } from 'three/addons/exporters/PLYExporter.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { parseLattice } from '../../core/index.js';
import { meshFormatFamily, meshFormatOf } from '../../io/meshFormat.js';
import type { SceneModel } from '../model.js';

export type ExportFormat = 'obj' | 'stl' | 'ply' | 'glb';

export const EXPORT_FORMATS: readonly ExportFormat[] = Object.freeze(['obj', 'stl', 'ply', 'glb']);

const MIME_TYPES: Record<ExportFormat, string> = {
  obj: 'model/obj',
  stl: 'model/stl',
  ply: 'application/octet-stream',
  glb: 'model/gltf-binary',
};

/**
 * What the editor's Export writes. A model imported from a file, unsubdivided, exported in the
 * file's own format (.gltf/.glb count as one) is the file deformed through src/io with the lattice
 * text the editor saves: byte for byte what `ffd deform --lattice saved.json file --out out` writes,
 * with everything but the coordinates kept (groups, materials, comments, extra vertex properties,
 * extras). Anything else (built-in models, subdivided models, another format) goes through the
 * three.js exporters, with the meshes as the editor shows them (indexed, shared vertices).
 */
export async function exportSceneModel(model: SceneModel, latticeText: string, format: ExportFormat): Promise<Blob> {
  if (model.ref.kind === 'file' && model.subdivision === 0) {
    const blob = await exportImportedFile(model.ref, latticeText, format);
    if (blob) return blob;
  }
  return model.deformer.withExportGeometry(() => exportModel(model.root, format));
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
export async function exportModel(root: THREE.Object3D, format: ExportFormat): Promise<Blob> {
  const meshesOnly = meshOnlyCopy(root);
  if (!meshesOnly) throw new Error(`nothing to export: '${root.name || 'model'}' contains no mesh`);
  switch (format) {
    case 'obj':
      return new Blob([new OBJExporter().parse(meshesOnly)], { type: MIME_TYPES.obj });
    case 'stl': {
      const view = new STLExporter().parse(meshesOnly, { binary: true }) as unknown as DataView;
      return new Blob([new Uint8Array(view.buffer as ArrayBuffer, view.byteOffset, view.byteLength)], { type: MIME_TYPES.stl });
    }
    case 'ply': {
      // parse() returns the data synchronously; its onDone callback would go through requestAnimationFrame.
      const buffer = new PLYExporter().parse(meshesOnly, undefined as never, { binary: true, littleEndian: true });
      if (!buffer) throw new Error('PLY export failed (the meshes must be all indexed or all non-indexed)');
      return new Blob([buffer], { type: MIME_TYPES.ply });
    }
    case 'glb': {
      const buffer = await new GLTFExporter().parseAsync(meshesOnly, { binary: true }) as ArrayBuffer;
      return new Blob([buffer], { type: MIME_TYPES.glb });
    }
    default:
      throw new RangeError(`unknown export format '${String(format)}' (expected ${EXPORT_FORMATS.join(', ')})`);
  }
}

/**
 * A lightweight copy of the branches of `root` that lead to meshes: same names and transforms, the root
 * placed at its world transform, geometries and materials shared (not cloned). Undefined if no mesh.
 */
function meshOnlyCopy(root: THREE.Object3D): THREE.Object3D | undefined {
  root.updateWorldMatrix(true, true);
  const copy = copyBranch(root);
  if (!copy) return undefined;
  root.matrixWorld.decompose(copy.position, copy.quaternion, copy.scale);
  copy.updateMatrixWorld(true);
  return copy;
}

function copyBranch(node: THREE.Object3D): THREE.Object3D | undefined {
  const children = node.children.map(copyBranch).filter((c): c is THREE.Object3D => c !== undefined);
  const mesh = node as THREE.Mesh;
  const isPlainMesh = mesh.isMesh === true && !(node as THREE.InstancedMesh).isInstancedMesh;
  if (!isPlainMesh && children.length === 0) return undefined;
  const copy = isPlainMesh ? new THREE.Mesh(mesh.geometry, mesh.material) : new THREE.Group();
  copy.name = node.name;
  copy.position.copy(node.position);
  copy.quaternion.copy(node.quaternion);
  copy.scale.copy(node.scale);
  copy.visible = node.visible;
  if (children.length > 0) copy.add(...children);
  return copy;
}
