import { FfdError, type Lattice } from '../../core/index.js';
import type { BindHints } from '../../three/DeformBackend.js';
import type { ObjectDeformer } from '../../three/ObjectDeformer.js';
import type { ModelWeights } from './modelWeights.js';

/** What the person is told when the backend binds without the weights. */
export const WEIGHTS_REFUSED = 'This backend does not apply weights yet: the model deforms fully; switch the backend to CPU to see the weights';

/**
 * Binds the deformer to `lattice` with the model's weights (none when they are all 1 or belong to
 * another vertex count). A backend that refuses weights (an FfdError from the GPU backend) is bound
 * without them and `weights.refused` is set, so the caller shows WEIGHTS_REFUSED instead of failing.
 */
export function bindWithWeights(deformer: ObjectDeformer, weights: ModelWeights | undefined, lattice: Lattice,
  hints?: readonly (BindHints | undefined)[]): void {
  const options = weights && weights.count === deformer.vertexCount ? weights.bindOptions() : undefined;
  if (weights) weights.refused = false;
  if (!options) { deformer.bind(lattice, hints); return; }
  try {
    deformer.bind(lattice, hints, options);
  } catch (error) {
    if (!(error instanceof FfdError) || !deformer.inShader) throw error;
    deformer.bind(lattice, hints);
    weights!.refused = true;
  }
}
