import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BasisKind, type Lattice, type OutsideMode } from '../../../src/core/index.js';
import { PointRows } from '../../../src/core/evaluate/pointRows.js';
import { ReferenceTensorKernels } from '../../../src/core/wasm/contractReference.js';
import { ALL_BASES, maxAbsDiff, plain, pointsAround, randomLattice, rng } from '../helpers.js';
import { referenceDeform } from '../reference.js';
import { INSIDE_TOLERANCE } from '../../../src/core/types.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const axesArb = fc.tuple(basisArb, basisArb, basisArb);
const countsArb = fc.tuple(fc.integer({ min: 2, max: 7 }), fc.integer({ min: 2, max: 7 }), fc.integer({ min: 2, max: 7 }));
const outsideArb = fc.constantFrom<OutsideMode>('keep', 'extend');

/** A binding whose contractions run on the plain-JS twin (what runs where wasm SIMD is missing). */
function bindOnTwin(...args: Parameters<typeof FfdBinding.bind>): FfdBinding {
  const b = FfdBinding.bind(...args);
  (b as unknown as { rows: PointRows }).rows = new PointRows(new ReferenceTensorKernels());
  return b;
}

/**
 * max over coordinates of |f32 − f64| / (a few float32 ulps of the coordinate plus the float32
 * rounding of the contraction: 4e-7·max(1, |x|) + 1e-7·Σ|displacement|); ≤ 1 passes.
 */
function f32Error(f32: ArrayLike<number>, f64: ArrayLike<number>, disp: Float64Array): number {
  let sum = 0;
  for (let i = 0; i < disp.length; i++) sum += Math.abs(disp[i]);
  let worst = 0;
  for (let i = 0; i < f64.length; i++) {
    worst = Math.max(worst, Math.abs(f32[i] - f64[i]) / (4e-7 * Math.max(1, Math.abs(f64[i])) + 1e-7 * sum));
  }
  return worst;
}

/**
 * Float32 normals against float64 ones, point by point: the float32 rounding of G = ∂D/∂(s,t,u) (a few
 * 1e-7 relative) reaches the unit normal amplified by |J|³/|det J| (cof(J)·n can be that much shorter than
 * |J|²·|n|), so the bound scales with that conditioning: 4e-6 of it, 2e-5 for a well-conditioned J.
 */
function expectNormalsWithinConditioning(l: Lattice, pts: Float64Array, got: Float32Array, want: Float64Array): void {
  for (let p = 0; p < pts.length / 3; p++) {
    const J = l.jacobian([pts[3 * p]!, pts[3 * p + 1]!, pts[3 * p + 2]!]);
    const frob = Math.hypot(...J);
    const det = J[0]! * (J[4]! * J[8]! - J[5]! * J[7]!) - J[1]! * (J[3]! * J[8]! - J[5]! * J[6]!) + J[2]! * (J[3]! * J[7]! - J[4]! * J[6]!);
    const conditioning = Math.max(frob ** 3 / Math.abs(det), 5.2);
    const error = Math.max(Math.abs(got[3 * p]! - want[3 * p]!), Math.abs(got[3 * p + 1]! - want[3 * p + 1]!), Math.abs(got[3 * p + 2]! - want[3 * p + 2]!));
    if (!(error < 4e-6 * conditioning)) expect(error, `normal of point ${p} (conditioning ${conditioning.toFixed(1)})`).toBeLessThan(4e-6 * conditioning);
  }
}

describe('full evaluation with the points kept in the kernel', () => {
  it('float32 targets (float32 contraction) agree with float64 targets to float32 rounding, for every basis mix, keep and extend, wasm and twin', () => {
    fc.assert(fc.property(fc.integer(), countsArb, axesArb, outsideArb, fc.integer({ min: 1, max: 2500 }), (seed, counts, basis, outside, n) => {
      const random = rng(seed);
      const l = randomLattice(random, counts, basis, outside);
      const pts = pointsAround(l, random, n, 0.4);
      const normals = new Float64Array(pts.length).map(() => random() - 0.5);
      const b64 = FfdBinding.bind(l, pts, normals);
      const t64 = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n), detJ: new Float64Array(n) };
      b64.evaluate(l, t64);
      const disp = l.displacements();
      const results: Float32Array[] = [];
      for (const b of [FfdBinding.bind(l, pts, normals), bindOnTwin(l, pts, normals)]) {
        const t32 = { positions: new Float32Array(3 * n) };
        b.evaluate(l, t32);
        expect(f32Error(t32.positions, t64.positions, disp)).toBeLessThanOrEqual(1);
        results.push(t32.positions.slice());
        // again (the point rows are kept): the same bits; then with normals and det J on the same binding
        t32.positions.fill(0);
        b.evaluate(l, t32);
        expect(Array.from(t32.positions)).toEqual(Array.from(results[results.length - 1]));
        const full = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n), detJ: new Float32Array(n) };
        b.evaluate(l, full);
        expect(f32Error(full.positions, t64.positions, disp)).toBeLessThanOrEqual(1);
        // normals and det J from the float32 derivative contraction: float32 rounding of G = ∂D/∂(s,t,u)
        // (a few 1e-7 relative), amplified by the normal's 1/|cof(J)·n|
        expectNormalsWithinConditioning(l, pts, full.normals, t64.normals);
        expect(maxAbsDiff(full.detJ, t64.detJ)).toBeLessThan(1e-5 * Math.max(1, ...t64.detJ.map(Math.abs)));
        // float64 targets through the twin / a binding that did float32 first
        const again = { positions: new Float64Array(3 * n) };
        b.evaluate(l, again);
        expect(maxAbsDiff(again.positions, t64.positions)).toBeLessThan(1e-12);
      }
      // wasm and twin: the same float32 arithmetic; weights (computed in f64 on both) may differ
      // in their last f64 bit, which can flip a float32 rounding, so only nearly bit for bit
      expect(f32Error(results[0], results[1], disp)).toBeLessThanOrEqual(0.25);
    }), { numRuns: 60 });
  });

  it('matches the plain triple sum, points outside a keep lattice stay exactly at rest', () => {
    fc.assert(fc.property(fc.integer(), countsArb, axesArb, (seed, counts, basis) => {
      const random = rng(seed);
      const l = randomLattice(random, counts, basis, 'keep');
      const n = 400;
      const pts = pointsAround(l, random, n, 0.8);
      const out = new Float32Array(3 * n);
      FfdBinding.bind(l, pts).evaluate(l, { positions: out });
      for (let p = 0; p < n; p++) {
        const ref = referenceDeform(plain(l), [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]]);
        for (let c = 0; c < 3; c++) expect(Math.abs(out[3 * p + c] - ref[c])).toBeLessThanOrEqual(4e-7 * Math.max(1, Math.abs(ref[c])));
      }
      const local = FfdBinding.bind(l, pts).localCoordinates;
      for (let p = 0; p < n; p++) {
        const inside = [0, 1, 2].every((c) => local[3 * p + c] >= -INSIDE_TOLERANCE && local[3 * p + c] <= 1 + INSIDE_TOLERANCE);
        if (!inside) for (let c = 0; c < 3; c++) expect(out[3 * p + c]).toBe(Math.fround(pts[3 * p + c]));
      }
    }), { numRuns: 40 });
  });

  it('handles empty point sets and lattices that move no point', () => {
    const random = rng(4);
    for (const basis of [['bernstein', 'bernstein', 'bernstein'], ['bspline', 'linear', 'catmull-rom']] as [BasisKind, BasisKind, BasisKind][]) {
      const l = randomLattice(random, [3, 4, 5], basis, 'keep');
      FfdBinding.bind(l, new Float64Array(0)).evaluate(l, { positions: new Float32Array(0) });
      const far = new Float64Array([1e3, 1e3, 1e3, -1e3, 2e3, 5]);
      const out = new Float32Array(6);
      FfdBinding.bind(l, far).evaluate(l, { positions: out });
      expect(Array.from(out)).toEqual(Array.from(Float32Array.from(far)));
    }
  });
});
