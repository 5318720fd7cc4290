import * as THREE from 'three';
import { collectMeshes } from '../../three/ObjectDeformer.js';
import type { SceneModel } from '../model.js';

/** The model as one triangle list in root space: the deformer's vertex order, every mesh's index offset. */
export interface ModelTriangles {
  /** Rest positions, root space (the deformer's restPositionsInRoot). */
  readonly rest: Float32Array;
  /** Triangles over all meshes (a non-indexed mesh gets 0, 1, 2, ...). */
  readonly index: Uint32Array;
  readonly vertexCount: number;
}

/**
 * Collects the model's triangles once per model: the deformer binds meshes in `collectMeshes` order and
 * concatenates their positions in that order, so offsetting each mesh's index by the vertices before it
 * names the same vertices as restPositionsInRoot / deformedPositionsInRoot.
 */
export function modelTriangles(model: SceneModel): ModelTriangles {
  const meshes = collectMeshes(model.root);
  let triangles = 0;
  for (const m of meshes) triangles += indexCount(m.geometry);
  const index = new Uint32Array(triangles);
  let o = 0, base = 0;
  for (const m of meshes) {
    const g = m.geometry;
    const n = g.getAttribute('position').count;
    const idx = g.index;
    if (idx) for (let i = 0; i < idx.count; i++) index[o++] = base + idx.getX(i);
    else for (let i = 0; i < n - (n % 3); i++) index[o++] = base + i;
    base += n;
  }
  return { rest: model.deformer.restPositionsInRoot(), index, vertexCount: base };
}

function indexCount(g: THREE.BufferGeometry): number {
  if (g.index) return g.index.count - (g.index.count % 3);
  const n = g.getAttribute('position').count;
  return n - (n % 3);
}
