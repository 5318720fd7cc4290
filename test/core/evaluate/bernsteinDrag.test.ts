import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BasisKind, type OutsideMode } from '../../../src/core/index.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from '../helpers.js';
import { CYLINDERS, cylinderPoints, randomShaped } from '../shape/shapeHelpers.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const editArb = fc.record({ point: fc.nat(), dx: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dy: fc.double({ min: -0.3, max: 0.3, noNaN: true }), dz: fc.double({ min: -0.3, max: 0.3, noNaN: true }) });

describe('incremental updates into float32 targets (the SIMD drag kernel on all-Bernstein lattices)', () => {
  it('after random drags, positions, normals and det J equal a fresh full evaluation to float32 precision', () => {
    fc.assert(fc.property(
      fc.integer(), fc.tuple(fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 })),
      fc.constantFrom<OutsideMode>('keep', 'extend'), fc.array(fc.array(editArb, { minLength: 1, maxLength: 3 }), { minLength: 1, maxLength: 8 }),
      fc.constantFrom('positions', 'normals', 'detJ'),
      (seed, counts, outside, steps, outputs) => {
        const random = rng(seed);
        const l = randomLattice(random, counts, ['bernstein', 'bernstein', 'bernstein'], outside, 0.1);
        const n = 257;
        const pts = pointsAround(l, random, n, 0.3);
        const normals = new Float64Array(pts.length);
        for (let i = 0; i < normals.length; i++) normals[i] = random() - 0.5;
        const make = () => ({
          positions: new Float32Array(3 * n),
          normals: outputs === 'normals' ? new Float32Array(3 * n) : undefined,
          detJ: outputs !== 'positions' ? new Float32Array(n) : undefined,
        });
        const binding = FfdBinding.bind(l, pts, normals);
        const live = make();
        binding.evaluate(l, live);
        for (const step of steps) {
          for (const e of step) {
            const q = e.point % l.count;
            const p = l.getPoint(q);
            l.setPoint(q, [p[0] + e.dx, p[1] + e.dy, p[2] + e.dz]);
          }
          binding.sync(l, live);
        }
        const fresh = make();
        FfdBinding.bind(l, pts, normals).evaluate(l, fresh);
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-5);
        if (fresh.normals) expect(maxAbsDiff(live.normals!, fresh.normals)).toBeLessThan(1e-3);
        if (fresh.detJ) expect(maxAbsDiff(live.detJ!, fresh.detJ)).toBeLessThan(1e-3);
      }), { numRuns: 80 });
  });
});

describe('incremental updates into float64 targets (the drag kernels\' plain twin, in place)', () => {
  it('positions with normals only, or with det J only, equal a fresh full evaluation', () => {
    fc.assert(fc.property(
      fc.integer(), fc.tuple(fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 }), fc.integer({ min: 2, max: 6 })),
      fc.constantFrom<OutsideMode>('keep', 'extend'), fc.array(fc.array(editArb, { minLength: 1, maxLength: 3 }), { minLength: 1, maxLength: 5 }),
      fc.constantFrom('positions', 'normals', 'detJ'), fc.boolean(),
      (seed, counts, outside, steps, outputs, withRestNormals) => {
        const random = rng(seed);
        const l = randomLattice(random, counts, ['bernstein', 'bernstein', 'bernstein'], outside, 0.1);
        const n = 123;
        const pts = pointsAround(l, random, n, 0.3);
        const normals = new Float64Array(pts.length);
        for (let i = 0; i < normals.length; i++) normals[i] = random() - 0.5;
        const rest = withRestNormals || outputs === 'normals' ? normals : undefined;
        const make = () => ({
          positions: new Float64Array(3 * n),
          normals: outputs === 'normals' ? new Float64Array(3 * n) : undefined,
          detJ: outputs === 'detJ' ? new Float64Array(n) : undefined,
        });
        const binding = FfdBinding.bind(l, pts, rest);
        const live = make();
        binding.evaluate(l, live);
        for (const step of steps) {
          const changed: number[] = [];
          for (const e of step) {
            const q = e.point % l.count;
            const p = l.getPoint(q);
            l.setPoint(q, [p[0] + e.dx, p[1] + e.dy, p[2] + e.dz]);
            changed.push(q);
          }
          binding.update(l, changed, live);
        }
        const fresh = make();
        FfdBinding.bind(l, pts, rest).evaluate(l, fresh);
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-6); // float32 weight tables
        // the kept Jacobians are float32
        if (fresh.normals) expect(maxAbsDiff(live.normals!, fresh.normals)).toBeLessThan(1e-4);
        if (fresh.detJ) expect(maxAbsDiff(live.detJ!, fresh.detJ)).toBeLessThan(1e-4);
      }), { numRuns: 80 });
  });
});

describe('the drag kernel\'s tables across full evaluations and target switches', () => {
  it('after full evaluations and switches between a positions-only and a normals target, drags still equal a fresh evaluation (box and cylinder)', () => {
    const random = rng(71);
    const box = randomLattice(random, [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.1);
    const cylinder = randomShaped(random, { ...CYLINDERS[0], outside: 'extend' }, 0.1);
    for (const l of [box, cylinder]) {
      const n = 500;
      const pts = l === box ? pointsAround(l, random, n, 0.3) : cylinderPoints(l, random, n, [0.05, 1.1], [-0.1, 1.1]);
      const rn = pts.map(() => random() - 0.5);
      const binding = FfdBinding.bind(l, pts, rn);
      const withNormals = () => ({ positions: new Float32Array(3 * n), normals: new Float32Array(3 * n), detJ: new Float32Array(n) });
      const targets = { positions: { positions: new Float32Array(3 * n) }, normals: withNormals() };
      // positions first (the kernel grows for normals later), then back and forth, with full evaluations between
      for (const [which, fully] of [['positions', true], ['normals', true], ['positions', false], ['normals', true], ['normals', false]] as const) {
        const target = targets[which];
        if (fully) {
          for (let q = 0; q < l.count; q++) { const p = l.getPoint(q); l.setPoint(q, [p[0] + 0.01 * random(), p[1], p[2]]); }
          binding.evaluate(l, target);
        }
        for (const q of [l.index(1, 2, 1), l.index(2, 0, 3)]) {
          const p = l.getPoint(q);
          l.setPoint(q, [p[0] + 0.05, p[1] - 0.03, p[2] + 0.04]);
          binding.update(l, [q], target);
        }
        const fresh = which === 'positions' ? { positions: new Float32Array(3 * n) } : withNormals();
        FfdBinding.bind(l, pts, rn).evaluate(l, fresh);
        expect(maxAbsDiff(target.positions, fresh.positions)).toBeLessThan(1e-5);
        if ('normals' in target && 'normals' in fresh) {
          expect(maxAbsDiff(target.normals, fresh.normals)).toBeLessThan(1e-4);
          expect(maxAbsDiff(target.detJ, fresh.detJ)).toBeLessThan(1e-4);
        }
      }
    }
  });
});
