import * as THREE from 'three';
import { rebuildScene, type SceneArrays } from '../assets/sceneArrays.js';
import { writeModel } from './writeModel.js';

/**
 * The animated export's rest meshes (files/animatedExport.ts restCopy, described without normals) as
 * GLB: rebuilt, normals computed from the rest positions as restCopy(model, true) does on the page,
 * written by GLTFExporter. The export worker runs this before baking the morph targets.
 */
export async function writeRestGlb(scene: SceneArrays): Promise<Uint8Array<ArrayBuffer>> {
  const root = rebuildScene(scene);
  const geometries = new Set<THREE.BufferGeometry>();
  root.traverse((o) => { if ((o as THREE.Mesh).isMesh) geometries.add((o as THREE.Mesh).geometry); });
  for (const g of geometries) g.computeVertexNormals();
  return writeModel(root, 'glb');
}
