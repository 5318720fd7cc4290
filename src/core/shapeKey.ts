import type { Lattice } from './lattice.js';

/**
 * A string that changes exactly when a binding to this lattice must be rebuilt: frame, counts,
 * bases and outside mode (not the control points). `FfdBinding.fits` compares these.
 */
export function shapeKey(lattice: Pick<Lattice, 'frame' | 'counts' | 'basis' | 'outside'>): string {
  const f = lattice.frame;
  return JSON.stringify([f.origin, f.axes, lattice.counts, lattice.basis, lattice.outside]);
}
