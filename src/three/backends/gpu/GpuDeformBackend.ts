import * as THREE from 'three';
import { dualRows, FfdBinding, FfdError, MAX_COUNT, shapeKey, type BindWeights, type DeformTarget, type Lattice, type Vec3 } from '../../../core/index.js';
import type { BindHints, DeformBackend, DeformBinding, ShaderDeformation } from '../../DeformBackend.js';
import { checkWeights } from '../../../core/evaluate/pointScale.js';
import { deformationGlsl, programKey, shapeOf, WEIGHT_ATTRIBUTE, weightingOf, type GpuLatticeShape } from './deformGlsl.js';
import { deformedBox, pointsBox } from './deformedBounds.js';
import { DisplacementTexture } from './DisplacementTexture.js';
import { encodeLocalCoordinates } from './localAttribute.js';
import { canPatch, LOCAL_ATTRIBUTE, patchMaterial, shadowMaterials, type FfdUniforms } from './materialPatcher.js';

/** What a renderer can do for the GPU backend. */
export interface GpuDeformSupport {
  ok: boolean;
  /** Why not, when ok is false. */
  reason?: string;
  /** Largest ny·nz the displacement texture can hold (its width): MAX_TEXTURE_SIZE. */
  maxTextureWidth: number;
}

/**
 * Whether `renderer` can run the GPU backend (for a lattice of `counts`, if given): WebGL2 (texelFetch of
 * an RGBA32F texture in the vertex stage is core WebGL2, no extension), at least one vertex texture unit,
 * and a texture as wide as ny·nz (64·64 = 4096; WebGL2 promises 2048, desktop GPUs and SwiftShader give
 * 8192 or more).
 */
export function gpuDeformSupport(renderer: THREE.WebGLRenderer, counts?: Vec3): GpuDeformSupport {
  const caps = renderer.capabilities as THREE.WebGLCapabilities & { isWebGL2?: boolean };
  const maxTextureWidth = caps.maxTextureSize;
  if (caps.isWebGL2 === false) return { ok: false, reason: 'needs WebGL2', maxTextureWidth };
  if (!(caps.maxVertexTextures > 0)) return { ok: false, reason: 'no texture units in the vertex stage', maxTextureWidth };
  if (counts && counts[1] * counts[2] > maxTextureWidth) {
    return { ok: false, reason: `ny·nz = ${counts[1] * counts[2]} exceeds MAX_TEXTURE_SIZE ${maxTextureWidth}`, maxTextureWidth };
  }
  return { ok: true, maxTextureWidth };
}

interface AttachedMesh {
  material: THREE.Material | THREE.Material[];
  customDepthMaterial: THREE.Material | undefined;
  customDistanceMaterial: THREE.Material | undefined;
  frustumCulled: boolean;
  patched: THREE.Material[];
}

/**
 * One mesh's rest points bound to one lattice shape, deformed in the vertex shader. Holds the encoded
 * local coordinates (12 bytes a vertex, uploaded once as the `ffdLocal` attribute), the displacement texture
 * (16 bytes a control point) and the uniforms every patched material of its meshes shares.
 */
class GpuDeformBinding implements DeformBinding, ShaderDeformation {
  readonly count: number;
  readonly shader: ShaderDeformation = this;
  readonly shape: GpuLatticeShape;
  /** The generated GLSL (the same text the agreement test compiles). */
  readonly glsl: string;
  readonly key: string;
  readonly uniforms: FfdUniforms;
  /** Encoded (s,t,u) per vertex; see localAttribute.ts. */
  readonly local: Float32Array;
  readonly displacements: DisplacementTexture;
  /** The binding whose displacement texture this one reads (BindHints.share), or null when it is its own. */
  private readonly source: GpuDeformBinding | null;
  /** How many control points the last sync found changed (what a binding sharing this texture reports). */
  private lastSync = 0;
  private readonly structure: string;
  private readonly rest: ArrayLike<number>;
  private readonly restNormals: ArrayLike<number> | undefined;
  private readonly restBox = new THREE.Box3();
  private readonly box = new THREE.Box3();
  private toLocal: THREE.Matrix4 | null = null;
  private cpu: FfdBinding | null = null;
  /** What the core binding (CPU shape) and the uniforms are made from; weights read at bind / setWeights. */
  private weights: BindWeights | undefined;
  /** 'vertex' weighting: w per vertex (before invert and strength), one attribute shared by the attached meshes. */
  private readonly weightAttribute: THREE.BufferAttribute | null;
  private readonly meshes = new Map<THREE.Mesh, AttachedMesh>();
  /** Patched copies by source material (attach's and material()'s), disposed on detach. */
  private readonly copies = new Map<THREE.Material, THREE.Material>();
  private disposed = false;

  constructor(lattice: Lattice, restPositions: ArrayLike<number>, restNormals: ArrayLike<number> | undefined, hints?: BindHints,
    weights?: BindWeights) {
    if (restPositions.length % 3 !== 0) throw new FfdError(`positions: length ${restPositions.length} is not a multiple of 3`);
    if (restNormals && restNormals.length !== restPositions.length) throw new FfdError(`normals: expected ${restPositions.length} numbers, got ${restNormals.length}`);
    this.count = restPositions.length / 3;
    checkWeights(this.count, weights); // the core's checks (count, range, strength), before anything is made
    this.shape = shapeOf(lattice, weightingOf(weights));
    this.key = programKey(this.shape);
    this.glsl = deformationGlsl(this.shape);
    this.structure = shapeKey(lattice);
    this.rest = restPositions;
    this.restNormals = restNormals;
    if (hints?.local && hints.local.length !== restPositions.length) throw new FfdError(`hints.local: expected ${restPositions.length} floats, got ${hints.local.length}`);
    this.local = hints?.local ?? encodeLocalCoordinates(new Float32Array(restPositions.length), lattice, restPositions);
    pointsBox(this.restBox, restPositions);
    // another mesh of the same lattice: its texture (and its uniform object) serve this one too
    const share = hints?.share;
    this.source = share instanceof GpuDeformBinding && !share.disposed && share.structure === this.structure ? share : null;
    this.displacements = this.source ? this.source.displacements : new DisplacementTexture(lattice.frame, lattice.counts, lattice.shape);
    const m = dualRows(lattice.frame);
    const [S, T, U] = lattice.frame.axes;
    this.uniforms = {
      ffdDisplacements: this.source ? this.source.uniforms.ffdDisplacements : { value: this.displacements.texture },
      ffdDual: { value: new THREE.Matrix3().set(m[0]!, m[1]!, m[2]!, m[3]!, m[4]!, m[5]!, m[6]!, m[7]!, m[8]!) },
      ffdToRoot: { value: new THREE.Matrix3() },
      ffdToLocal: { value: new THREE.Matrix3() },
      ffdVolumeOn: { value: false },
      ffdVolumeRange: { value: 1 },
      ffdStrength: { value: 1 },
      ffdInvertWeights: { value: false },
      ffdAxes: { value: new THREE.Matrix3().set(S[0], T[0], U[0], S[1], T[1], U[1], S[2], T[2], U[2]) },
      ffdFalloffDistance: { value: lattice.falloff?.distance ?? 1 },
    };
    this.weightAttribute = this.shape.weighting === 'vertex' ? new THREE.BufferAttribute(new Float32Array(this.count), 1) : null;
    this.applyWeights(weights);
    if (!this.source) this.displacements.setAll(lattice);
  }

  /**
   * New weights, strength or invert without binding again, when this binding's program can show them:
   * a 'vertex' program shows any (no weights = an attribute of ones), a 'strength' one any without
   * per-vertex weights, the plain one only c = 1. Strength and invert are uniforms; new weights rewrite
   * the one-float attribute only (no other upload). Returns false (and changes nothing): bind again.
   */
  setWeights(weights: BindWeights | undefined): boolean {
    this.live();
    checkWeights(this.count, weights);
    const want = weightingOf(weights), have = this.shape.weighting;
    if (want !== have && !(have === 'vertex' || (have === 'strength' && want === 'none'))) return false;
    this.applyWeights(weights);
    return true;
  }

  private applyWeights(weights: BindWeights | undefined): void {
    const attribute = this.weightAttribute;
    if (attribute) {
      // w lives in the attribute's array (a copy: the caller may go on changing its own, a brush)
      const w = attribute.array as Float32Array;
      if (weights?.weights) w.set(weights.weights); else w.fill(1);
      attribute.needsUpdate = true;
    }
    this.weights = weights && { ...weights, weights: weights.weights && (attribute ? attribute.array as Float32Array : Float32Array.from(weights.weights)) };
    this.uniforms.ffdStrength.value = weights?.strength ?? 1;
    // as the core (and Blender): invert applies to given weights only
    this.uniforms.ffdInvertWeights.value = !!weights?.weights && !!weights.invertWeights;
    this.cpu?.dispose();
    this.cpu = null;
    if (this.meshes.size > 0) this.updateBounds();
  }

  /** CPU evaluation by the core (the CPU backend's exact result), and the GPU brought up to date. */
  evaluate(lattice: Lattice, target: DeformTarget): void {
    this.check(lattice);
    this.cpu ??= FfdBinding.bind(lattice, this.rest, this.restNormals, this.weights);
    this.cpu.evaluate(lattice, target);
    if (!this.source) this.displacements.sync(lattice);
    this.updateBounds();
  }

  /** GPU only: sends the listed control points (a binding sharing another's texture: that one did); `target` is not written. */
  update(lattice: Lattice, changed: ArrayLike<number>, _target: DeformTarget): void {
    this.check(lattice);
    if (!this.source) this.displacements.update(lattice, changed);
    this.updateBounds();
  }

  /** GPU only: sends the control points that changed since the last call; `target` is not written. */
  sync(lattice: Lattice, _target: DeformTarget): number {
    this.check(lattice);
    const changed = this.source ? this.source.lastSync : this.displacements.sync(lattice);
    this.lastSync = changed;
    if (changed > 0) this.updateBounds();
    return changed;
  }

  attach(mesh: THREE.Mesh, toRoot: THREE.Matrix4 | null = null): void {
    this.live();
    const geometry = mesh.geometry;
    const pos = geometry.getAttribute('position');
    if (!pos || pos.count !== this.count) throw new FfdError(`attach: the mesh has ${pos ? pos.count : 0} vertices, the binding ${this.count}`);
    if (this.meshes.has(mesh)) this.detach(mesh);
    this.toLocal = toRoot ? toRoot.clone().invert() : null;
    if (toRoot) this.uniforms.ffdToRoot.value.setFromMatrix4(toRoot); else this.uniforms.ffdToRoot.value.identity();
    if (this.toLocal) this.uniforms.ffdToLocal.value.setFromMatrix4(this.toLocal); else this.uniforms.ffdToLocal.value.identity();
    geometry.setAttribute(LOCAL_ATTRIBUTE, new THREE.BufferAttribute(this.local, 3));
    if (this.weightAttribute) geometry.setAttribute(WEIGHT_ATTRIBUTE, this.weightAttribute);
    const patched: THREE.Material[] = [];
    const patch = (m: THREE.Material): THREE.Material => this.material(m);
    const shadows = shadowMaterials(this.glsl, this.key, this.uniforms);
    patched.push(shadows.depth, shadows.distance);
    this.meshes.set(mesh, {
      material: mesh.material, customDepthMaterial: mesh.customDepthMaterial, customDistanceMaterial: mesh.customDistanceMaterial,
      frustumCulled: mesh.frustumCulled, patched,
    });
    mesh.material = Array.isArray(mesh.material) ? mesh.material.map(patch) : patch(mesh.material);
    mesh.customDepthMaterial = shadows.depth;
    mesh.customDistanceMaterial = shadows.distance;
    // the bounds follow the lattice (updateBounds), so culling stays on and stays right
    mesh.frustumCulled = true;
    this.updateBounds();
  }

  detach(mesh: THREE.Mesh): void {
    const saved = this.meshes.get(mesh);
    if (!saved) return;
    this.meshes.delete(mesh);
    if (this.meshes.size === 0) {
      for (const m of this.copies.values()) m.dispose();
      this.copies.clear();
    }
    mesh.material = saved.material;
    mesh.customDepthMaterial = saved.customDepthMaterial;
    mesh.customDistanceMaterial = saved.customDistanceMaterial;
    mesh.frustumCulled = saved.frustumCulled;
    for (const m of saved.patched) m.dispose();
    mesh.geometry.deleteAttribute(LOCAL_ATTRIBUTE);
    if (this.weightAttribute) mesh.geometry.deleteAttribute(WEIGHT_ATTRIBUTE);
    mesh.geometry.computeBoundingBox();
    mesh.geometry.computeBoundingSphere();
  }

  /**
   * The patched copy of `source` this binding draws with (made on first request, the same object after;
   * disposed when the last mesh is detached). `source` itself when it cannot be patched (drawn undeformed).
   */
  material(source: THREE.Material): THREE.Material {
    this.live();
    if (!canPatch(source)) return source; // a raw shader has none of three's chunks to hook
    let copy = this.copies.get(source);
    if (!copy) {
      copy = patchMaterial(source, this.glsl, this.key, this.uniforms, 'surface');
      this.copies.set(source, copy);
    }
    return copy;
  }

  setVolumeColors(on: boolean, range = 1): void {
    this.uniforms.ffdVolumeOn.value = on;
    this.uniforms.ffdVolumeRange.value = range;
  }

  /** The deformed shape's bounds in the lattice's (root) space, as set on the attached geometries. */
  get bounds(): THREE.Box3 {
    return this.box;
  }

  dispose(): void {
    for (const mesh of [...this.meshes.keys()]) this.detach(mesh);
    for (const m of this.copies.values()) m.dispose();
    this.copies.clear();
    if (!this.source) this.displacements.dispose();
    this.cpu?.dispose();
    this.cpu = null;
    this.disposed = true;
  }

  private updateBounds(): void {
    // c = w′·s·φ ≤ max(s, 0): the moved points' displacements scale into [0, s]·D
    const reach = this.shape.weighting === 'none' ? 1 : Math.max(0, this.weights?.strength ?? 1);
    deformedBox(this.box, this.restBox, this.displacements.min, this.displacements.max, this.shape.basis, reach);
    for (const mesh of this.meshes.keys()) {
      const g = mesh.geometry;
      const box = (g.boundingBox ??= new THREE.Box3()).copy(this.box);
      if (this.toLocal) box.applyMatrix4(this.toLocal);
      const sphere = (g.boundingSphere ??= new THREE.Sphere());
      box.getBoundingSphere(sphere);
    }
  }

  private live(): void {
    if (this.disposed) throw new Error('DeformBinding used after dispose()');
  }

  private check(lattice: Lattice): void {
    this.live();
    if (shapeKey(lattice) !== this.structure) {
      throw new FfdError('binding: the lattice frame, counts, bases or outside mode changed since bind; bind again');
    }
  }
}

/**
 * The deformation in the vertex shader, behind the DeformBackend interface (see ShaderDeformation for what
 * differs from the CPU backend). Counts 2..64 on every axis (the format's range), any mix of bases, both
 * outside modes, per-vertex weights × strength (BindWeights, as the core); boxes, cylinders and spheres; see docs/gpu.md for the limits and the cost per vertex.
 */
export class GpuDeformBackend implements DeformBackend {
  readonly name = 'gpu';
  readonly inShader = true;

  /** `hints.local`: the encoded local coordinates computed ahead (a worker), taken instead of encoding here. */
  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>, hints?: BindHints, weights?: BindWeights): GpuDeformBinding {
    if (lattice.counts.some((n) => n > MAX_COUNT)) throw new FfdError(`counts: at most ${MAX_COUNT} per axis`);
    return new GpuDeformBinding(lattice, restPositions, restNormals, hints, weights);
  }
}

export type { GpuDeformBinding };
