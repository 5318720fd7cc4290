import type * as THREE from 'three';
import { FfdBinding, type BindWeights, type DeformTarget, type Lattice } from '../core/index.js';

/**
 * What a binding that deforms in the vertex shader (GpuDeformBackend's) offers beside DeformBinding. On such
 * a binding `update`/`sync` only send the lattice to the GPU and leave the target untouched; `evaluate`
 * still fills the target, on the CPU through the core, for whatever needs positions (export, picking,
 * subdivision, fitting) once an edit ends.
 */
export interface ShaderDeformation {
  /**
   * Makes `mesh` (the one whose rest positions were bound) draw deformed: adds the local-coordinate attribute,
   * replaces its materials with patched copies, sets its shadow materials and keeps its bounds around the
   * deformed shape. `toRoot`: mesh space to the lattice's space (ObjectDeformer's toRoot; null = identity).
   */
  attach(mesh: THREE.Mesh, toRoot?: THREE.Matrix4 | null): void;
  /** Puts the mesh's own materials, shadow materials and bounds back. */
  detach(mesh: THREE.Mesh): void;
  /**
   * The patched copy of `source` that draws this binding's deformation (the same object on every call;
   * `source` itself for materials that cannot be patched). For whoever sets the mesh's material after
   * attach (the editor's view style: x-ray, wireframe, the volume-colour material).
   */
  material(source: THREE.Material): THREE.Material;
  /** Volume colours from det J in the shader, in place of vertex colours (as volumeColors.ts). */
  setVolumeColors(on: boolean, range?: number): void;
}

/**
 * Where the deformation runs. The editor talks to this interface only, so a GPU path (vertex shader or
 * compute) can replace the CPU one later without touching the app. A binding is tied to the lattice's
 * frame, counts, bases and outside mode; after changing any of those, bind again.
 */
export interface DeformBinding {
  readonly count: number;
  /** Full evaluation into the target. */
  evaluate(lattice: Lattice, target: DeformTarget): void;
  /** Only `changed` control points moved since the last evaluate/update into this target. */
  update(lattice: Lattice, changed: ArrayLike<number>, target: DeformTarget): void;
  /** Finds what changed since the last call and does the cheapest correct thing; returns how many points changed. */
  sync(lattice: Lattice, target: DeformTarget): number;
  dispose(): void;
  /**
   * New weights × strength (BindWeights) without binding again, where the binding can (the GPU one: uniforms
   * and the weight attribute). False, or absent: bind again with them. Evaluate again after either.
   */
  setWeights?(weights: BindWeights | undefined): boolean;
  /** Present when the deformation runs in the vertex shader (then update/sync do not write the target). */
  readonly shader?: ShaderDeformation;
}

/** Work done ahead (e.g. in a worker) that a backend may take instead of computing it in `bind`. */
export interface BindHints {
  /** GPU backend: `encodeLocalCoordinates` of the rest points for this lattice (3 floats a point). */
  local?: Float32Array;
  /**
   * A binding of the same backend and lattice structure whose lattice data this one reads instead of
   * keeping its own (GPU backend: one displacement texture for every mesh a lattice drives, so a drag step
   * sends the changed control points once, not once a mesh). The caller steps `share` before this one
   * in every update/sync/evaluate (ObjectDeformer binds and steps its meshes in order, sharing the first's)
   * and disposes it last. A backend with nothing to share ignores it.
   */
  share?: DeformBinding;
}

export interface DeformBackend {
  readonly name: string;
  /**
   * True when its bindings deform in the vertex shader (they have `shader`): the mesh then keeps its rest
   * positions, and CPU positions come only from `evaluate` into separate buffers (ObjectDeformer).
   */
  readonly inShader?: boolean;
  /**
   * `weights`: per-point weights × strength, as FfdBinding.bind takes them (binding state: bind again to
   * change them). A backend that cannot honour them refuses them (an FfdError), never ignores them.
   */
  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>, hints?: BindHints, weights?: BindWeights): DeformBinding;
}

class CpuDeformBinding implements DeformBinding {
  private binding: FfdBinding | null;
  readonly count: number;

  constructor(binding: FfdBinding) {
    this.binding = binding;
    this.count = binding.count;
  }

  private get live(): FfdBinding {
    if (!this.binding) throw new Error('DeformBinding used after dispose()');
    return this.binding;
  }

  evaluate(lattice: Lattice, target: DeformTarget): void {
    this.live.evaluate(lattice, target);
  }

  update(lattice: Lattice, changed: ArrayLike<number>, target: DeformTarget): void {
    this.live.update(lattice, changed, target);
  }

  sync(lattice: Lattice, target: DeformTarget): number {
    return this.live.sync(lattice, target);
  }

  /** New weights in place: the core re-weights its points (no new local coordinates), bit for bit a fresh bind. */
  setWeights(weights: BindWeights | undefined): boolean {
    this.live.setWeights(weights);
    return true;
  }

  /** Frees the core binding's kernel memory; safe to call twice. */
  dispose(): void {
    this.binding?.dispose();
    this.binding = null;
  }
}

/** The core's FfdBinding on the main thread. */
export class CpuDeformBackend implements DeformBackend {
  readonly name = 'cpu';

  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>, _hints?: BindHints, weights?: BindWeights): DeformBinding {
    return new CpuDeformBinding(FfdBinding.bind(lattice, restPositions, restNormals, weights));
  }
}
