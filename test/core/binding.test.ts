import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BasisKind, type OutsideMode } from '../../src/core/index.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from './helpers.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const editArb = fc.record({ point: fc.nat(), dx: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dy: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dz: fc.double({ min: -0.3, max: 0.3, noNaN: true }) });

describe('FfdBinding', () => {
  it('after any sequence of edits, sync/update equal a fresh full evaluation (positions, normals, det J)', () => {
    fc.assert(fc.property(
      fc.integer(), fc.tuple(fc.integer({ min: 2, max: 8 }), fc.integer({ min: 2, max: 8 }), fc.integer({ min: 2, max: 8 })),
      fc.tuple(basisArb, basisArb, basisArb), fc.constantFrom<OutsideMode>('keep', 'extend'),
      fc.array(fc.array(editArb, { minLength: 1, maxLength: 3 }), { minLength: 1, maxLength: 6 }), fc.boolean(),
      (seed, counts, basis, outside, steps, useUpdate) => {
        const random = rng(seed);
        const l = randomLattice(random, counts, basis, outside, 0.1);
        const pts = pointsAround(l, random, 300, 0.4);
        const normals = new Float64Array(pts.length);
        for (let i = 0; i < normals.length; i++) normals[i] = random() - 0.5;
        const binding = FfdBinding.bind(l, pts, normals);
        const live = { positions: new Float64Array(pts.length), normals: new Float64Array(pts.length), detJ: new Float64Array(300) };
        binding.evaluate(l, live);
        for (const step of steps) {
          const changed: number[] = [];
          for (const e of step) {
            const q = e.point % l.count;
            const p = l.getPoint(q);
            l.setPoint(q, [p[0] + e.dx, p[1] + e.dy, p[2] + e.dz]);
            changed.push(q);
          }
          if (useUpdate) binding.update(l, changed, live); else binding.sync(l, live);
        }
        const fresh = { positions: new Float64Array(pts.length), normals: new Float64Array(pts.length), detJ: new Float64Array(300) };
        FfdBinding.bind(l, pts, normals).evaluate(l, fresh);
        // Σ w·Δd accumulated over many steps drifts by a few ulps of the displacement sums
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-8);
        // the Bernstein path keeps its Jacobians in float32
        expect(maxAbsDiff(live.normals, fresh.normals)).toBeLessThan(1e-4);
        expect(maxAbsDiff(live.detJ, fresh.detJ)).toBeLessThan(1e-4);
      }), { numRuns: 120 });
  });

  it('sync reports how many control points changed and does nothing when none did', () => {
    const random = rng(5);
    const l = randomLattice(random, [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'keep');
    const pts = pointsAround(l, random, 100, 0);
    const b = FfdBinding.bind(l, pts);
    const live = { positions: new Float64Array(pts.length) };
    expect(b.sync(l, live)).toBe(64);
    expect(b.sync(l, live)).toBe(0);
    const p = l.getPoint(5);
    l.setPoint(5, [p[0] + 1, p[1], p[2]]);
    l.setPoint(9, l.getPoint(9).map((x) => x + 0.5) as [number, number, number]);
    expect(b.sync(l, live)).toBe(2);
  });

});
