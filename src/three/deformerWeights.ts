import { FfdError, type BindWeights, type Lattice } from '../core/index.js';
import type { BoundMesh } from './boundMesh.js';
import type { MeshWriter } from './writers/MeshWriter.js';

/**
 * ObjectDeformer's weights: one per vertex of all its meshes (restPositionsInRoot's order), a strength and
 * an invert flag, as Blender's Lattice modifier takes a vertex group. Hands each mesh its slice as the
 * BindWeights a backend binds with.
 */
export class DeformerWeights {
  private values: Float32Array | null = null;
  strength = 1;
  invert = false;

  constructor(private readonly vertexCount: number) {}

  /** The weights given last (the deformer's own copy; read it, do not write it), or null. */
  get weights(): Float32Array | null {
    return this.values;
  }

  /** Copies `weights` (checked: one per vertex, each in [0, 1]); null: every weight 1. */
  setWeights(weights: ArrayLike<number> | null): void {
    if (weights === null) { this.values = null; return; }
    if (weights.length !== this.vertexCount) {
      throw new FfdError(`weights: expected ${this.vertexCount} weights (one per vertex), got ${weights.length}`);
    }
    for (let p = 0; p < weights.length; p++) {
      const w = weights[p];
      if (!(w! >= 0 && w! <= 1)) throw new FfdError(`weights: vertex ${p} has weight ${String(w)}, expected a number in [0, 1]`);
    }
    // the same array again (a brush painting into it): copied in place
    if (this.values && this.values.length === weights.length) this.values.set(weights);
    else this.values = Float32Array.from(weights);
  }

  setStrength(strength: number, invert: boolean): void {
    if (typeof strength !== 'number' || !Number.isFinite(strength)) throw new FfdError(`strength: expected a finite number, got ${String(strength)}`);
    this.strength = strength;
    this.invert = invert;
  }

  state(): { weights: Float32Array | null; strength: number; invert: boolean } {
    return { weights: this.values, strength: this.strength, invert: this.invert };
  }

  /** All of `weights` at once (checked as above; null: every weight 1, strength 1). */
  take(weights: BindWeights | null): void {
    const strength = this.strength, invert = this.invert;
    this.setStrength(weights?.strength ?? 1, weights?.invertWeights ?? false);
    try { this.setWeights(weights?.weights ?? null); } catch (error) { this.strength = strength; this.invert = invert; throw error; }
  }

  /** Gives each mesh its slice (m.weights) for the next bind. */
  hand(meshes: readonly BoundMesh[]): void {
    let first = 0;
    for (const m of meshes) { m.weights = this.of(first, m.count); first += m.count; }
  }

  /** The BindWeights of vertices first..first+count (a view of the copy), or undefined when every scale is 1. */
  of(first: number, count: number): BindWeights | undefined {
    if (this.values) return { weights: this.values.subarray(first, first + count), strength: this.strength, invertWeights: this.invert };
    return this.strength === 1 ? undefined : { strength: this.strength };
  }
}

/**
 * Gives each mesh its slice of `weighting`; once bound, each binding takes it in place where it can (the
 * shader backend's attribute and uniforms). Where one cannot, every mesh is bound again (`rebindAll`:
 * the meshes after the first read the first one's lattice data, so they go together) and keeps drawing
 * the materials it drew (a view style's, the heat map's). Returns the lattice last told (null before the
 * first bind): the caller then evaluates in full.
 */
export function giveWeights(meshes: readonly BoundMesh[], weighting: DeformerWeights, writer: MeshWriter,
  rebindAll: (lattice: Lattice) => void): Lattice | null {
  weighting.hand(meshes);
  const lattice = writer.told;
  if (!lattice) return null;
  let refused = false;
  for (const m of meshes) if (m.binding && !m.binding.setWeights?.(m.weights)) refused = true;
  if (!refused) { writer.bound(lattice); return lattice; }
  const shown = meshes.map((m) => writer.shownSources(m));
  rebindAll(lattice);
  for (const [i, m] of meshes.entries()) m.mesh.material = writer.materialFor(m.mesh, shown[i]!);
  return lattice;
}
