import * as THREE from 'three';
import type { BindWeights, DeformTarget } from '../core/index.js';
import type { DeformBinding } from './DeformBackend.js';

/** One mesh of the model, bound to the lattice in the model root's space. */
export interface BoundMesh {
  mesh: THREE.Mesh;
  geometry: THREE.BufferGeometry;
  count: number;
  /** mesh local -> root space; null when it is the identity (then the core writes straight into the attributes). */
  toRoot: THREE.Matrix4 | null;
  toLocal: THREE.Matrix4 | null;
  /** normals root -> local: the transpose of toRoot's 3x3 (inverse of the normal matrix). */
  normalToLocal: THREE.Matrix3 | null;
  restPositions: Float32Array; // root space
  restNormals: Float32Array | null; // root space
  binding: DeformBinding | null;
  /**
   * Root space buffers the core writes. CPU backend: the attribute arrays themselves when toRoot is null.
   * Shader backend: separate buffers (made on first settle), never the attributes, which keep the rest shape.
   */
  target: DeformTarget;
  /** Shader backend: the settled CPU shape in mesh space, for exports (the target itself when toRoot is null). */
  local: DeformTarget | null;
  /** Shader backend: attributes attach added (the local coordinates): left out of exports. */
  added: string[];
  detJ: Float32Array;
  /** The model's own vertex colours (or null), put back whenever the volume colours are off. */
  ownColor: THREE.BufferAttribute | THREE.InterleavedBufferAttribute | null;
  /** The det J colours, shown in place of ownColor while volume colours are on. */
  volumeColor: THREE.BufferAttribute | null;
  /** This mesh's slice of the deformer's weights × strength (undefined: every scale 1), bound with it. */
  weights: BindWeights | undefined;
}

/** True when `m` is the identity to 1e-12 (then the core writes straight into the attributes). */
export function isIdentity(m: THREE.Matrix4): boolean {
  const e = m.elements;
  const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (let i = 0; i < 16; i++) if (Math.abs(e[i]! - id[i]!) > 1e-12) return false;
  return true;
}

/** Makes sure the attribute is a plain (non-interleaved, non-normalized) Float32 BufferAttribute. */
export function ensureFloat32(geometry: THREE.BufferGeometry, name: string): THREE.BufferAttribute | null {
  const attr = geometry.getAttribute(name) as THREE.BufferAttribute | THREE.InterleavedBufferAttribute | undefined;
  if (!attr) return null;
  if (attr instanceof THREE.BufferAttribute && attr.array instanceof Float32Array && !attr.normalized) return attr;
  const n = attr.count;
  const size = attr.itemSize;
  const out = new Float32Array(n * size);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < size; c++) out[i * size + c] = attr.getComponent(i, c);
  }
  const fresh = new THREE.BufferAttribute(out, size);
  geometry.setAttribute(name, fresh);
  return fresh;
}

/** Collects the meshes of a model in traversal order. */
export function collectMeshes(root: THREE.Object3D): THREE.Mesh[] {
  const meshes: THREE.Mesh[] = [];
  root.traverse((o) => {
    const m = o as THREE.Mesh;
    if (m.isMesh && m.geometry && m.geometry.getAttribute('position')) meshes.push(m);
  });
  return meshes;
}

/** Root-space positions/normals of `src` into mesh space (normals by the transpose of the 3x3, renormalised). */
export function writeLocal(m: BoundMesh, src: DeformTarget, dst: Float32Array, dstNormals: Float32Array | undefined): void {
  if (!m.toLocal) return;
  const v = new THREE.Vector3();
  const sp = src.positions;
  for (let i = 0; i < m.count; i++) v.fromArray(sp, 3 * i).applyMatrix4(m.toLocal).toArray(dst, 3 * i);
  if (dstNormals && src.normals && m.normalToLocal) {
    const sn = src.normals;
    for (let i = 0; i < m.count; i++) v.fromArray(sn, 3 * i).applyMatrix3(m.normalToLocal).normalize().toArray(dstNormals, 3 * i);
  }
}

/** Puts the model's own vertex colours back (or none), in place of the volume colours. */
export function showOwnColors(m: BoundMesh): void {
  if (m.ownColor) m.geometry.setAttribute('color', m.ownColor);
  else m.geometry.deleteAttribute('color');
}
