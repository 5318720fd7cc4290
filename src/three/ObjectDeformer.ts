import * as THREE from 'three';
import type { BindWeights, DeformTarget, Lattice } from '../core/index.js';
import { CpuDeformBackend, type BindHints, type DeformBackend } from './DeformBackend.js';
import { collectMeshes, ensureFloat32, isIdentity, showOwnColors, type BoundMesh } from './boundMesh.js';
import { DeformerWeights, giveWeights } from './deformerWeights.js';
import { withExportGeometry } from './exportGeometry.js';
import { CpuAttributeWriter, VOLUME_COLOR_NAME } from './writers/CpuAttributeWriter.js';
import type { DeformResult, MeshWriter, ShapeEvaluator } from './writers/MeshWriter.js';
import { ShaderShapeCache } from './writers/ShaderShapeCache.js';

export type { DeformResult } from './writers/MeshWriter.js';

/**
 * Binds every mesh under `root` to one lattice that lives in root's space. Each mesh's rest positions are
 * taken into root space through its matrices (relative to root); deformed positions and normals are written
 * back into the mesh's own local space, so hierarchy, transforms and materials stay as they are.
 *
 * The geometry's current position/normal attributes are taken as the REST shape at construction. With a CPU
 * backend they hold the deformed shape afterwards. With a backend that deforms in the vertex shader
 * (`backend.inShader`, GpuDeformBackend) they keep the rest shape: drags only send the lattice to the GPU,
 * and the CPU shape (for exports, `deformedPositionsInRoot`, anything that reads vertices) is evaluated by the
 * core on demand, at most once per edit (`settle`), into buffers of its own. Geometries shared between
 * meshes are cloned so each can deform on its own.
 */
export class ObjectDeformer {
  readonly root: THREE.Object3D;
  readonly backend: DeformBackend;
  private readonly meshes: BoundMesh[] = [];
  /** Where the deformation is written: the attributes (CPU backend) or the shader plus a CPU shape cache. */
  private readonly writer: MeshWriter;
  readonly vertexCount: number;
  /** True when the backend deforms in the vertex shader (see the class comment). */
  readonly inShader: boolean;
  private readonly weighting: DeformerWeights;
  /** The hints of the last bind (reused when weights make a mesh bind again). */
  private hints: readonly (BindHints | undefined)[] | undefined;

  constructor(root: THREE.Object3D, backend: DeformBackend = new CpuDeformBackend()) {
    this.root = root;
    this.backend = backend;
    this.inShader = backend.inShader === true;
    this.writer = this.inShader ? new ShaderShapeCache(this.meshes, backend.name) : new CpuAttributeWriter(this.meshes);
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
      const count = pos.count;
      const rel = new THREE.Matrix4().multiplyMatrices(rootInv, mesh.matrixWorld);
      const identity = isIdentity(rel);
      const share = this.writer.sharesRest(identity);
      const restPositions = share ? (pos.array as Float32Array) : new Float32Array(pos.array as Float32Array);
      const restNormals = nor ? (share ? (nor.array as Float32Array) : new Float32Array(nor.array as Float32Array)) : null;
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
      const { target, detJ } = this.writer.prepare(mesh, pos, nor, identity);
      const color = geometry.getAttribute('color');
      const ownColor = color && color.name !== VOLUME_COLOR_NAME ? color : null;
      this.meshes.push({
        mesh, geometry, count, toRoot: identity ? null : rel, toLocal, normalToLocal,
        restPositions, restNormals, binding: null, target, local: null, added: [], detJ, ownColor, volumeColor: null, weights: undefined,
      });
      total += count;
    }
    this.vertexCount = total;
    this.weighting = new DeformerWeights(total);
  }

  /**
   * Per-vertex weights (Blender's vertex group): one in [0, 1] per vertex of all meshes, in
   * restPositionsInRoot's order, copied; null = every weight 1. X' = X + w′·s·D with w′ = w or 1 − w
   * (setWeightStrength); w′·s ≤ 0 leaves a vertex at rest. Applied at once when bound (the shader
   * backend rewrites its weight attribute only; the CPU backend binds again and evaluates in full).
   */
  setWeights(weights: ArrayLike<number> | null): void { this.weighting.setWeights(weights); this.applyWeights(); }

  /** Weights, strength and invert at once (null: none), applied once: a stroke's end, an undo. */
  setWeighting(weights: BindWeights | null): void { this.weighting.take(weights); this.applyWeights(); }

  /** The strength s and invert flag (w′ = 1 − w; with weights only). Uniforms on the shader backend. */
  setWeightStrength(strength: number, invert = false): void { this.weighting.setStrength(strength, invert); this.applyWeights(); }

  /** The weights, strength and invert flag now in use (weights: the deformer's copy, read only; null = all 1). */
  get weights(): { weights: Float32Array | null; strength: number; invert: boolean } { return this.weighting.state(); }

  private applyWeights(): void {
    const lattice = giveWeights(this.meshes, this.weighting, this.writer, (l) => this.bind(l, this.hints));
    if (!lattice) return; // not bound yet: bind() takes them
    this.deform(lattice, true);
  }

  get meshCount(): number {
    return this.meshes.length;
  }

  /** Shader backend: CPU shapes evaluated so far (settle, settleWith), for the checks that none runs mid-drag. */
  get cpuShapeEvaluations(): number {
    return this.writer.cpuShapeEvaluations;
  }

  /**
   * (Re)binds every mesh to this lattice; needed whenever the lattice's frame, counts, bases or outside change.
   * `hints[i]`: work done ahead for mesh i (restPositionArrays order), passed to the backend.
   * `weights`: given, the deformer's weights become these first (as setWeighting, without its evaluation;
   * null: none); left out, the weights set last stay.
   */
  bind(lattice: Lattice, hints?: readonly (BindHints | undefined)[], weights?: BindWeights | null): void {
    if (weights !== undefined) { this.weighting.take(weights); this.weighting.hand(this.meshes); }
    this.hints = hints;
    // the old bindings go first: a later mesh's may read the first one's lattice data (BindHints.share)
    for (const m of this.meshes) { m.binding?.dispose(); m.binding = null; }
    for (const [i, m] of this.meshes.entries()) {
      // every mesh after the first reads the first one's lattice data: a drag step sends it once
      const share = i > 0 ? this.meshes[0]!.binding ?? undefined : undefined;
      m.binding = this.backend.bind(lattice, m.restPositions, m.restNormals ?? undefined, share ? { ...hints?.[i], share } : hints?.[i], m.weights);
      this.writer.attached(m);
    }
    this.writer.bound(lattice);
  }

  /**
   * What `mesh` should draw `material` (or an array of them) as: itself with a CPU backend, the binding's
   * patched copy with a shader backend. Whoever sets mesh.material after bind (the view style) goes
   * through here, or the mesh would draw its rest shape.
   */
  materialFor<M extends THREE.Material | THREE.Material[]>(mesh: THREE.Mesh, material: M): M {
    return this.writer.materialFor(mesh, material);
  }

  /** Whether the CPU shape is up to date (always with a CPU backend): reading it now costs no evaluation. */
  get cpuShapeCurrent(): boolean {
    return this.writer.cpuShapeCurrent;
  }

  /** Whether a `settleWith` is running (a reader that can wait for the CPU shape should). */
  get settlingOffThread(): boolean {
    return this.writer.settlingOffThread;
  }

  /**
   * Shader backend: evaluates the CPU shape (positions and normals, mesh and root space) by the core for the
   * lattice last told, unless it is already up to date; the edit path only marks it out of date, so this runs
   * at most once per edit and only when something reads vertices. Returns the ms spent (0 when nothing to do,
   * and always with a CPU backend, whose attributes are the CPU shape).
   */
  settle(): number {
    return this.writer.settle();
  }

  /**
   * `settle` with the full evaluation done by `evaluate` (the same numbers: e.g. the core on Web Workers,
   * latticework/web's WebParallelEvaluator), so a big model's first CPU shape does not block the page.
   * If the lattice moves while it runs, the shape stays out of date (the next `settle` redoes it). A call
   * while one runs waits for that one instead of evaluating again beside it.
   */
  settleWith(evaluate: ShapeEvaluator): Promise<void> {
    return this.writer.settleWith(evaluate);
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

  /**
   * Deformed positions of all meshes in root space: read back from the geometry attributes (CPU backend),
   * or the settled CPU shape (shader backend).
   */
  deformedPositionsInRoot(): Float32Array {
    const out = new Float32Array(3 * this.vertexCount);
    const v = new THREE.Vector3();
    let o = 0;
    this.settle();
    for (const m of this.meshes) {
      const arr = this.writer.shownPositions(m);
      if (!m.toRoot) out.set(arr, o);
      else for (let i = 0; i < m.count; i++) v.fromArray(arr, 3 * i).applyMatrix4(m.toRoot).toArray(out, o + 3 * i);
      o += 3 * m.count;
    }
    return out;
  }

  /**
   * The deformed shape's axis-aligned bounds in root space, [minX, minY, minZ, maxX, maxY, maxZ], scanned
   * where the positions are (no root-space copy of them, unlike deformedPositionsInRoot). Empty: ±Infinity.
   */
  deformedBoundsInRoot(out: number[] = new Array<number>(6)): number[] {
    this.settle();
    out[0] = out[1] = out[2] = Infinity;
    out[3] = out[4] = out[5] = -Infinity;
    for (const m of this.meshes) {
      const a = this.writer.shownPositions(m);
      const e = m.toRoot?.elements; // affine: no perspective divide
      for (let i = 0; i < 3 * m.count; i += 3) {
        let x = a[i]!, y = a[i + 1]!, z = a[i + 2]!;
        if (e) {
          const px = x, py = y, pz = z;
          x = e[0]! * px + e[4]! * py + e[8]! * pz + e[12]!;
          y = e[1]! * px + e[5]! * py + e[9]! * pz + e[13]!;
          z = e[2]! * px + e[6]! * py + e[10]! * pz + e[14]!;
        }
        if (x < out[0]!) out[0] = x;
        if (y < out[1]!) out[1] = y;
        if (z < out[2]!) out[2] = z;
        if (x > out[3]!) out[3] = x;
        if (y > out[4]!) out[4] = y;
        if (z > out[5]!) out[5] = z;
      }
    }
    return out;
  }

  /** Turns the det J colour attribute on or off (the caller chooses materials that show vertex colours). */
  setVolumeColors(on: boolean, range = 1): void {
    this.writer.setVolumeColors(on, range);
  }

  /**
   * Runs `work` (an export) with the geometries holding what an exporter should read: the model's own vertex
   * colours in place of the volume colours, and a full core evaluation of the lattice last told. With a CPU
   * backend that is one full evaluation into the attributes (drag steps update incrementally, which rounds
   * differently in the last bit); with a shader backend the settled CPU shape is swapped in for the rest
   * attributes and put back afterwards. So an export depends on the lattice only, not on the edits that
   * led to it, and both backends write the same bytes. `evaluated` (one root-space target per mesh, the
   * lattice last told, evaluated elsewhere from `exportInputs`, e.g. in a worker) replaces that evaluation:
   * it is swapped in for the work and nothing long runs here.
   */
  withExportGeometry<T>(work: () => Promise<T>, evaluated?: readonly DeformTarget[]): Promise<T> {
    return withExportGeometry(this.meshes, this.writer, work, evaluated);
  }

  /**
   * What a full evaluation for an export needs, to run it elsewhere (a worker): the lattice last told and
   * each mesh's rest positions and normals in root space (the arrays themselves: read, do not write).
   * Evaluate each with FfdBinding into root-space targets and hand them to `withExportGeometry`.
   */
  exportInputs(): { lattice: Lattice | null; meshes: { positions: Float32Array; normals: Float32Array | null; weights: BindWeights | undefined }[] } {
    return { lattice: this.writer.told, meshes: this.meshes.map((m) => ({ positions: m.restPositions, normals: m.restNormals, weights: m.weights })) };
  }

  /**
   * Brings every mesh up to date with the lattice. `full` forces a full evaluation (after bind);
   * otherwise the core's sync finds what moved (diffing every control point) and decides.
   */
  deform(lattice: Lattice, full = false): DeformResult {
    return this.writer.deform(lattice, full);
  }

  /**
   * The edit path: only the control points in `changed` moved since the last deform/update, as the caller
   * knows (a drag step, an undo), so nothing is diffed. Nothing listed, nothing done.
   */
  update(lattice: Lattice, changed: ArrayLike<number>): DeformResult {
    if (changed.length === 0) return { coreMs: 0, writeMs: 0, changed: 0 };
    return this.writer.update(lattice, changed);
  }

  /** Frees the bindings (the meshes and geometries belong to the caller). */
  dispose(): void {
    // the first mesh's binding last: the others may read its lattice data (BindHints.share)
    for (const m of [...this.meshes].reverse()) {
      showOwnColors(m);
      m.binding?.dispose();
      m.binding = null;
    }
    this.meshes.length = 0;
  }
}
