import type { Lattice } from '../core/index.js';

/**
 * A string that changes exactly when a binding to this lattice must be rebuilt:
 * frame, counts, bases and outside mode (not the control points).
 */
export function latticeStructureKey(lattice: Lattice): string {
  const f = lattice.frame;
  return JSON.stringify([f.origin, f.axes, lattice.counts, lattice.basis, lattice.outside]);
}
