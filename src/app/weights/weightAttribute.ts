import * as THREE from 'three';
import { collectMeshes } from '../../three/boundMesh.js';

/**
 * The weights' vertex attribute. three's GLTFLoader names a file's `_WEIGHT` attribute `_weight`, and
 * GLTFExporter writes `_weight` back as `_WEIGHT`, so the imported weights, the heat map's attribute
 * and a glTF export's weights are one thing. PLY's `weight` property is mapped onto it at import.
 */
export const WEIGHT_ATTRIBUTE = '_weight';

/** Vertices per upload range: touched vertices are sent to the GPU in runs of this many. */
const RUN = 1024;

/**
 * The weights of a model's meshes as imported (`_weight`, normalised integers read as [0, 1]), in the
 * deformer's vertex order; a mesh without them gets 1. Null when no mesh has any. Throws on a value
 * outside [0, 1] (naming the mesh and vertex).
 */
export function importedWeights(root: THREE.Object3D): Float32Array | null {
  const meshes = collectMeshes(root);
  if (!meshes.some((m) => m.geometry.getAttribute(WEIGHT_ATTRIBUTE))) return null;
  const total = meshes.reduce((n, m) => n + m.geometry.getAttribute('position').count, 0);
  const out = new Float32Array(total).fill(1);
  let o = 0;
  for (const m of meshes) {
    const n = m.geometry.getAttribute('position').count;
    const a = m.geometry.getAttribute(WEIGHT_ATTRIBUTE);
    if (a) {
      for (let i = 0; i < n; i++) {
        const w = a.getX(i);
        if (!(w >= 0 && w <= 1)) throw new Error(`mesh "${m.name || 'unnamed'}": vertex ${i} has weight ${w}, expected a number in [0, 1]`);
        out[o + i] = w;
      }
    }
    o += n;
  }
  return out;
}

/**
 * The weights as a `_weight` attribute on each of the model's live meshes, over the one weights array
 * (each mesh's attribute is a view of its range), so the brush writes once and `touched` uploads only
 * the runs it wrote (addUpdateRange), never the whole mesh.
 */
export class WeightAttributes {
  private readonly parts: { attr: THREE.BufferAttribute; from: number; to: number }[] = [];
  private readonly dirty: Uint8Array;

  constructor(root: THREE.Object3D, values: Float32Array) {
    let o = 0;
    for (const mesh of collectMeshes(root)) {
      const n = mesh.geometry.getAttribute('position').count;
      const attr = new THREE.BufferAttribute(values.subarray(o, o + n), 1);
      mesh.geometry.setAttribute(WEIGHT_ATTRIBUTE, attr);
      this.parts.push({ attr, from: o, to: o + n });
      o += n;
    }
    this.dirty = new Uint8Array(Math.ceil(o / RUN));
  }

  /** Vertex `v`'s weight was written: uploaded at the next `flush`. */
  touched(v: number): void {
    this.dirty[(v / RUN) | 0] = 1;
  }

  /** Every weight changed (undo, restore). */
  touchedAll(): void {
    this.dirty.fill(1);
  }

  /** Marks the written runs for upload (merged where they touch); returns how many vertices go up. */
  flush(): number {
    let sent = 0;
    const d = this.dirty;
    for (let r = 0; r < d.length; r++) {
      if (!d[r]) continue;
      let end = r;
      while (end + 1 < d.length && d[end + 1]) end++;
      d.fill(0, r, end + 1);
      sent += this.range(r * RUN, (end + 1) * RUN);
      r = end;
    }
    return sent;
  }

  private range(from: number, to: number): number {
    let sent = 0;
    for (const p of this.parts) {
      const a = Math.max(from, p.from), b = Math.min(to, p.to);
      if (a >= b) continue;
      p.attr.addUpdateRange(a - p.from, b - a);
      p.attr.needsUpdate = true;
      sent += b - a;
    }
    return sent;
  }

  /** Takes the attribute off the meshes (the model goes without weights). */
  detach(root: THREE.Object3D): void {
    for (const mesh of collectMeshes(root)) {
      if (this.parts.some((p) => p.attr === mesh.geometry.getAttribute(WEIGHT_ATTRIBUTE))) mesh.geometry.deleteAttribute(WEIGHT_ATTRIBUTE);
    }
  }
}
