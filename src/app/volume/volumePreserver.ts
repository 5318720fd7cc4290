import { FfdError, VolumeKeeper, unconstrainedSystem, type ConstraintSystem, type FreeSetSpec, type Lattice } from '../../core/index.js';
import { collapsedGroups } from '../../core/shape/tiedRings.js';
import type { ModelTriangles } from './modelTriangles.js';

/** Above this many vertices a correction (~650 ms at 1M) runs once when a drag ends, not every step. */
export const PRESERVE_EVERY_STEP_LIMIT = 200_000;

/**
 * "Preserve volume" for the editor: one VolumeKeeper per (model, lattice object), made on first use
 * (its closedness check and binding cost ~0.5 s at 1M vertices). `begin` fixes the volume to keep (the
 * model's volume when the edit starts), `correct` restores it with a drag session's system (pins and
 * drag targets still hold) or, for control-point edits, a system over the points the user did not move.
 */
export class VolumePreserver {
  private keeper: VolumeKeeper | null = null;
  private keptFor: { mesh: ModelTriangles; lattice: Lattice; weights: object | null } | null = null;

  /** Whether corrections run every drag step (small models) or once at the end (above the limit). */
  static everyStep(vertexCount: number): boolean {
    return vertexCount <= PRESERVE_EVERY_STEP_LIMIT;
  }

  private keeperFor(mesh: ModelTriangles, lattice: Lattice): VolumeKeeper {
    // painted weights scale the deformation, so they scale ∂V/∂P too: new weights, a new keeper
    const weighting = mesh.weighting?.() ?? null;
    if (!this.keeper || this.keptFor?.mesh !== mesh || this.keptFor.lattice !== lattice || this.keptFor.weights !== (weighting?.key ?? null)) {
      // FfdError for an open mesh
      this.keeper = new VolumeKeeper(lattice, mesh.weldedRest, mesh.index, weighting ? { weights: weighting.weights } : {});
      this.keptFor = { mesh, lattice, weights: weighting?.key ?? null };
    }
    return this.keeper;
  }

  /** Keeps the volume the model has now through the coming edit. */
  begin(mesh: ModelTriangles, lattice: Lattice): void {
    const keeper = this.keeperFor(mesh, lattice);
    try {
      keeper.targetVolume = keeper.volume(lattice);
    } catch (error) {
      // the lattice's shape changed under the same object: bind again
      if (!(error instanceof FfdError)) throw error;
      this.keeper = null;
      const fresh = this.keeperFor(mesh, lattice);
      fresh.targetVolume = fresh.volume(lattice);
    }
  }

  /** Restores the kept volume; returns the control points it moved. */
  correct(mesh: ModelTriangles, lattice: Lattice, system: ConstraintSystem): Int32Array {
    return this.keeperFor(mesh, lattice).correct(lattice, system).changed;
  }

  /** For control-point edits: only the points outside `moved` may change (the user's points stay put). */
  correctAround(mesh: ModelTriangles, lattice: Lattice, moved: readonly number[]): Int32Array {
    const taken = new Set(moved);
    // a tied group (a cylinder's axis ring, a sphere's pole) is one unknown of the solve: one moved member holds it all
    for (const g of lattice.shape.kind === 'box' ? [] : collapsedGroups(lattice.shape, lattice.counts)) {
      if (g.some((q) => taken.has(q))) for (const q of g) taken.add(q);
    }
    const free: number[] = [];
    for (let i = 0; i < lattice.count; i++) if (!taken.has(i)) free.push(i);
    if (free.length === 0) return new Int32Array(0);
    const spec: FreeSetSpec = { kind: 'points', indices: free };
    return this.correct(mesh, lattice, unconstrainedSystem(lattice, spec));
  }

  /** Forget the keeper (a new model). */
  reset(): void {
    this.keeper = null;
    this.keptFor = null;
  }
}
