import * as THREE from 'three';
import { objectMeshRange, type SceneModel } from '../model/sceneModel.js';
import { WEIGHT_ATTRIBUTE } from '../weights/weightAttribute.js';
import type { ReusedContents } from './loadModel.js';

// Changing which objects a scene holds builds a new SceneModel (one deformer over all meshes); the objects
// both scenes hold move over with their loaded content instead of being loaded (parsed) again.

/**
 * The contents of the objects `ids` of the live `model`, handed over to a scene being prepared: on `take`
 * the live deformer is disposed (the GPU backend's materials and the own colours go back), every kept mesh
 * gets its own material and its rest geometry back (the live one, deformed or subdivided, is freed), the
 * contents leave their holders, and the model forgets them (disposing it afterwards frees only the rest).
 * Painted weights go with a kept object (on its rest geometry, where the new scene reads a file's weights).
 */
export function reuseContents(model: SceneModel, ids: readonly string[]): ReusedContents {
  const kept = new Set(ids.filter((id) => model.objects.some((o) => o.id === id)));
  return {
    has: (id) => kept.has(id),
    take: () => {
      // nothing kept: the live scene stays whole (a load that fails or is cancelled later leaves it as it was)
      if (kept.size === 0) return new Map();
      const firstVertex = paintedWeightsAt(model);
      model.deformer.dispose();
      const out = new Map<string, THREE.Object3D>();
      const moved = new Set<THREE.Mesh>();
      for (const o of model.objects) {
        if (!kept.has(o.id)) continue;
        const [start, end] = objectMeshRange(model, o.id)!;
        for (const { mesh, rest } of model.sources.slice(start, end)) {
          const own = model.materials.get(mesh);
          if (own) mesh.material = own;
          const at = firstVertex?.get(mesh);
          if (at !== undefined) rest.setAttribute(WEIGHT_ATTRIBUTE, new THREE.BufferAttribute(model.weights!.values.slice(at, at + rest.getAttribute('position').count), 1));
          if (mesh.geometry !== rest) mesh.geometry.dispose();
          mesh.geometry = rest;
          moved.add(mesh);
        }
        o.content.removeFromParent();
        out.set(o.id, o.content);
      }
      model.sources = model.sources.filter(({ mesh }) => !moved.has(mesh));
      for (const mesh of moved) model.materials.delete(mesh);
      model.objects = model.objects.filter((o) => !kept.has(o.id));
      return out;
    },
  };
}

/** Each mesh's first vertex in the model's weights, when it has weights over its rest vertices (not subdivided). */
function paintedWeightsAt(model: SceneModel): Map<THREE.Mesh, number> | null {
  if (!model.weights || model.subdivision !== 0 || model.weights.count !== model.deformer.vertexCount) return null;
  const at = new Map<THREE.Mesh, number>();
  let first = 0;
  for (const { mesh } of model.sources) { at.set(mesh, first); first += mesh.geometry.getAttribute('position').count; }
  return at;
}

/**
 * Rest positions in root space of the objects `ids` (all objects when none is given or none matches),
 * concatenated in object order: what fitting a lattice to the selected objects reads.
 */
export function restPositionsOf(model: SceneModel, ids: readonly string[]): Float32Array {
  const arrays = model.deformer.restPositionArrays();
  const wanted = model.objects.filter((o) => ids.includes(o.id));
  if (wanted.length === 0) return model.deformer.restPositionsInRoot();
  const parts = wanted.flatMap((o) => {
    const [start, end] = objectMeshRange(model, o.id)!;
    return arrays.slice(start, end);
  });
  const out = new Float32Array(parts.reduce((n, a) => n + a.length, 0));
  let at = 0;
  for (const a of parts) { out.set(a, at); at += a.length; }
  return out;
}

/** A new object id not used in `model` ("o2", "o3", ...). */
export function newObjectId(taken: readonly { id: string }[]): string {
  let n = taken.length + 1;
  while (taken.some((o) => o.id === `o${n}`)) n++;
  return `o${n}`;
}
