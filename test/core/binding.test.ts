import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, type BasisKind, type OutsideMode } from '../../src/core/index.js';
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

describe('FfdBinding.dispose', () => {
  type Inside = { rows: { kernels: { wx: Float64Array; positions32: Float32Array } | null }; drag?: { kernel?: { wx: Float32Array } } };

  it('frees the kernels (wasm memory or twin arrays), is safe to call twice, and a disposed binding throws FfdError', () => {
    for (const basis of ['bernstein', 'bspline'] as const) {
      const random = rng(3);
      const l = randomLattice(random, [4, 4, 4], [basis, basis, basis], 'keep', 0.1);
      const pts = pointsAround(l, random, 500, 0.2);
      const b = FfdBinding.bind(l, pts);
      const target = { positions: new Float32Array(pts.length) };
      b.evaluate(l, target);
      const p = l.getPoint(5);
      l.setPoint(5, [p[0] + 0.2, p[1], p[2]]);
      b.sync(l, target); // Bernstein: the drag kernel is made here
      const inside = b as unknown as Inside;
      const kernels = inside.rows.kernels!;
      const drag = inside.drag?.kernel;
      expect(kernels.wx.length).toBeGreaterThan(0);
      expect(kernels.positions32.length).toBe(pts.length);
      if (basis === 'bernstein') expect(drag!.wx.length).toBeGreaterThan(0);
      b.dispose();
      expect(kernels.wx.length).toBe(0);
      expect(kernels.positions32.length).toBe(0);
      expect(inside.rows.kernels).toBeNull();
      if (drag) expect(drag.wx.length).toBe(0);
      expect(() => b.dispose()).not.toThrow();
      expect(() => b.evaluate(l, target)).toThrow(FfdError);
      expect(() => b.update(l, [5], target)).toThrow(FfdError);
      expect(() => b.sync(l, target)).toThrow(FfdError);
      expect(b.count).toBe(500);
      expect(b.fits(l)).toBe(true);
    }
  });

  it('disposing one binding leaves another bound to the same lattice working', () => {
    const random = rng(4);
    const l = randomLattice(random, [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.1);
    const pts = pointsAround(l, random, 200, 0.2);
    const a = FfdBinding.bind(l, pts), b = FfdBinding.bind(l, pts);
    const ta = { positions: new Float64Array(pts.length) }, tb = { positions: new Float64Array(pts.length) };
    a.evaluate(l, ta);
    a.dispose();
    b.evaluate(l, tb);
    expect(maxAbsDiff(ta.positions, tb.positions)).toBe(0);
  });
});

describe('FfdBinding.update', () => {
  it('applies a control point listed twice once (all-Bernstein drag path and local bases alike)', () => {
    for (const basis of ['bernstein', 'bspline'] as const) {
      for (const Out of [Float32Array, Float64Array]) {
        const random = rng(11);
        const l = randomLattice(random, [5, 5, 5], [basis, basis, basis], 'keep', 0.1);
        const pts = pointsAround(l, random, 400, 0.2);
        const b = FfdBinding.bind(l, pts);
        const live = { positions: new Out(pts.length) };
        b.evaluate(l, live);
        const q = l.index(2, 2, 2), p = l.getPoint(q);
        l.setPoint(q, [p[0] + 0.25, p[1] - 0.1, p[2]]);
        b.update(l, [q, q, q], live);
        const fresh = { positions: new Out(pts.length) };
        FfdBinding.bind(l, pts).evaluate(l, fresh);
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-5);
      }
    }
  });
});
