import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { AxisBasis, BASIS_KINDS, type BasisKind } from '../../src/core/index.js';
import { referenceWeights } from './reference.js';

function weightsOf(kind: BasisKind, n: number, s: number): { w: number[]; dw: number[] } {
  const b = new AxisBasis(kind, n);
  const idx = new Int32Array(b.m), w = new Float64Array(b.m), dw = new Float64Array(b.m);
  b.eval(s, idx, w, dw);
  const dense = new Array<number>(n).fill(0), ddense = new Array<number>(n).fill(0);
  for (let e = 0; e < b.m; e++) { dense[idx[e]] += w[e]; ddense[idx[e]] += dw[e]; }
  return { w: dense, dw: ddense };
}

describe('per-axis bases', () => {
  for (const kind of BASIS_KINDS) {
    it(`${kind} matches the plainly written kernel, inside and outside the box`, () => {
      fc.assert(fc.property(fc.integer({ min: 2, max: 20 }), fc.double({ min: -1.5, max: 2.5, noNaN: true }), (n, s) => {
        const ours = weightsOf(kind, n, s).w;
        const ref = referenceWeights(kind, n, s);
        for (let i = 0; i < n; i++) expect(ours[i]).toBeCloseTo(ref[i], 12);
      }));
    });

    it(`${kind} weights sum to one (partition of unity) and their derivatives to zero`, () => {
      fc.assert(fc.property(fc.integer({ min: 2, max: 64 }), fc.double({ min: -2, max: 3, noNaN: true }), (n, s) => {
        const { w, dw } = weightsOf(kind, n, s);
        expect(w.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 10);
        expect(dw.reduce((a, b) => a + b, 0)).toBeCloseTo(0, 6);
      }));
    });

    it(`${kind} derivative matches a central difference`, () => {
      fc.assert(fc.property(fc.integer({ min: 2, max: 12 }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (n, s) => {
        const h = 1e-6;
        // stay off the knots of the local bases, where the derivative of linear jumps
        const x = s * (n - 1);
        fc.pre(Math.abs(x - Math.round(x)) > 1e-3);
        const { dw } = weightsOf(kind, n, s);
        const a = weightsOf(kind, n, s + h).w, b = weightsOf(kind, n, s - h).w;
        for (let i = 0; i < n; i++) expect(dw[i]).toBeCloseTo((a[i] - b[i]) / (2 * h), 4);
      }));
    });
  }

  it('catmull-rom interpolates: a node coordinate puts all weight on that node', () => {
    for (let n = 2; n < 10; n++) for (let q = 0; q < n; q++) {
      const { w } = weightsOf('catmull-rom', n, q / (n - 1));
      w.forEach((v, i) => expect(v).toBeCloseTo(i === q ? 1 : 0, 12));
    }
  });

  it('local bases are constant from one cell outside on (extend), Bernstein clamps', () => {
    for (const kind of BASIS_KINDS) {
      const n = 6;
      const far = weightsOf(kind, n, -3).w, near = weightsOf(kind, n, -1 / (n - 1)).w;
      expect(far[0]).toBeCloseTo(1, 12);
      expect(near[0]).toBeCloseTo(1, 12);
      const farHigh = weightsOf(kind, n, 4).w;
      expect(farHigh[n - 1]).toBeCloseTo(1, 12);
    }
  });
});
