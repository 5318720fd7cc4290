import type { Lattice } from './lattice.js';
import { shapeRecord } from './shape/latticeShape.js';

/**
 * A string that changes exactly when a binding to this lattice must be rebuilt: frame, counts,
 * bases and outside mode, with its falloff (not the control points). `FfdBinding.fits` compares these.
 */
export function shapeKey(lattice: Pick<Lattice, 'frame' | 'counts' | 'basis' | 'outside'> & { falloff?: Lattice['falloff']; shape?: Lattice['shape'] }): string {
  const f = lattice.frame;
  const key: unknown[] = [f.origin, f.axes, lattice.counts, lattice.basis, lattice.outside];
  // the falloff is part of the shape: a bound point's scale depends on it (other modes: keys as before)
  if (lattice.outside === 'falloff' && lattice.falloff) key.push(lattice.falloff.distance, lattice.falloff.curve);
  // a cylinder or sphere (a box's key stays as it was)
  const shape = lattice.shape && shapeRecord(lattice.shape);
  if (shape) key.push(shape);
  return JSON.stringify(key);
}
