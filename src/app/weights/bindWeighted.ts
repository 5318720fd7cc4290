import type { Lattice } from '../../core/index.js';
import type { BindHints } from '../../three/DeformBackend.js';
import type { ObjectDeformer } from '../../three/ObjectDeformer.js';
import type { ModelWeights } from './modelWeights.js';

/** The deformer's weighting for the model's weights: none when they are all 1 or belong to another vertex count. */
function weightingOf(deformer: ObjectDeformer, weights: ModelWeights | undefined) {
  return (weights && weights.count === deformer.vertexCount ? weights.bindOptions() : undefined) ?? null;
}

/** Binds the deformer to `lattice` with the model's weights (both backends honour them). */
export function bindWithWeights(deformer: ObjectDeformer, weights: ModelWeights | undefined, lattice: Lattice,
  hints?: readonly (BindHints | undefined)[]): void {
  deformer.bind(lattice, hints, weightingOf(deformer, weights));
}

/**
 * The model's weights changed (a stroke's end, undo, strength) on a bound deformer: the GPU backend
 * rewrites its weight attribute (strength and invert are uniforms), the CPU backend binds again; then
 * the deformer evaluates in full, keeping the materials it drew (the heat map's).
 */
export function applyWeights(deformer: ObjectDeformer, weights: ModelWeights | undefined): void {
  deformer.setWeighting(weightingOf(deformer, weights));
}
