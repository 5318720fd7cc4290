import fc from 'fast-check';
import { createAnimation, Lattice, type Interpolation, type LatticeAnimation } from '../../../src/core/index.js';
import { randomLattice, rng } from '../helpers.js';

/** A random animation: a skewed 3×3×2 lattice with `n` random key poses at increasing random times. */
export function randomAnimation(seed: number, n: number, interpolation: Interpolation): LatticeAnimation {
  const random = rng(seed);
  const base = randomLattice(random, [3, 3, 2], ['bernstein', 'bspline', 'linear'], 'keep', 0);
  const keys = [];
  let time = random();
  for (let i = 0; i < n; i++) {
    const pose = base.clone();
    for (let e = 0; e < pose.points.length; e++) pose.points[e] += 0.3 * (random() * 2 - 1);
    keys.push({ time, points: pose.points });
    time += 0.05 + random();
  }
  return createAnimation({ lattice: base, interpolation, fps: 24, keys });
}

export const arbInterpolation = fc.constantFrom<Interpolation>('linear', 'smooth', 'step');

export function restOf(l: Lattice): Float64Array {
  return new Lattice({ frame: l.frame, counts: l.counts, basis: l.basis, outside: l.outside }).points;
}
