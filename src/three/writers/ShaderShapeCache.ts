import type * as THREE from 'three';
import type { DeformTarget, Lattice } from '../../core/index.js';
import type { DeformBinding, ShaderDeformation } from '../DeformBackend.js';
import { writeLocal, type BoundMesh } from '../boundMesh.js';
import type { ExportSwaps } from '../exportSwaps.js';
import type { DeformResult, MeshWriter, ShapeEvaluator } from './MeshWriter.js';

/** What a shader binding's update/sync get as their target: they do not write it. */
const EMPTY_TARGET: DeformTarget = Object.freeze({ positions: new Float32Array(0) });

/**
 * The shader backend's writer: drags only send the lattice to the GPU and the attributes keep the rest
 * shape. The CPU shape (exports, picking, anything that reads vertices) is evaluated by the core on demand,
 * at most once per edit (`settle`, `settleWith`), into buffers of its own (made on the first settle).
 */
export class ShaderShapeCache implements MeshWriter {
  readonly inShader = true;
  told: Lattice | null = null;
  /** CPU shapes evaluated so far (settle, settleWith), for the checks that none runs mid-drag. */
  cpuShapeEvaluations = 0;
  /** Whether the CPU shape lags behind the lattice told. */
  private stale = true;
  /** Bumped whenever the lattice told changes (bind, a step that moved something): settleWith's guard. */
  private version = 0;
  /** The settleWith running now, if any. */
  private settling: Promise<void> | null = null;
  private colorsOn = false;
  private colorRange = 1;
  /** Patched copy -> the material it was made from (exports write the latter). */
  private readonly sources = new WeakMap<THREE.Material, THREE.Material>();

  constructor(private readonly meshes: readonly BoundMesh[], private readonly backendName: string) {}

  sharesRest(identity: boolean): boolean {
    // the shader path never writes the attributes: the rest shape in root space can be the attribute's own
    // array (24 bytes a vertex less at 10M vertices: 240 MB)
    return identity;
  }

  prepare(): { target: DeformTarget; detJ: Float32Array } {
    // targets are allocated on first settle; the shader computes its own det J; the binding keeps the bounds right
    return { target: { positions: new Float32Array(0) }, detJ: new Float32Array(0) };
  }

  attached(m: BoundMesh): void {
    const shader = this.shaderOf(m);
    const own = m.mesh.material;
    const before = new Set(Object.keys(m.geometry.attributes));
    shader.attach(m.mesh, m.toRoot);
    m.added = Object.keys(m.geometry.attributes).filter((name) => !before.has(name));
    this.materialFor(m.mesh, own); // records the copies attach made
    shader.setVolumeColors(this.colorsOn, this.colorRange);
  }

  bound(lattice: Lattice): void {
    this.told = lattice;
    this.stale = true;
    this.version++;
  }

  shownSources(m: BoundMesh): THREE.Material | THREE.Material[] {
    const source = (x: THREE.Material) => this.sources.get(x) ?? x;
    return Array.isArray(m.mesh.material) ? m.mesh.material.map(source) : source(m.mesh.material);
  }

  materialFor<M extends THREE.Material | THREE.Material[]>(mesh: THREE.Mesh, material: M): M {
    const m = this.meshes.find((x) => x.mesh === mesh);
    if (!m?.binding) return material;
    const shader = this.shaderOf(m);
    const copy = (x: THREE.Material) => {
      const c = shader.material(x);
      if (c !== x) this.sources.set(c, x);
      return c;
    };
    return (Array.isArray(material) ? material.map(copy) : copy(material)) as M;
  }

  get settlingOffThread(): boolean {
    return this.settling !== null;
  }

  get cpuShapeCurrent(): boolean {
    return !this.stale || !this.told;
  }

  settle(): number {
    if (!this.stale || !this.told) return 0;
    const t0 = performance.now();
    this.cpuShapeEvaluations++;
    for (const m of this.meshes) {
      if (!m.binding) throw new Error('ObjectDeformer.settle before bind()');
      const target = this.targetOf(m);
      m.binding.evaluate(this.told, target);
      this.toLocal(m);
    }
    this.stale = false;
    return performance.now() - t0;
  }

  settleWith(evaluate: ShapeEvaluator): Promise<void> {
    this.settling ??= this.evaluateWith(evaluate).finally(() => { this.settling = null; });
    return this.settling;
  }

  private async evaluateWith(evaluate: ShapeEvaluator): Promise<void> {
    if (!this.stale || !this.told) return;
    const lattice = this.told;
    const version = this.version;
    this.cpuShapeEvaluations++;
    for (const m of this.meshes) {
      await evaluate(lattice, m.restPositions, m.restNormals ?? undefined, this.targetOf(m), m.weights);
      if (this.version !== version) return;
      this.toLocal(m);
    }
    if (this.version === version && this.meshes.length > 0) this.stale = false;
  }

  /** The mesh's root-space CPU shape buffers (and its mesh-space copy), made on first use. */
  private targetOf(m: BoundMesh): DeformTarget {
    if (m.target.positions.length !== 3 * m.count) {
      const buffers = (): DeformTarget => ({
        positions: new Float32Array(3 * m.count), normals: m.restNormals ? new Float32Array(3 * m.count) : undefined,
      });
      m.target = buffers();
      m.local = m.toLocal ? buffers() : m.target;
    }
    return m.target;
  }

  private toLocal(m: BoundMesh): void {
    if (m.toLocal) writeLocal(m, m.target, m.local!.positions as Float32Array, m.local!.normals as Float32Array | undefined);
  }

  shownPositions(m: BoundMesh): Float32Array {
    return m.local!.positions as Float32Array;
  }

  setVolumeColors(on: boolean, range: number): void {
    this.colorsOn = on;
    this.colorRange = range;
    // det J and its colour come from the shader: no attribute, no vertexColors flag needed
    for (const m of this.meshes) if (m.binding) this.shaderOf(m).setVolumeColors(on, range);
  }

  deform(lattice: Lattice, full: boolean): DeformResult {
    // the GPU needs only the lattice (sync: the texels that differ); the CPU shape waits for settle()
    return this.step(full ? -1 : 0, lattice, (b) => b.sync(lattice, EMPTY_TARGET));
  }

  update(lattice: Lattice, changed: ArrayLike<number>): DeformResult {
    return this.step(changed.length, lattice, (b) => { b.update(lattice, changed, EMPTY_TARGET); return changed.length; });
  }

  beforeExport(evaluated: boolean): void {
    if (!evaluated) this.settle();
  }

  /** The materials the patched copies were made from (what the CPU backend's meshes hold), no added attributes. */
  exportSwaps(swaps: ExportSwaps, evaluated: boolean): void {
    const source = (x: THREE.Material) => this.sources.get(x) ?? x;
    for (const m of this.meshes) {
      swaps.setMaterial(m.mesh, Array.isArray(m.mesh.material) ? m.mesh.material.map(source) : source(m.mesh.material));
      for (const name of m.added) swaps.deleteAttribute(m.geometry, name);
      if (!m.local || evaluated) continue;
      swaps.setAttribute(m.geometry, 'position', m.local.positions);
      swaps.setAttribute(m.geometry, 'normal', m.local.normals);
    }
  }

  afterExport(): void {}

  /** One step per binding (only the lattice goes to the GPU); the CPU shape is now out of date. */
  private step(initial: number, lattice: Lattice, step: (binding: DeformBinding) => number): DeformResult {
    const t0 = performance.now();
    let changed = initial;
    let moved = false;
    for (const m of this.meshes) {
      if (!m.binding) throw new Error('ObjectDeformer.deform before bind()');
      const n = step(m.binding);
      if (initial >= 0) changed = Math.max(changed, n);
      if (n > 0) moved = true;
    }
    this.told = lattice;
    // a sync that found nothing to send leaves the settled CPU shape right (the first deform after bind)
    if (moved) {
      this.stale = true;
      this.version++;
    }
    return { coreMs: performance.now() - t0, writeMs: 0, changed };
  }

  private shaderOf(m: BoundMesh): ShaderDeformation {
    const shader = m.binding?.shader;
    if (!shader) throw new Error(`backend '${this.backendName}' says inShader but its binding has no shader hook`);
    return shader;
  }
}
