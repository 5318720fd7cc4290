import * as THREE from 'three';
import type { ObjectDeformer } from '../../three/ObjectDeformer.js';
import type { ModelRef, SceneObjectEntry } from '../document/document.js';
import type { ModelWeights } from '../weights/modelWeights.js';

/**
 * One object of the scene: a built-in or imported model under its own `holder` group (at the entry's
 * offset; hiding the holder hides the object). Its meshes are `meshCount` consecutive ones of the scene's
 * (collectMeshes order over the root: the objects' meshes in object order).
 */
export interface SceneObject {
  readonly id: string;
  readonly ref: ModelRef;
  /** The outliner's name: the model's label, numbered when two objects share one. */
  readonly name: string;
  readonly holder: THREE.Group;
  readonly content: THREE.Object3D;
  readonly offset: readonly [number, number, number];
  readonly meshCount: number;
}

/**
 * The scene's models, all bound to one lattice: `root` is an identity-transform group (the model root space
 * the lattice lives in); each object's content is the built-in or imported group under it (in its holder)
 * with its own hierarchy, transforms and materials; one deformer drives every mesh under the root.
 * `ref` and `content` are the first object's (what single-object readers use).
 * `sources` keep each mesh's original (rest, unsubdivided) geometry, so subdivision always starts from it.
 */
export interface SceneModel {
  ref: ModelRef;
  root: THREE.Group;
  content: THREE.Object3D;
  objects: SceneObject[];
  sources: { mesh: THREE.Mesh; rest: THREE.BufferGeometry }[];
  materials: Map<THREE.Mesh, THREE.Material | THREE.Material[]>;
  subdivision: number;
  deformer: ObjectDeformer;
  /** Per-vertex weights (imported or painted) the deformer binds with; absent: every vertex moves fully. */
  weights?: ModelWeights;
  /** The deformer binds objects to lattice stacks (scene/latticeStack.ts): exports write its evaluated geometry. */
  stacked?: boolean;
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

/** The scene's objects as document entries (their visibility as shown now). */
export function objectEntries(model: SceneModel): SceneObjectEntry[] {
  return model.objects.map((o) => {
    const moved = o.offset[0] !== 0 || o.offset[1] !== 0 || o.offset[2] !== 0;
    return { id: o.id, ref: o.ref, visible: o.holder.visible, ...(moved ? { offset: [...o.offset] as [number, number, number] } : {}) };
  });
}

/** Index range [start, end) of `object`'s meshes among the model's sources (and the deformer's meshes). */
export function objectMeshRange(model: SceneModel, id: string): [number, number] | null {
  let start = 0;
  for (const o of model.objects) {
    if (o.id === id) return [start, start + o.meshCount];
    start += o.meshCount;
  }
  return null;
}
