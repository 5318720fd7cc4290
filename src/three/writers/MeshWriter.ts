import type * as THREE from 'three';
import type { BindWeights, DeformTarget, Lattice } from '../../core/index.js';
import type { BoundMesh } from '../boundMesh.js';
import type { ExportSwaps } from '../exportSwaps.js';

export interface DeformResult {
  /** ms spent in the core (binding.sync / evaluate), summed over meshes. */
  coreMs: number;
  /** ms spent writing back into mesh-local attributes and colours. */
  writeMs: number;
  /** control points that changed (max over meshes), or -1 for a full evaluation. */
  changed: number;
}

/** A full evaluation run elsewhere (settleWith): the same numbers as the core's into `target`. */
export type ShapeEvaluator = (lattice: Lattice, positions: Float32Array, normals: Float32Array | undefined, target: DeformTarget,
  weights: BindWeights | undefined) => Promise<void>;

/**
 * How ObjectDeformer's meshes show the deformation: CpuAttributeWriter (the core writes the attributes)
 * or ShaderShapeCache (the vertex shader deforms; the CPU shape is evaluated on demand). ObjectDeformer
 * picks one in its constructor and forwards to it.
 */
export interface MeshWriter {
  readonly inShader: boolean;
  /** The lattice last told (bind/deform/update). */
  readonly told: Lattice | null;
  /** Whether the rest shape in root space may be the attribute's own array (never written). */
  sharesRest(identity: boolean): boolean;
  /** The root-space buffers the core writes for a new mesh, and its det J buffer. */
  prepare(mesh: THREE.Mesh, pos: THREE.BufferAttribute, nor: THREE.BufferAttribute | null, identity: boolean): { target: DeformTarget; detJ: Float32Array };
  /** `m` was just bound (its binding is new). */
  attached(m: BoundMesh): void;
  /** Every mesh was bound to `lattice`. */
  bound(lattice: Lattice): void;
  /** The materials `m` draws as the caller gave them (the sources of the shader backend's patched copies). */
  shownSources(m: BoundMesh): THREE.Material | THREE.Material[];
  materialFor<M extends THREE.Material | THREE.Material[]>(mesh: THREE.Mesh, material: M): M;
  readonly cpuShapeCurrent: boolean;
  /** Whether a `settleWith` is running (a reader that can wait for the CPU shape should). */
  readonly settlingOffThread: boolean;
  readonly cpuShapeEvaluations: number;
  settle(): number;
  settleWith(evaluate: ShapeEvaluator): Promise<void>;
  /** The deformed shape in mesh space as the mesh holds it (after settle). */
  shownPositions(m: BoundMesh): Float32Array;
  setVolumeColors(on: boolean, range: number): void;
  deform(lattice: Lattice, full: boolean): DeformResult;
  update(lattice: Lattice, changed: ArrayLike<number>): DeformResult;
  /** Before an export: make the CPU shape current, unless `evaluated` elsewhere. */
  beforeExport(evaluated: boolean): void;
  /** Swaps in what an exporter should read beside the positions (materials, attributes). */
  exportSwaps(swaps: ExportSwaps, evaluated: boolean): void;
  /** After an export's swaps were put back. */
  afterExport(): void;
}
