import * as THREE from 'three';
import type { DeformTarget, Lattice } from '../core/index.js';
import { CpuDeformBackend, type DeformBackend, type DeformBinding } from './DeformBackend.js';
import { volumeColors } from './volumeColors.js';

/** Name of the det J colour attribute, so it is never mistaken for the model's own colours. */
const VOLUME_COLOR_NAME = 'latticework:volume';

/** One mesh of the model, bound to the lattice in the model root's space. */
interface BoundMesh {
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
  target: DeformTarget; // root space buffers (the attribute arrays themselves when toRoot is null)
  detJ: Float32Array;
  /** The model's own vertex colours (or null), put back whenever the volume colours are off. */
  ownColor: THREE.BufferAttribute | THREE.InterleavedBufferAttribute | null;
  /** The det J colours, shown in place of ownColor while volume colours are on. */
  volumeColor: THREE.BufferAttribute | null;
}

export interface DeformResult {
  /** ms spent in the core (binding.sync / evaluate), summed over meshes. */
  coreMs: number;
  /** ms spent writing back into mesh-local attributes and colours. */
  writeMs: number;
  /** control points that changed (max over meshes), or -1 for a full evaluation. */
  changed: number;
}

function isIdentity(m: THREE.Matrix4): boolean {
  const e = m.elements;
  const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  for (let i = 0; i < 16; i++) if (Math.abs(e[i]! - id[i]!) > 1e-12) return false;
  return true;
}

/** Makes sure the attribute is a plain (non-interleaved, non-normalized) Float32 BufferAttribute. */
function ensureFloat32(geometry: THREE.BufferGeometry, name: string): THREE.BufferAttribute | null {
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

/**
 * Binds every mesh under `root` to one lattice that lives in root's space. Each mesh's rest positions are
 * taken into root space through its matrices (relative to root); deformed positions and normals are written
 * back into the mesh's own local space, so hierarchy, transforms and materials stay as they are.
 *
 * The geometry's current position/normal attributes are taken as the REST shape at construction; afterwards
 * they hold the deformed shape. Geometries shared between meshes are cloned so each can deform on its own.
 */
export class ObjectDeformer {
  readonly root: THREE.Object3D;
  readonly backend: DeformBackend;
  private readonly meshes: BoundMesh[] = [];
  private colorsOn = false;
  private colorRange = 1;
  readonly vertexCount: number;

  constructor(root: THREE.Object3D, backend: DeformBackend = new CpuDeformBackend()) {
    this.root = root;
    this.backend = backend;
    root.updateMatrixWorld(true);
    const rootInv = root.matrixWorld.clone().invert();
    const seen = new Set<THREE.BufferGeometry>();
    let total = 0;
    for (const mesh of collectMeshes(root)) {
      if (seen.has(mesh.geometry)) mesh.geometry = mesh.geometry.clone();
      const geometry = mesh.geometry;
      seen.add(geometry);
      const pos = ensureFloat32(geometry, 'position')!;
      if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
      const nor = ensureFloat32(geometry, 'normal');
      // rewritten on every edit: hint the driver (takes effect before the first upload)
      pos.setUsage(THREE.DynamicDrawUsage);
      nor?.setUsage(THREE.DynamicDrawUsage);
      const count = pos.count;
      const rel = new THREE.Matrix4().multiplyMatrices(rootInv, mesh.matrixWorld);
      const identity = isIdentity(rel);
      const restPositions = new Float32Array(pos.array as Float32Array);
      const restNormals = nor ? new Float32Array(nor.array as Float32Array) : null;
      let toLocal: THREE.Matrix4 | null = null;
      let normalToLocal: THREE.Matrix3 | null = null;
      if (!identity) {
        const v = new THREE.Vector3();
        for (let i = 0; i < count; i++) {
          v.fromArray(restPositions, 3 * i).applyMatrix4(rel).toArray(restPositions, 3 * i);
        }
        if (restNormals) {
          const nm = new THREE.Matrix3().getNormalMatrix(rel);
          for (let i = 0; i < count; i++) {
            v.fromArray(restNormals, 3 * i).applyMatrix3(nm).normalize().toArray(restNormals, 3 * i);
          }
        }
        toLocal = rel.clone().invert();
        normalToLocal = new THREE.Matrix3().setFromMatrix4(rel).transpose();
      }
      const target: DeformTarget = identity
        ? { positions: pos.array as Float32Array, normals: nor ? (nor.array as Float32Array) : undefined }
        : { positions: new Float32Array(3 * count), normals: nor ? new Float32Array(3 * count) : undefined };
      const detJ = new Float32Array(count);
      const color = geometry.getAttribute('color');
      const ownColor = color && color.name !== VOLUME_COLOR_NAME ? color : null;
      mesh.frustumCulled = false; // bounds change with every edit; skip recomputing them
      this.meshes.push({
        mesh, geometry, count, toRoot: identity ? null : rel, toLocal, normalToLocal,
        restPositions, restNormals, binding: null, target, detJ, ownColor, volumeColor: null,
      });
      total += count;
    }
    this.vertexCount = total;
  }

  get meshCount(): number {
    return this.meshes.length;
  }

  /** (Re)binds every mesh to this lattice; needed whenever the lattice's frame, counts, bases or outside change. */
  bind(lattice: Lattice): void {
    for (const m of this.meshes) {
      m.binding?.dispose();
      m.binding = this.backend.bind(lattice, m.restPositions, m.restNormals ?? undefined);
    }
  }

  /** Rest positions of all meshes in root space, concatenated in traversal order. */
  restPositionsInRoot(): Float32Array {
    const out = new Float32Array(3 * this.vertexCount);
    let o = 0;
    for (const m of this.meshes) {
      out.set(m.restPositions, o);
      o += m.restPositions.length;
    }
    return out;
  }

  /** Per-mesh rest positions in root space (for expected-value checks). */
  restPositionArrays(): Float32Array[] {
    return this.meshes.map((m) => m.restPositions);
  }

  /** Deformed positions of all meshes in root space, read back from the geometry attributes. */
  deformedPositionsInRoot(): Float32Array {
    const out = new Float32Array(3 * this.vertexCount);
    const v = new THREE.Vector3();
    let o = 0;
    for (const m of this.meshes) {
      const arr = (m.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array;
      if (!m.toRoot) out.set(arr, o);
      else for (let i = 0; i < m.count; i++) v.fromArray(arr, 3 * i).applyMatrix4(m.toRoot).toArray(out, o + 3 * i);
      o += 3 * m.count;
    }
    return out;
  }

  /** Turns the det J colour attribute on or off (the caller chooses materials that show vertex colours). */
  setVolumeColors(on: boolean, range = 1): void {
    this.colorsOn = on;
    this.colorRange = range;
    for (const m of this.meshes) {
      m.target.detJ = on ? m.detJ : undefined;
      if (!on) this.showOwnColors(m);
    }
  }

  /** Runs `work` (an export) with the model's own vertex colours in place of the volume colours. */
  async withOwnColors<T>(work: () => Promise<T>): Promise<T> {
    for (const m of this.meshes) this.showOwnColors(m);
    try {
      return await work();
    } finally {
      if (this.colorsOn) for (const m of this.meshes) if (m.volumeColor) m.geometry.setAttribute('color', m.volumeColor);
    }
  }

  private showOwnColors(m: BoundMesh): void {
    if (m.ownColor) m.geometry.setAttribute('color', m.ownColor);
    else m.geometry.deleteAttribute('color');
  }

  /**
   * Brings every mesh up to date with the lattice. `full` forces a full evaluation (after bind);
   * otherwise the core's sync finds what moved (diffing every control point) and decides.
   */
  deform(lattice: Lattice, full = false): DeformResult {
    return this.run(full ? -1 : 0, (b, target) => {
      if (full) { b.evaluate(lattice, target); return -1; }
      return b.sync(lattice, target);
    });
  }

  /**
   * The edit path: only the control points in `changed` moved since the last deform/update, as the caller
   * knows (a drag step, an undo), so nothing is diffed. Nothing listed, nothing done.
   */
  update(lattice: Lattice, changed: ArrayLike<number>): DeformResult {
    if (changed.length === 0) return { coreMs: 0, writeMs: 0, changed: 0 };
    return this.run(changed.length, (b, target) => {
      b.update(lattice, changed, target);
      return changed.length;
    });
  }

  /** Runs the core step on every mesh, then writes back into mesh-local attributes and colours. */
  private run(initial: number, core: (binding: DeformBinding, target: DeformTarget) => number): DeformResult {
    let coreMs = 0;
    let writeMs = 0;
    let changed = initial;
    const v = new THREE.Vector3();
    for (const m of this.meshes) {
      if (!m.binding) throw new Error('ObjectDeformer.deform before bind()');
      const t0 = performance.now();
      changed = Math.max(changed, core(m.binding, m.target));
      const t1 = performance.now();
      coreMs += t1 - t0;
      const pos = m.geometry.getAttribute('position') as THREE.BufferAttribute;
      const nor = m.geometry.getAttribute('normal') as THREE.BufferAttribute | undefined;
      if (m.toLocal) {
        const src = m.target.positions;
        const dst = pos.array as Float32Array;
        for (let i = 0; i < m.count; i++) v.fromArray(src, 3 * i).applyMatrix4(m.toLocal).toArray(dst, 3 * i);
        if (nor && m.target.normals && m.normalToLocal) {
          const sn = m.target.normals;
          const dn = nor.array as Float32Array;
          for (let i = 0; i < m.count; i++) {
            v.fromArray(sn, 3 * i).applyMatrix3(m.normalToLocal).normalize().toArray(dn, 3 * i);
          }
        }
      }
      pos.needsUpdate = true;
      if (nor) nor.needsUpdate = true;
      if (this.colorsOn) {
        // a separate attribute: the model's own colours (a PLY's, say) are kept for export and for "off"
        if (!m.volumeColor) {
          m.volumeColor = new THREE.BufferAttribute(new Float32Array(3 * m.count), 3);
          m.volumeColor.name = VOLUME_COLOR_NAME;
        }
        const col = m.volumeColor;
        if (m.geometry.getAttribute('color') !== col) m.geometry.setAttribute('color', col);
        volumeColors(m.detJ, col.array as Float32Array, this.colorRange);
        col.needsUpdate = true;
      }
      writeMs += performance.now() - t1;
    }
    return { coreMs, writeMs, changed };
  }

  /** Frees the bindings (the meshes and geometries belong to the caller). */
  dispose(): void {
    for (const m of this.meshes) {
      this.showOwnColors(m);
      m.binding?.dispose();
      m.binding = null;
    }
    this.meshes.length = 0;
  }
}
