import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BasisKind, type OutsideMode } from '../../../src/core/index.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from '../helpers.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const editArb = fc.record({ point: fc.nat(), dx: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dy: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dz: fc.double({ min: -0.3, max: 0.3, noNaN: true }) });

describe('the local-support incremental path', () => {
  it('a local-basis edit leaves points outside the moved point support bit-identical', () => {
    const random = rng(9);
    const l = randomLattice(random, [10, 10, 10], ['bspline', 'bspline', 'bspline'], 'keep', 0);
    const pts = pointsAround(l, random, 5000, 0);
    const b = FfdBinding.bind(l, pts);
    const live = { positions: new Float64Array(pts.length) };
    b.evaluate(l, live);
    const before = live.positions.slice();
    const q = l.index(0, 0, 0);
    const p = l.getPoint(q);
    l.setPoint(q, [p[0] + 1, p[1], p[2]]);
    b.sync(l, live);
    let moved = 0;
    const local = b.localCoordinates;
    for (let i = 0; i < 5000; i++) {
      const changed = live.positions[3 * i] !== before[3 * i];
      const near = local[3 * i] * 9 < 2 && local[3 * i + 1] * 9 < 2 && local[3 * i + 2] * 9 < 2;
      if (changed) { moved++; expect(near).toBe(true); }
    }
    expect(moved).toBeGreaterThan(0);
  });
});
