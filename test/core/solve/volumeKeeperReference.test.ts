import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DirectManipulation, fitLattice, VolumeKeeper, type Vec3 } from '../../../src/core/index.js';
import { ReferenceVolumeKeeper } from '../../../src/core/solve/volumeKeeperReference.js';
import { ALL_BASES, maxAbsDiff, rng } from '../helpers.js';
import { icosphere } from './meshes.js';

/**
 * VolumeKeeper (wasm scatter over cached weights, one-pass line search) against the plain reference it
 * replaced. They differ only in the order of float operations: the scatter rounds (wx·wy)·wz·g instead
 * of (wx·wy)·(wz·g), and the cubic's linear coefficient is Σ_v ∂V/∂x_v·dir_v instead of 3 triple
 * products a triangle. So the direction agrees to ~1e-15 relative and the step to the cubic's
 * conditioning: the moved control points agree to 1e-10 of the move (4e-13 seen over 40 seeds, every
 * basis), and both reach the target volume to the keeper's tolerance (1e-9, as volume.test.ts asks).
 */
describe('VolumeKeeper against ReferenceVolumeKeeper', () => {
  it('moves the same control points by the same amounts after any edit, every basis and outside mode', () => {
    fc.assert(fc.property(fc.integer(), fc.constantFrom(...ALL_BASES), fc.constantFrom<'keep' | 'extend'>('keep', 'extend'), (seed, basis, outside) => {
      const sphere = icosphere(2, 0.6, [0.1, 0, 0]);
      const random = rng(seed);
      const fast = fitLattice(sphere.positions, { counts: [4, 5, 4], basis, outside, padding: 0.02 });
      const p = Float64Array.from(fast.points);
      for (let i = 0; i < p.length; i++) p[i] += 0.15 * (random() - 0.5);
      const plain = fast.clone();
      const keeper = new VolumeKeeper(fast, sphere.positions, sphere.index);
      const reference = new ReferenceVolumeKeeper(plain, sphere.positions, sphere.index);
      expect(keeper.targetVolume).toBe(reference.targetVolume);
      fast.setPoints(p); plain.setPoints(p);
      const a = keeper.correct(fast), b = reference.correct(plain);
      expect(a.iterations).toBe(b.iterations);
      expect(Array.from(a.changed)).toEqual(Array.from(b.changed));
      expect(maxAbsDiff(fast.points, plain.points)).toBeLessThanOrEqual(1e-10 * maxAbsDiff(plain.points, p));
      expect(a.relativeError).toBeLessThanOrEqual(1e-9);
      expect(Math.abs(keeper.volume(fast) - keeper.targetVolume) / keeper.targetVolume).toBeLessThanOrEqual(1e-9);
    }), { numRuns: 30 });
  });

  it('agrees during a constrained drag on a B-spline lattice of several cells (many runs)', () => {
    const sphere = icosphere(3);
    for (const basis of ['bspline', 'bernstein'] as const) {
      const fast = fitLattice(sphere.positions, { counts: [7, 6, 5], basis, padding: 0.05 });
      const plain = fast.clone();
      const keeper = new VolumeKeeper(fast, sphere.positions, sphere.index);
      const reference = new ReferenceVolumeKeeper(plain, sphere.positions, sphere.index);
      const constraints = [{ point: [0, 1, 0] as Vec3 }, { point: [0, -1, 0] as Vec3, pinned: true }];
      const sa = new DirectManipulation(fast, constraints), sb = new DirectManipulation(plain, constraints);
      for (let step = 1; step <= 3; step++) {
        const target: Vec3 = [0.05 * step, 1 - 0.1 * step, 0];
        sa.solve(target); sb.solve(target);
        const before = Float64Array.from(plain.points);
        const a = keeper.correct(fast, sa.system), b = reference.correct(plain, sb.system);
        expect(a.iterations).toBe(b.iterations);
        expect(Array.from(a.changed)).toEqual(Array.from(b.changed));
        expect(maxAbsDiff(fast.points, plain.points)).toBeLessThanOrEqual(1e-10 * maxAbsDiff(plain.points, before));
        expect(a.relativeError).toBeLessThanOrEqual(1e-9);
      }
    }
  });
});
