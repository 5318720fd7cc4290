import { reshapeAnimation, resampleAnimation, shapeKey, type Lattice, type LatticeAnimation } from '../../core/index.js';

/**
 * The animation carried over to `lattice`'s shape, so its keys survive every structure edit:
 * other counts or bases resample each key (the core's resampling, the same as the live lattice gets),
 * then a moved frame or another outside mode keeps each key's displacement from the rest grid
 * (reshapeAnimation). The same shape gives the animation itself.
 */
export function adaptAnimation(animation: LatticeAnimation, lattice: Lattice): LatticeAnimation {
  if (shapeKey(animation.shape) === shapeKey(lattice)) return animation;
  const a = animation.shape;
  const countsOrBasis = a.counts.some((n, i) => n !== lattice.counts[i]) || a.basis.some((b, i) => b !== lattice.basis[i]);
  const resampled = countsOrBasis ? resampleAnimation(animation, [...lattice.counts], [...lattice.basis]) : animation;
  return reshapeAnimation(resampled, lattice);
}
