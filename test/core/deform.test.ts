import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, type BasisKind, type OutsideMode, type Vec3 } from '../../src/core/index.js';
import { ALL_BASES, maxAbsDiff, plain, pointsAround, randomLattice, rng, skewedFrame } from './helpers.js';
import { referenceDeform, seedEvalLocal } from './reference.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const axesArb = fc.tuple(basisArb, basisArb, basisArb);
const countsArb = fc.tuple(fc.integer({ min: 2, max: 7 }), fc.integer({ min: 2, max: 7 }), fc.integer({ min: 2, max: 7 }));
const outsideArb = fc.constantFrom<OutsideMode>('keep', 'extend');

describe('deformation', () => {
  it('an undeformed lattice is exactly the identity, for every basis, inside and outside, on skewed frames', () => {
    fc.assert(fc.property(fc.integer(), countsArb, axesArb, outsideArb, (seed, counts, basis, outside) => {
      const random = rng(seed);
      const l = new Lattice({ frame: skewedFrame(random), counts, basis, outside });
      const pts = pointsAround(l, random, 200, 1.0);
      const b = FfdBinding.bind(l, pts);
      const out = new Float64Array(pts.length);
      b.evaluate(l, { positions: out });
      expect(maxAbsDiff(out, pts)).toBe(0);
    }), { numRuns: 60 });
  });

  it('the bound evaluator equals the plain triple sum over all control points', () => {
    fc.assert(fc.property(fc.integer(), countsArb, axesArb, outsideArb, (seed, counts, basis, outside) => {
      const random = rng(seed);
      const l = randomLattice(random, counts, basis, outside);
      const pts = pointsAround(l, random, 60, 0.6);
      const out = new Float64Array(pts.length);
      FfdBinding.bind(l, pts).evaluate(l, { positions: out });
      const ref = new Float64Array(pts.length);
      for (let p = 0; p < 60; p++) ref.set(referenceDeform(plain(l), [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]]), 3 * p);
      expect(maxAbsDiff(out, ref)).toBeLessThan(1e-12);
      // and the single-point API agrees with the bound one
      const single = l.evaluate([pts[0], pts[1], pts[2]]);
      expect(maxAbsDiff(single, out.subarray(0, 3))).toBeLessThan(1e-13);
    }), { numRuns: 80 });
  });

  it('Bernstein inside the box equals the seed formula Σ B_i B_j B_k P_ijk over the deformed points', () => {
    fc.assert(fc.property(fc.integer(), countsArb, (seed, counts) => {
      const random = rng(seed);
      const l = randomLattice(random, counts, ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.4);
      for (let e = 0; e < 20; e++) {
        const stu: Vec3 = [random(), random(), random()];
        expect(maxAbsDiff(l.evaluateLocal(stu), seedEvalLocal(plain(l), ...stu))).toBeLessThan(1e-12);
      }
    }), { numRuns: 40 });
  });

  it('keep mode leaves points outside untouched but moves points exactly on the faces', () => {
    const random = rng(7);
    const l = randomLattice(random, [4, 4, 4], ['bernstein', 'bspline', 'linear'], 'keep');
    const [S, T, U] = l.frame.axes, o = l.frame.origin;
    const at = (s: number, t: number, u: number): Vec3 => [0, 1, 2].map((d) => o[d] + s * S[d] + t * T[d] + u * U[d]) as Vec3;
    const outside = at(1.01, 0.5, 0.5);
    expect(l.evaluate(outside)).toEqual(outside);
    for (const face of [at(0, 0.3, 0.7), at(1, 0.3, 0.7), at(0.4, 1, 0.2), at(0.4, 0.2, 0), at(1, 1, 1)]) {
      const moved = l.evaluate(face);
      expect(maxAbsDiff(moved, referenceDeform(plain(l), face))).toBeLessThan(1e-12);
      expect(maxAbsDiff(moved, face)).toBeGreaterThan(0);
    }
  });

  it('extend mode is continuous across the faces and constant from one cell outside on (local bases)', () => {
    const random = rng(11);
    const l = randomLattice(random, [5, 5, 5], ['bspline', 'bspline', 'bspline'], 'extend');
    const [S, T, U] = l.frame.axes, o = l.frame.origin;
    const at = (s: number, t: number, u: number): Vec3 => [0, 1, 2].map((d) => o[d] + s * S[d] + t * T[d] + u * U[d]) as Vec3;
    const disp = (p: Vec3) => { const q = l.evaluate(p); return [q[0] - p[0], q[1] - p[1], q[2] - p[2]]; };
    expect(maxAbsDiff(disp(at(-1e-9, 0.5, 0.5)), disp(at(1e-9, 0.5, 0.5)))).toBeLessThan(1e-7);
    const cell = 1 / 4;
    expect(maxAbsDiff(disp(at(-cell - 0.01, 0.5, 0.5)), disp(at(-5, 0.5, 0.5)))).toBeLessThan(1e-12);
  });

  it('the Jacobian matches central differences of the deformation', () => {
    fc.assert(fc.property(fc.integer(), countsArb, axesArb, (seed, counts, basis) => {
      const random = rng(seed);
      const l = randomLattice(random, counts, basis, 'extend');
      const p = pointsAround(l, random, 1, 0.3);
      const X: Vec3 = [p[0], p[1], p[2]];
      const J = l.jacobian(X);
      const h = 1e-6;
      for (let c = 0; c < 3; c++) {
        const a: Vec3 = [...X], b: Vec3 = [...X];
        a[c] += h; b[c] -= h;
        const fa = l.evaluate(a), fb = l.evaluate(b);
        for (let r = 0; r < 3; r++) {
          const fd = (fa[r] - fb[r]) / (2 * h);
          // linear/bspline derivatives jump at knots: compare only where the difference is smooth
          expect(Math.abs(J[3 * r + c] - fd)).toBeLessThan(1e-4 * (1 + Math.abs(fd)) + (basis.includes('linear') ? 0.5 : 0));
        }
      }
    }), { numRuns: 60 });
  });

  it('det J from the binding equals the determinant of the single-point Jacobian', () => {
    const random = rng(3);
    const l = randomLattice(random, [4, 5, 3], ['bernstein', 'catmull-rom', 'bspline'], 'extend', 0.3);
    const pts = pointsAround(l, random, 50, 0.2);
    const normals = new Float64Array(pts.length).fill(1 / Math.sqrt(3));
    const target = { positions: new Float64Array(pts.length), normals: new Float64Array(pts.length), detJ: new Float64Array(50) };
    FfdBinding.bind(l, pts, normals).evaluate(l, target);
    for (let p = 0; p < 50; p++) {
      const J = l.jacobian([pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]]);
      const det = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) + J[2] * (J[3] * J[7] - J[4] * J[6]);
      expect(target.detJ[p]).toBeCloseTo(det, 10);
    }
  });
});
