import * as THREE from 'three';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { STLExporter } from 'three/addons/exporters/STLExporter.js';
import { PLYExporter } from 'three/addons/exporters/PLYExporter.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { EXPORT_FORMATS, type ExportFormat } from './formats.js';

/**
 * Serialises the meshes under `root` (a mesh-only tree, meshOnlyCopy or rebuildScene) with three.js's
 * exporter for `format`, as the meshes' attributes hold them, through their world transforms. The page
 * and the export worker both run this, so both write the same bytes.
 */
export async function writeModel(root: THREE.Object3D, format: ExportFormat): Promise<Uint8Array<ArrayBuffer>> {
  switch (format) {
    case 'obj':
      return new TextEncoder().encode(new OBJExporter().parse(root));
    case 'stl': {
      const view = new STLExporter().parse(root, { binary: true }) as unknown as DataView;
      return new Uint8Array(view.buffer as ArrayBuffer, view.byteOffset, view.byteLength);
    }
    case 'ply': {
      // parse() returns the data synchronously; its onDone callback would go through requestAnimationFrame.
      const buffer = new PLYExporter().parse(root, undefined as never, { binary: true, littleEndian: true });
      if (!buffer) throw new Error('PLY export failed (the meshes must be all indexed or all non-indexed)');
      return new Uint8Array(buffer as ArrayBuffer);
    }
    case 'glb':
      return new Uint8Array(await new GLTFExporter().parseAsync(root, { binary: true }) as ArrayBuffer);
    default:
      throw new RangeError(`unknown export format '${String(format)}' (expected ${EXPORT_FORMATS.join(', ')})`);
  }
}

/**
 * A lightweight copy of the branches of `root` that lead to meshes: same names and transforms, the root
 * placed at its world transform, geometries and materials shared (not cloned). Undefined if no mesh.
 * Only Mesh descendants are kept: lattice lines, points and other helpers parented under root are left
 * out (the three exporters would include them).
 */
export function meshOnlyCopy(root: THREE.Object3D, materialOf: MaterialOf = (m) => m.material): THREE.Object3D | undefined {
  root.updateWorldMatrix(true, true);
  const copy = copyBranch(root, materialOf);
  if (!copy) return undefined;
  root.matrixWorld.decompose(copy.position, copy.quaternion, copy.scale);
  copy.updateMatrixWorld(true);
  return copy;
}

/** What a mesh's copy exports as its material (default: the mesh's own). */
export type MaterialOf = (mesh: THREE.Mesh) => THREE.Material | THREE.Material[];

function copyBranch(node: THREE.Object3D, materialOf: MaterialOf): THREE.Object3D | undefined {
  const children = node.children.map((c) => copyBranch(c, materialOf)).filter((c): c is THREE.Object3D => c !== undefined);
  const mesh = node as THREE.Mesh;
  const isPlainMesh = mesh.isMesh === true && !(node as THREE.InstancedMesh).isInstancedMesh;
  if (!isPlainMesh && children.length === 0) return undefined;
  const copy = isPlainMesh ? new THREE.Mesh(mesh.geometry, materialOf(mesh)) : new THREE.Group();
  copy.name = node.name;
  copy.position.copy(node.position);
  copy.quaternion.copy(node.quaternion);
  copy.scale.copy(node.scale);
  copy.visible = node.visible;
  if (children.length > 0) copy.add(...children);
  return copy;
}
