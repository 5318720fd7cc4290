import * as THREE from 'three';
import type { DeformTarget, Lattice } from '../core/index.js';
import { CpuDeformBackend, type BindHints, type DeformBackend, type DeformBinding, type ShaderDeformation } from './DeformBackend.js';
import { volumeColors } from './volumeColors.js';
import { collectMeshes, ensureFloat32, isIdentity, type BoundMesh } from './boundMesh.js';

/** Name of the det J colour attribute, so it is never mistaken for the model's own colours. */
const VOLUME_COLOR_NAME = 'latticework:volume';

export interface DeformResult {
  /** ms spent in the core (binding.sync / evaluate), summed over meshes. */
  coreMs: number;
  /** ms spent writing back into mesh-local attributes and colours. */
  writeMs: number;
  /** control points that changed (max over meshes), or -1 for a full evaluation. */
  changed: number;
}

/** What a shader binding's update/sync get as their target: they do not write it. */
const EMPTY_TARGET: DeformTarget = Object.freeze({ positions: new Float32Array(0) });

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
  private colorsOn = false;
  private colorRange = 1;
  /** The lattice last told (bind/deform/update), and (shader backend) whether the CPU shape lags behind it. */
  private told: Lattice | null = null;
  private stale = true;
  /** The settleWith running now, if any. */
  private settling: Promise<void> | null = null;
  /** Shader backend: CPU shapes evaluated so far (settle, settleWith), for the checks that none runs mid-drag. */
  cpuShapeEvaluations = 0;
  /** Bumped whenever the lattice told changes (bind, a step that moved something): settleWith's guard. */
  private version = 0;
  /** Shader backend: patched copy -> the material it was made from (exports write the latter). */
  private readonly sources = new WeakMap<THREE.Material, THREE.Material>();
  readonly vertexCount: number;
  /** True when the backend deforms in the vertex shader (see the class comment). */
  readonly inShader: boolean;

  constructor(root: THREE.Object3D, backend: DeformBackend = new CpuDeformBackend()) {
    this.root = root;
    this.backend = backend;
    const inShader = backend.inShader === true;
    this.inShader = inShader;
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
      if (!inShader) {
        // rewritten on every edit: hint the driver (takes effect before the first upload)
        pos.setUsage(THREE.DynamicDrawUsage);
        nor?.setUsage(THREE.DynamicDrawUsage);
      }
      const count = pos.count;
      const rel = new THREE.Matrix4().multiplyMatrices(rootInv, mesh.matrixWorld);
      const identity = isIdentity(rel);
      // the shader path never writes the attributes: the rest shape in root space can be the attribute's own
      // array (24 bytes a vertex less at 10M vertices: 240 MB)
      const share = inShader && identity;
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
      const target: DeformTarget = inShader
        ? { positions: new Float32Array(0) } // allocated on first settle
        : identity
          ? { positions: pos.array as Float32Array, normals: nor ? (nor.array as Float32Array) : undefined }
          : { positions: new Float32Array(3 * count), normals: nor ? new Float32Array(3 * count) : undefined };
      const detJ = new Float32Array(inShader ? 0 : count); // the shader computes its own det J
      const color = geometry.getAttribute('color');
      const ownColor = color && color.name !== VOLUME_COLOR_NAME ? color : null;
      // bounds change with every edit: skip recomputing them (the shader binding keeps them right instead)
      if (!inShader) mesh.frustumCulled = false;
      this.meshes.push({
        mesh, geometry, count, toRoot: identity ? null : rel, toLocal, normalToLocal,
        restPositions, restNormals, binding: null, target, local: null, added: [], detJ, ownColor, volumeColor: null,
      });
      total += count;
    }
    this.vertexCount = total;
  }

  get meshCount(): number {
    return this.meshes.length;
  }

  /**
   * (Re)binds every mesh to this lattice; needed whenever the lattice's frame, counts, bases or outside change.
   * `hints[i]`: work done ahead for mesh i (restPositionArrays order), passed to the backend.
   */
  bind(lattice: Lattice, hints?: readonly (BindHints | undefined)[]): void {
    for (const [i, m] of this.meshes.entries()) {
      m.binding?.dispose();
      m.binding = this.backend.bind(lattice, m.restPositions, m.restNormals ?? undefined, hints?.[i]);
      if (this.inShader) {
        const shader = this.shaderOf(m);
        const own = m.mesh.material;
        const before = new Set(Object.keys(m.geometry.attributes));
        shader.attach(m.mesh, m.toRoot);
        m.added = Object.keys(m.geometry.attributes).filter((name) => !before.has(name));
        this.materialFor(m.mesh, own); // records the copies attach made
        shader.setVolumeColors(this.colorsOn, this.colorRange);
      }
    }
    this.told = lattice;
    this.stale = true;
    this.version++;
  }

  /**
   * What `mesh` should draw `material` (or an array of them) as: itself with a CPU backend, the binding's
   * patched copy with a shader backend. Whoever sets mesh.material after bind (the view style) goes
   * through here, or the mesh would draw its rest shape.
   */
  materialFor<M extends THREE.Material | THREE.Material[]>(mesh: THREE.Mesh, material: M): M {
    if (!this.inShader) return material;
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

  /** Whether the CPU shape is up to date (always with a CPU backend): reading it now costs no evaluation. */
  get cpuShapeCurrent(): boolean {
    return !this.inShader || !this.stale || !this.told;
  }

  /** Whether a `settleWith` is running (a reader that can wait for the CPU shape should). */
  get settlingOffThread(): boolean {
    return this.settling !== null;
  }

  /**
   * Shader backend: evaluates the CPU shape (positions and normals, mesh and root space) by the core for the
   * lattice last told, unless it is already up to date; the edit path only marks it out of date, so this runs
   * at most once per edit and only when something reads vertices. Returns the ms spent (0 when nothing to do,
   * and always with a CPU backend, whose attributes are the CPU shape).
   */
  settle(): number {
    if (!this.inShader || !this.stale || !this.told) return 0;
    const t0 = performance.now();
    this.cpuShapeEvaluations++;
    for (const m of this.meshes) {
      if (!m.binding) throw new Error('ObjectDeformer.settle before bind()');
      if (m.target.positions.length !== 3 * m.count) {
        m.target = { positions: new Float32Array(3 * m.count), normals: m.restNormals ? new Float32Array(3 * m.count) : undefined };
        m.local = m.toLocal
          ? { positions: new Float32Array(3 * m.count), normals: m.restNormals ? new Float32Array(3 * m.count) : undefined }
          : m.target;
      }
      m.binding.evaluate(this.told, m.target);
      if (m.toLocal) this.writeLocal(m, m.target, m.local!.positions as Float32Array, m.local!.normals as Float32Array | undefined);
    }
    this.stale = false;
    return performance.now() - t0;
  }

  /**
   * `settle` with the full evaluation done by `evaluate` (the same numbers: e.g. the core on Web Workers,
   * latticework/web's WebParallelEvaluator), so a big model's first CPU shape does not block the page.
   * If the lattice moves while it runs, the shape stays out of date (the next `settle` redoes it). A call
   * while one runs waits for that one instead of evaluating again beside it.
   */
  settleWith(evaluate: (lattice: Lattice, positions: Float32Array, normals: Float32Array | undefined, target: DeformTarget) => Promise<void>): Promise<void> {
    this.settling ??= this.evaluateWith(evaluate).finally(() => { this.settling = null; });
    return this.settling;
  }

  private async evaluateWith(evaluate: (lattice: Lattice, positions: Float32Array, normals: Float32Array | undefined, target: DeformTarget) => Promise<void>): Promise<void> {
    if (!this.inShader || !this.stale || !this.told) return;
    const lattice = this.told;
    const version = this.version;
    this.cpuShapeEvaluations++;
    for (const m of this.meshes) {
      if (m.target.positions.length !== 3 * m.count) {
        m.target = { positions: new Float32Array(3 * m.count), normals: m.restNormals ? new Float32Array(3 * m.count) : undefined };
        m.local = m.toLocal
          ? { positions: new Float32Array(3 * m.count), normals: m.restNormals ? new Float32Array(3 * m.count) : undefined }
          : m.target;
      }
      await evaluate(lattice, m.restPositions, m.restNormals ?? undefined, m.target);
      if (this.version !== version) return;
      if (m.toLocal) this.writeLocal(m, m.target, m.local!.positions as Float32Array, m.local!.normals as Float32Array | undefined);
    }
    if (this.version === version && this.meshes.length > 0) this.stale = false;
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
      const arr = this.shownPositions(m);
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
      const a = this.shownPositions(m);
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

  /** The deformed shape in mesh space as the mesh holds it: the settled CPU copy with a shader backend. */
  private shownPositions(m: BoundMesh): Float32Array {
    return this.inShader ? (m.local!.positions as Float32Array)
      : (m.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array;
  }

  /** Turns the det J colour attribute on or off (the caller chooses materials that show vertex colours). */
  setVolumeColors(on: boolean, range = 1): void {
    this.colorsOn = on;
    this.colorRange = range;
    if (this.inShader) {
      // det J and its colour come from the shader: no attribute, no vertexColors flag needed
      for (const m of this.meshes) if (m.binding) this.shaderOf(m).setVolumeColors(on, range);
      return;
    }
    for (const m of this.meshes) {
      m.target.detJ = on ? m.detJ : undefined;
      if (!on) this.showOwnColors(m);
    }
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
  async withExportGeometry<T>(work: () => Promise<T>, evaluated?: readonly DeformTarget[]): Promise<T> {
    if (evaluated && evaluated.length !== this.meshes.length) {
      throw new RangeError(`withExportGeometry: ${evaluated.length} evaluated targets for ${this.meshes.length} meshes`);
    }
    if (!evaluated && !this.inShader && this.told) this.deform(this.told, true);
    for (const m of this.meshes) this.showOwnColors(m);
    const swapped: { geometry: THREE.BufferGeometry; name: string; attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute }[] = [];
    const drawn: { mesh: THREE.Mesh; material: THREE.Material | THREE.Material[] }[] = [];
    if (evaluated) {
      // a full evaluation made elsewhere (a worker, exportInputs): swapped in for the work, put back after
      this.meshes.forEach((m, i) => {
        const e = evaluated[i]!;
        const local = m.toLocal
          ? { positions: new Float32Array(3 * m.count), normals: e.normals && m.restNormals ? new Float32Array(3 * m.count) : undefined }
          : e;
        if (m.toLocal) this.writeLocal(m, e, local.positions as Float32Array, local.normals as Float32Array | undefined);
        for (const [name, array] of [['position', local.positions], ['normal', local.normals]] as const) {
          const attribute = m.geometry.getAttribute(name);
          if (!attribute || !array) continue;
          swapped.push({ geometry: m.geometry, name, attribute });
          m.geometry.setAttribute(name, new THREE.BufferAttribute(array as Float32Array, 3));
        }
      });
    }
    if (this.inShader) {
      if (!evaluated) this.settle();
      const source = (x: THREE.Material) => this.sources.get(x) ?? x;
      for (const m of this.meshes) {
        // the materials the patched copies were made from: what the CPU backend's meshes hold
        drawn.push({ mesh: m.mesh, material: m.mesh.material });
        m.mesh.material = Array.isArray(m.mesh.material) ? m.mesh.material.map(source) : source(m.mesh.material);
        for (const name of m.added) {
          const attribute = m.geometry.getAttribute(name);
          if (!attribute) continue;
          swapped.push({ geometry: m.geometry, name, attribute });
          m.geometry.deleteAttribute(name);
        }
        if (!m.local || evaluated) continue;
        for (const [name, array] of [['position', m.local.positions], ['normal', m.local.normals]] as const) {
          const attribute = m.geometry.getAttribute(name);
          if (!attribute || !array) continue;
          swapped.push({ geometry: m.geometry, name, attribute });
          m.geometry.setAttribute(name, new THREE.BufferAttribute(array as Float32Array, 3));
        }
      }
    }
    try {
      return await work();
    } finally {
      for (const s of swapped) s.geometry.setAttribute(s.name, s.attribute);
      for (const d of drawn) d.mesh.material = d.material;
      if (this.colorsOn && !this.inShader) for (const m of this.meshes) if (m.volumeColor) m.geometry.setAttribute('color', m.volumeColor);
    }
  }

  /**
   * What a full evaluation for an export needs, to run it elsewhere (a worker): the lattice last told and
   * each mesh's rest positions and normals in root space (the arrays themselves: read, do not write).
   * Evaluate each with FfdBinding into root-space targets and hand them to `withExportGeometry`.
   */
  exportInputs(): { lattice: Lattice | null; meshes: { positions: Float32Array; normals: Float32Array | null }[] } {
    return { lattice: this.told, meshes: this.meshes.map((m) => ({ positions: m.restPositions, normals: m.restNormals })) };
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
    if (this.inShader) {
      // the GPU needs only the lattice (sync: the texels that differ); the CPU shape waits for settle()
      return this.runInShader(full ? -1 : 0, lattice, (b) => b.sync(lattice, EMPTY_TARGET));
    }
    return this.run(full ? -1 : 0, lattice, (b, target) => {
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
    if (this.inShader) {
      return this.runInShader(changed.length, lattice, (b) => { b.update(lattice, changed, EMPTY_TARGET); return changed.length; });
    }
    return this.run(changed.length, lattice, (b, target) => {
      b.update(lattice, changed, target);
      return changed.length;
    });
  }

  /** Shader backend: one step per binding (only the lattice goes to the GPU); the CPU shape is now out of date. */
  private runInShader(initial: number, lattice: Lattice, step: (binding: DeformBinding) => number): DeformResult {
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
    if (!shader) throw new Error(`backend '${this.backend.name}' says inShader but its binding has no shader hook`);
    return shader;
  }

  /** Root-space positions/normals of `src` into mesh space (normals by the transpose of the 3x3, renormalised). */
  private writeLocal(m: BoundMesh, src: DeformTarget, dst: Float32Array, dstNormals: Float32Array | undefined): void {
    if (!m.toLocal) return;
    const v = new THREE.Vector3();
    const sp = src.positions;
    for (let i = 0; i < m.count; i++) v.fromArray(sp, 3 * i).applyMatrix4(m.toLocal).toArray(dst, 3 * i);
    if (dstNormals && src.normals && m.normalToLocal) {
      const sn = src.normals;
      for (let i = 0; i < m.count; i++) v.fromArray(sn, 3 * i).applyMatrix3(m.normalToLocal).normalize().toArray(dstNormals, 3 * i);
    }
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
      this.writeLocal(m, m.target, pos.array as Float32Array, nor ? (nor.array as Float32Array) : undefined);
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
