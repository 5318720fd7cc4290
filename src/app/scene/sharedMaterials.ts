import type * as THREE from 'three';
import { collectMeshes } from '../../three/boundMesh.js';
import { sameModel, type ModelRef } from '../document/document.js';

/**
 * Copies of one built-in model in a scene draw with the first copy's materials, mesh by mesh (as a glTF's
 * instances share theirs): on the GPU backend meshes of one lattice and one material then draw with one
 * patched material, whose uniforms three.js uploads once, not once per copy. The copies' own materials
 * are freed. Built-ins only: their materials hold no textures, and nothing edits one object's material alone.
 */
export function shareBuiltinMaterials(objects: readonly { ref: ModelRef; content: THREE.Object3D }[]): void {
  const firsts: { ref: ModelRef; meshes: THREE.Mesh[] }[] = [];
  for (const o of objects) {
    if (o.ref.kind !== 'builtin') continue;
    const meshes = collectMeshes(o.content);
    const first = firsts.find((f) => sameModel(f.ref, o.ref));
    if (!first) { firsts.push({ ref: o.ref, meshes }); continue; }
    if (first.meshes.length !== meshes.length) continue;
    meshes.forEach((mesh, i) => {
      const shared = first.meshes[i]!.material;
      if (mesh.material === shared) return;
      for (const m of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) m.dispose();
      mesh.material = shared;
    });
  }
}
