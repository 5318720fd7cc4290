import * as THREE from 'three';
import type { ObjectDeformer } from '../../three/ObjectDeformer.js';
import type { ModelRef } from '../document/document.js';
import type { ModelWeights } from '../weights/modelWeights.js';

/**
 * A model in the scene: `root` is an identity-transform group (the model root space the lattice lives in);
 * `content` is the built-in or imported group under it with its own hierarchy, transforms and materials.
 * `sources` keep each mesh's original (rest, unsubdivided) geometry, so subdivision always starts from it.
 */
export interface SceneModel {
  ref: ModelRef;
  root: THREE.Group;
  content: THREE.Object3D;
  sources: { mesh: THREE.Mesh; rest: THREE.BufferGeometry }[];
  materials: Map<THREE.Mesh, THREE.Material | THREE.Material[]>;
  subdivision: number;
  deformer: ObjectDeformer;
  /** Per-vertex weights (imported or painted) the deformer binds with; absent: every vertex moves fully. */
  weights?: ModelWeights;
}

export function disposeSceneModel(model: SceneModel): void {
  model.deformer.dispose();
  model.root.removeFromParent();
  const geometries = new Set<THREE.BufferGeometry>();
  const materials = new Set<THREE.Material>();
  for (const { mesh, rest } of model.sources) {
    geometries.add(mesh.geometry);
    geometries.add(rest);
  }
  for (const m of model.materials.values()) for (const x of Array.isArray(m) ? m : [m]) materials.add(x);
  for (const g of geometries) g.dispose();
  for (const m of materials) {
    for (const v of Object.values(m)) if (v instanceof THREE.Texture) v.dispose();
    m.dispose();
  }
}
