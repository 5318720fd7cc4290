// Keys follow changes of the lattice's shape: a new resolution/basis resamples every key with the
// core's resampling; a new rest frame carries every key's displacements over.
import { FfdError } from '../errors.js';
import { Lattice } from '../lattice.js';
import { resampleLattice } from '../resample.js';
import type { BasisKind, Vec3 } from '../types.js';
import { createAnimation, keyLattice, type LatticeAnimation } from './animation.js';

/** Every key resampled to `counts` (and optionally another basis), keeping each key's deformation. */
export function resampleAnimation(animation: LatticeAnimation, counts: Vec3, basis?: BasisKind | readonly BasisKind[]): LatticeAnimation {
  const keys = animation.keys.map((key, i) => ({ ...key, points: resampleLattice(keyLattice(animation, i), counts, basis).points }));
  const shape = resampleLattice(animation.shape, counts, basis);
  return createAnimation({ lattice: shape, interpolation: animation.interpolation, fps: animation.fps, keys });
}

/**
 * The animation on another rest lattice of the same counts (the frame moved, or the outside mode or
 * bases changed): each key keeps its displacement P − P⁰ per control point, so an edit of the rest
 * lattice moves every pose with it. Other counts: use resampleAnimation first.
 */
export function reshapeAnimation(animation: LatticeAnimation, lattice: Lattice): LatticeAnimation {
  const [a, b, c] = animation.shape.counts;
  if (lattice.counts[0] !== a || lattice.counts[1] !== b || lattice.counts[2] !== c) {
    throw new FfdError(`lattice: counts ${lattice.counts.join('×')} differ from the animation's ${animation.shape.counts.join('×')} (use resampleAnimation)`);
  }
  const newRest = new Lattice({ frame: lattice.frame, counts: lattice.counts, basis: lattice.basis, outside: lattice.outside, falloff: lattice.falloff, shape: lattice.shape }).points;
  const oldRest = animation.shape.points;
  const keys = animation.keys.map((key) => {
    const points = new Float64Array(key.points.length);
    for (let e = 0; e < points.length; e++) points[e] = newRest[e] + (key.points[e] - oldRest[e]);
    return { ...key, points };
  });
  return createAnimation({ lattice, interpolation: animation.interpolation, fps: animation.fps, keys });
}
