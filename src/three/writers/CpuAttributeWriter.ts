import * as THREE from 'three';
import type { DeformTarget, Lattice } from '../../core/index.js';
import type { DeformBinding } from '../DeformBackend.js';
import { showOwnColors, writeLocal, type BoundMesh } from '../boundMesh.js';
import type { ExportSwaps } from '../exportSwaps.js';
import { volumeColors } from '../volumeColors.js';
import type { DeformResult, MeshWriter, ShapeEvaluator } from './MeshWriter.js';

/** Name of the det J colour attribute, so it is never mistaken for the model's own colours. */
export const VOLUME_COLOR_NAME = 'latticework:volume';

/**
 * The CPU backend's writer: the core evaluates into the position/normal attributes (straight into them when
 * the mesh sits at the root's frame, else into root-space buffers taken to mesh space), and det J into a
 * colour attribute of its own while volume colours are on. The attributes are the CPU shape: nothing to settle.
 */
export class CpuAttributeWriter implements MeshWriter {
  readonly inShader = false;
  readonly cpuShapeCurrent = true;
  readonly settlingOffThread = false;
  readonly cpuShapeEvaluations = 0;
  told: Lattice | null = null;
  private colorsOn = false;
  private colorRange = 1;

  constructor(private readonly meshes: readonly BoundMesh[]) {}

  sharesRest(): boolean {
    return false; // the attributes are written: the rest shape needs its own copy
  }

  prepare(mesh: THREE.Mesh, pos: THREE.BufferAttribute, nor: THREE.BufferAttribute | null, identity: boolean): { target: DeformTarget; detJ: Float32Array } {
    // rewritten on every edit: hint the driver (takes effect before the first upload)
    pos.setUsage(THREE.DynamicDrawUsage);
    nor?.setUsage(THREE.DynamicDrawUsage);
    // bounds change with every edit: skip recomputing them
    mesh.frustumCulled = false;
    const count = pos.count;
    const target: DeformTarget = identity
      ? { positions: pos.array as Float32Array, normals: nor ? (nor.array as Float32Array) : undefined }
      : { positions: new Float32Array(3 * count), normals: nor ? new Float32Array(3 * count) : undefined };
    return { target, detJ: new Float32Array(count) };
  }

  attached(): void {}

  bound(lattice: Lattice): void {
    this.told = lattice;
  }

  shownSources(m: BoundMesh): THREE.Material | THREE.Material[] {
    return m.mesh.material;
  }

  materialFor<M extends THREE.Material | THREE.Material[]>(_mesh: THREE.Mesh, material: M): M {
    return material;
  }

  settle(): number {
    return 0;
  }

  async settleWith(_evaluate: ShapeEvaluator): Promise<void> {}

  shownPositions(m: BoundMesh): Float32Array {
    return (m.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array;
  }

  setVolumeColors(on: boolean, range: number): void {
    this.colorsOn = on;
    this.colorRange = range;
    for (const m of this.meshes) {
      m.target.detJ = on ? m.detJ : undefined;
      if (!on) showOwnColors(m);
    }
  }

  deform(lattice: Lattice, full: boolean): DeformResult {
    return this.run(full ? -1 : 0, lattice, (b, target) => {
      if (full) { b.evaluate(lattice, target); return -1; }
      return b.sync(lattice, target);
    });
  }

  update(lattice: Lattice, changed: ArrayLike<number>): DeformResult {
    return this.run(changed.length, lattice, (b, target) => {
      b.update(lattice, changed, target);
      return changed.length;
    });
  }

  /**
   * One full evaluation into the attributes: drag steps update incrementally, which rounds differently in
   * the last bit, so an export depends on the lattice only, not on the edits that led to it.
   */
  beforeExport(evaluated: boolean): void {
    if (!evaluated && this.told) this.deform(this.told, true);
  }

  exportSwaps(_swaps: ExportSwaps): void {}

  afterExport(): void {
    if (this.colorsOn) for (const m of this.meshes) if (m.volumeColor) m.geometry.setAttribute('color', m.volumeColor);
  }

  /** Runs the core step on every mesh, then writes back into mesh-local attributes and colours. */
  private run(initial: number, lattice: Lattice, core: (binding: DeformBinding, target: DeformTarget) => number): DeformResult {
    this.told = lattice;
    let coreMs = 0;
    let writeMs = 0;
    let changed = initial;
    for (const m of this.meshes) {
      if (!m.binding) throw new Error('ObjectDeformer.deform before bind()');
      const t0 = performance.now();
      changed = Math.max(changed, core(m.binding, m.target));
      const t1 = performance.now();
      coreMs += t1 - t0;
      const pos = m.geometry.getAttribute('position') as THREE.BufferAttribute;
      const nor = m.geometry.getAttribute('normal') as THREE.BufferAttribute | undefined;
      writeLocal(m, m.target, pos.array as Float32Array, nor ? (nor.array as Float32Array) : undefined);
      pos.needsUpdate = true;
      if (nor) nor.needsUpdate = true;
      if (this.colorsOn) this.writeColors(m);
      writeMs += performance.now() - t1;
    }
    return { coreMs, writeMs, changed };
  }

  /** det J colours in a separate attribute: the model's own colours (a PLY's, say) are kept for export and "off". */
  private writeColors(m: BoundMesh): void {
    if (!m.volumeColor) {
      m.volumeColor = new THREE.BufferAttribute(new Float32Array(3 * m.count), 3);
      m.volumeColor.name = VOLUME_COLOR_NAME;
    }
    const col = m.volumeColor;
    if (m.geometry.getAttribute('color') !== col) m.geometry.setAttribute('color', col);
    volumeColors(m.detJ, col.array as Float32Array, this.colorRange);
    col.needsUpdate = true;
  }
}
