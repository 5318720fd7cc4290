import * as THREE from 'three';
import type { BindWeights } from '../../core/index.js';
import { collectMeshes } from '../../three/boundMesh.js';
import type { SceneModel } from '../model/sceneModel.js';
import { snapToGrid } from './snapToGrid.js';

export { snapToGrid };

/** The model as one triangle list in root space: the deformer's vertex order, every mesh's index offset. */
export interface ModelTriangles {
  /** Rest positions, root space (the deformer's restPositionsInRoot). */
  readonly rest: Float32Array;
  /** Triangles over all meshes (a non-indexed mesh gets 0, 1, 2, ...). */
  readonly index: Uint32Array;
  readonly vertexCount: number;
  /**
   * `rest` snapped to a grid of 2^-20 of the model's size, for the volume code: the core welds vertices
   * at EXACTLY equal positions, and three.js's own UV seams miss by rounding (SphereGeometry's seam has
   * x = sin(2π) ≈ -2e-16 against 0), which would make a closed sphere "open". Moves a vertex by at most
   * 5e-7 of the size, far below the readout's digits.
   */
  readonly weldedRest: Float32Array;
  /**
   * The weights × strength the model deforms with now, and a key that changes exactly when they do (the
   * weights document's snapshot): the volume code scales each vertex's ∂V/∂P by them. Null or absent: none.
   */
  weighting?(): { key: object; weights: BindWeights } | null;
  /**
   * The scene's objects as ranges of `index` ([start, end), 3 per triangle), in scene order: each object's
   * volume is the sum over its own triangles. Absent: the model is one object.
   */
  readonly objects?: readonly ObjectTriangles[];
}

/**
 * One object's triangles: `index.subarray(start, end)` (their vertex numbers stay the model's), and its
 * vertices [firstVertex, endVertex) (each object's are consecutive).
 */
export interface ObjectTriangles { readonly id: string; readonly start: number; readonly end: number; readonly firstVertex: number; readonly endVertex: number }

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
  // where each object's triangles start: its meshes are the next meshCount ones (SceneObject)
  const starts: number[] = [], firsts: number[] = [];
  let nextObject = 0, meshesLeft = 0;
  for (const m of meshes) {
    while (meshesLeft === 0 && nextObject < model.objects.length) { starts.push(o); firsts.push(base); meshesLeft = model.objects[nextObject++]!.meshCount; }
    meshesLeft--;
    const g = m.geometry;
    const n = g.getAttribute('position').count;
    const idx = g.index;
    // straight over the array (indices are never normalised or interleaved)
    if (idx) {
      const a = idx.array;
      for (let i = 0; i < idx.count - (idx.count % 3); i++) index[o++] = base + a[i]!;
    }
    else for (let i = 0; i < n - (n % 3); i++) index[o++] = base + i;
    base += n;
  }
  const rest = model.deformer.restPositionsInRoot();
  // snapped on first use: the closedness worker snaps its own copy, so a big model's install skips it
  let welded: Float32Array | undefined;
  const weighting = () => {
    const w = model.weights;
    const weights = w && w.count === base ? w.bindOptions() : undefined;
    return weights ? { key: w!.snapshot(), weights } : null;
  };
  while (nextObject < model.objects.length) { starts.push(o); firsts.push(base); nextObject++; }
  const objects = model.objects.length > 1
    ? model.objects.map((ob, i) => ({ id: ob.id, start: starts[i]!, end: starts[i + 1] ?? o, firstVertex: firsts[i]!, endVertex: firsts[i + 1] ?? base }))
    : undefined;
  return { rest, index, vertexCount: base, get weldedRest() { return welded ??= snapToGrid(rest); }, weighting, objects };
}

function indexCount(g: THREE.BufferGeometry): number {
  if (g.index) return g.index.count - (g.index.count % 3);
  const n = g.getAttribute('position').count;
  return n - (n % 3);
}
