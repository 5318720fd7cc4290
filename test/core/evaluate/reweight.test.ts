import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, fitLattice, type BasisKind, type BindWeights, type Lattice } from '../../../src/core/index.js';
import { ALL_BASES, pointsAround, randomLattice, rng } from '../helpers.js';

type Mode = 'keep' | 'extend' | 'falloff';

function latticeOf(random: () => number, shaped: boolean, basis: [BasisKind, BasisKind, BasisKind], mode: Mode): { l: Lattice; pts: Float64Array } {
  const base = randomLattice(random, [3, 4, 4], basis, mode === 'falloff' ? 'extend' : mode, 0.15);
  const pts = pointsAround(base, random, 80, 0.3);
  let l = shaped ? fitLattice(pts, { shape: 'cylinder', outside: mode === 'falloff' ? 'extend' : mode }) : base;
  if (shaped) for (let q = 0; q < l.count; q++) { const p = l.getPoint(q); l.setPoint(q, [p[0] + 0.1 * (random() - 0.5), p[1] + 0.1 * (random() - 0.5), p[2]]); }
  if (mode === 'falloff') l = l.with({ outside: 'falloff', falloff: { distance: 0.4, curve: random() < 0.5 ? 'smooth' : 'linear' } });
  return { l, pts };
}

function weightsOf(random: () => number, n: number, invert: boolean): BindWeights | undefined {
  const r = random();
  if (r < 0.15) return undefined;
  const strength = r < 0.3 ? 0.6 : random() * 1.5 - 0.25;
  if (r < 0.3) return { strength };
  const weights = new Float32Array(n);
  for (let p = 0; p < n; p++) { const x = random(); weights[p] = x < 0.2 ? 0 : x < 0.4 ? 1 : random(); }
  return { weights, strength, invertWeights: invert };
}

/** Every array of a target as its bytes: equal bit for bit (−0 against 0, NaN payloads). */
const bits = (t: Record<string, Float32Array | Float64Array>) => Object.fromEntries(Object.entries(t).map(([k, v]) => [k, Buffer.from(v.buffer).toString('hex')]));
const f32 = (n: number) => ({ positions: new Float32Array(3 * n), normals: new Float32Array(3 * n), detJ: new Float32Array(n) });

describe('FfdBinding.setWeights (re-weighting without a new bind)', () => {
  it('evaluates and then drags bit for bit as a fresh bind with the new weights', () => {
    fc.assert(fc.property(fc.integer(), fc.boolean(), fc.constantFrom<Mode>('keep', 'extend', 'falloff'), fc.boolean(),
      fc.tuple(fc.constantFrom<BasisKind>(...ALL_BASES), fc.constantFrom<BasisKind>(...ALL_BASES), fc.constantFrom<BasisKind>(...ALL_BASES)),
      (seed, shaped, mode, invert, basis) => {
        const random = rng(seed);
        const { l, pts } = latticeOf(random, shaped, basis, mode);
        const n = pts.length / 3;
        const nrm = pts.map((v, i) => (i % 3 === 0 ? v + 0.5 : v - 0.2));
        const first = weightsOf(random, n, invert), second = weightsOf(random, n, !invert);
        // the re-weighted binding has drawn with the first weights (full, then a drag) into its target
        const reweighted = FfdBinding.bind(l, pts, nrm, first);
        const a = f32(n);
        reweighted.evaluate(l, a);
        const q = Math.floor(random() * l.count);
        const p0 = l.getPoint(q);
        l.setPoint(q, [p0[0] + 0.05, p0[1] - 0.03, p0[2] + 0.02]);
        reweighted.update(l, [q], a);
        reweighted.setWeights(second);
        const fresh = FfdBinding.bind(l, pts, nrm, second);
        const b = f32(n);
        // the editor's path after new weights: a full deform (sync finds the target was evaluated before the change)
        reweighted.sync(l, a);
        fresh.evaluate(l, b);
        expect(bits(a)).toEqual(bits(b));
        // and the next drag step, on both
        l.setPoint(q, [p0[0] - 0.04, p0[1] + 0.05, p0[2]]);
        reweighted.update(l, [q], a);
        fresh.update(l, [q], b);
        expect(bits(a)).toEqual(bits(b));
        // a float64 evaluation too
        const c = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n) }, d = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n) };
        reweighted.evaluate(l, c);
        fresh.evaluate(l, d);
        expect(bits(c)).toEqual(bits(d));
        reweighted.dispose();
        fresh.dispose();
      }), { numRuns: 60 });
  });

  it('refuses bad weights and changes nothing', () => {
    const random = rng(7);
    const { l, pts } = latticeOf(random, false, ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const n = pts.length / 3;
    const b = FfdBinding.bind(l, pts, undefined, { strength: 0.5 });
    const before = { positions: new Float64Array(3 * n) }, after = { positions: new Float64Array(3 * n) };
    b.evaluate(l, before);
    expect(() => b.setWeights({ weights: new Float32Array(n - 1) })).toThrow(/expected \d+ weights/);
    expect(() => b.setWeights({ weights: new Float32Array(n).fill(2) })).toThrow(/point 0 has weight 2/);
    b.evaluate(l, after);
    expect(after).toEqual(before);
    b.dispose();
    expect(() => b.setWeights(undefined)).toThrow(/after dispose/);
  });
});
