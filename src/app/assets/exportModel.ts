import * as THREE from 'three';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { STLExporter } from 'three/addons/exporters/STLExporter.js';
import { PLYExporter } from 'three/addons/exporters/PLYExporter.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

export type ExportFormat = 'obj' | 'stl' | 'ply' | 'glb';

export const EXPORT_FORMATS: readonly ExportFormat[] = Object.freeze(['obj', 'stl', 'ply', 'glb']);

const MIME_TYPES: Record<ExportFormat, string> = {
  obj: 'model/obj',
  stl: 'model/stl',
  ply: 'application/octet-stream',
  glb: 'model/gltf-binary',
};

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
