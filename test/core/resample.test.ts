import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, resampleLattice, type BasisKind, type Lattice } from '../../src/core/index.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from './helpers.js';

function deformed(l: Lattice, pts: Float64Array): Float64Array {
  const out = new Float64Array(pts.length);
  FfdBinding.bind(l, pts).evaluate(l, { positions: out });
  return out;
}

describe('resolution change keeps the deformation', () => {
  it('Bernstein refinement is exact degree elevation (to 1e-12), per axis, any amount', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 })),
      fc.tuple(fc.integer({ min: 0, max: 5 }), fc.integer({ min: 0, max: 5 }), fc.integer({ min: 0, max: 5 })), (seed, counts, extra) => {
        const random = rng(seed);
        const l = randomLattice(random, counts, ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.3);
        const finer = resampleLattice(l, [counts[0] + extra[0], counts[1] + extra[1], counts[2] + extra[2]]);
        const pts = pointsAround(l, random, 200, 0);
        expect(maxAbsDiff(deformed(finer, pts), deformed(l, pts))).toBeLessThan(1e-12);
      }), { numRuns: 60 });
  });

  it('a refined Bernstein lattice has a regular rest grid and the same frame', () => {
    const l = randomLattice(rng(1), [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0);
    const r = resampleLattice(l, [6, 5, 4]);
    expect(r.isRest(1e-12)).toBe(true);
    expect(r.frame).toEqual(l.frame);
  });

  it('round trip n → n+3 → n on Bernstein returns the original control points (elevation then least squares)', () => {
    const l = randomLattice(rng(2), [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.3);
    const back = resampleLattice(resampleLattice(l, [7, 7, 7]), [4, 4, 4]);
    expect(maxAbsDiff(back.points, l.points)).toBeLessThan(1e-9);
  });

  it('other changes are least-squares fits: a much finer local basis reproduces the shape closely', () => {
    for (const basis of ALL_BASES) {
      const random = rng(4);
      const l = randomLattice(random, [3, 3, 3], [basis, basis, basis], 'keep', 0.2);
      const target: BasisKind = basis === 'linear' ? 'linear' : 'bspline';
      // linear 3 → 17 nests the knots (0, ½, 1 are knots of both), so that fit is exact
      const fine = resampleLattice(l, basis === 'linear' ? [17, 17, 17] : [16, 16, 16], target);
      const pts = pointsAround(l, random, 300, 0);
      const err = maxAbsDiff(deformed(fine, pts), deformed(l, pts));
      expect(err).toBeLessThan(basis === 'linear' ? 1e-9 : 0.01);
    }
  });

  it('keeps an exact representation when the new space contains the old one (linear 3 → linear 5)', () => {
    const random = rng(8);
    const l = randomLattice(random, [3, 3, 3], ['linear', 'linear', 'linear'], 'keep', 0.2);
    const pts = pointsAround(l, random, 300, 0);
    expect(maxAbsDiff(deformed(resampleLattice(l, [5, 5, 5]), pts), deformed(l, pts))).toBeLessThan(1e-12);
  });
});
