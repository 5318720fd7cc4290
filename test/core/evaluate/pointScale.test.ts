import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BasisKind, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { weightScale } from '../../../src/core/evaluate/pointScale.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from '../helpers.js';

/**
 * Transcription of Blender's Lattice modifier per vertex (lattice_deform.cc): weight = group weight
 * (1 − weight when inverted; 1 without a group) × strength; a vertex with weight ≤ 0 is skipped,
 * otherwise co = interp(co, deformed co, weight).
 */
function blenderVertex(co: Vec3, deformed: Vec3, groupWeight: number | undefined, strength: number, invert: boolean): Vec3 {
  let weight = groupWeight === undefined ? 1 : invert ? 1 - groupWeight : groupWeight;
  weight *= strength;
  if (!(weight > 0)) return co;
  return [co[0] + (deformed[0] - co[0]) * weight, co[1] + (deformed[1] - co[1]) * weight, co[2] + (deformed[2] - co[2]) * weight];
}

/** cof(J)·n normalised and det J, J row-major. */
function cofactorNormal(J: ArrayLike<number>, n: Vec3): { normal: Vec3; det: number } {
  const a = [J[0], J[3], J[6]], b = [J[1], J[4], J[7]], c = [J[2], J[5], J[8]]; // columns
  const cross = (u: number[], v: number[]) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
  const x = [0, 1, 2].map((i) => n[0] * bc[i] + n[1] * ca[i] + n[2] * ab[i]);
  const len = Math.hypot(x[0], x[1], x[2]);
  return { normal: [x[0] / len, x[1] / len, x[2] / len], det: a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2] };
}

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);

function weightsOf(random: () => number, n: number): Float32Array {
  const w = new Float32Array(n);
  for (let p = 0; p < n; p++) { const r = random(); w[p] = r < 0.2 ? 0 : r < 0.4 ? 1 : random(); }
  return w;
}

describe('per-point weights and strength (Blender vertex group rule)', () => {
  it('float64 evaluation equals the plain reference X + c·D, I + c·∂D/∂X, with c = w′·s', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(basisArb, basisArb, basisArb), fc.constantFrom<OutsideMode>('keep', 'extend'),
      fc.double({ min: 0, max: 1, noNaN: true }), fc.boolean(), (seed, basis, outside, strength, invert) => {
        const random = rng(seed);
        const l = randomLattice(random, [3, 4, 5], basis, outside, 0.2);
        const n = 64;
        const pts = pointsAround(l, random, n, 0.3);
        const nrm = pointsAround(l, random, n, 0.3).map((v) => v - 0.3);
        const weights = weightsOf(random, n);
        const target = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n), detJ: new Float64Array(n) };
        FfdBinding.bind(l, pts, nrm, { weights, strength, invertWeights: invert }).evaluate(l, target);
        for (let p = 0; p < n; p++) {
          const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
          const c = (invert ? 1 - weights[p] : weights[p]) * strength;
          const want = blenderVertex(X, l.evaluate(X), weights[p], strength, invert);
          for (let d = 0; d < 3; d++) expect(Math.abs(target.positions[3 * p + d] - want[d])).toBeLessThan(1e-12);
          const J = l.jacobian(X);
          const Jc = c > 0 ? J.map((v, i) => (i % 4 === 0 ? 1 + c * (v - 1) : c * v)) : [1, 0, 0, 0, 1, 0, 0, 0, 1];
          const ref = cofactorNormal(Jc, [nrm[3 * p], nrm[3 * p + 1], nrm[3 * p + 2]]);
          expect(Math.abs(target.detJ[p] - ref.det)).toBeLessThan(1e-9);
          for (let d = 0; d < 3; d++) expect(Math.abs(target.normals[3 * p + d] - ref.normal[d])).toBeLessThan(1e-9);
        }
      }), { numRuns: 40 });
  });

  it('w′·s = 0 is the identity bit for bit, 1 is the unweighted binding bit for bit, and the offset is linear in w′·s', () => {
    const random = rng(7);
    const l = randomLattice(random, [4, 4, 4], ['bernstein', 'bspline', 'bernstein'], 'extend', 0.2);
    const n = 200;
    const pts = Float32Array.from(pointsAround(l, random, n, 0.2));
    const full = new Float32Array(3 * n), none = new Float32Array(3 * n), half = new Float64Array(3 * n), plain = new Float64Array(3 * n);
    FfdBinding.bind(l, pts).evaluate(l, { positions: full });
    FfdBinding.bind(l, pts, undefined, { weights: new Float32Array(n).fill(1) }).evaluate(l, { positions: none });
    expect(Buffer.from(none.buffer).equals(Buffer.from(full.buffer))).toBe(true);
    FfdBinding.bind(l, pts, undefined, { weights: new Float32Array(n).fill(1), invertWeights: true }).evaluate(l, { positions: none });
    expect(Buffer.from(none.buffer).equals(Buffer.from(pts.buffer))).toBe(true);
    FfdBinding.bind(l, pts, undefined, { weights: new Float32Array(n).fill(0.5), strength: 0 }).evaluate(l, { positions: none });
    expect(Buffer.from(none.buffer).equals(Buffer.from(pts.buffer))).toBe(true);
    FfdBinding.bind(l, pts).evaluate(l, { positions: plain });
    FfdBinding.bind(l, pts, undefined, { weights: new Float32Array(n).fill(0.5), strength: 0.5 }).evaluate(l, { positions: half });
    for (let i = 0; i < 3 * n; i++) expect(half[i] - pts[i]).toBeCloseTo(0.25 * (plain[i] - pts[i]), 12);
  });

  it('incremental drags (SIMD kernel, float64 twin, local support) match a fresh full evaluation of the weighted binding', () => {
    fc.assert(fc.property(fc.integer(), fc.constantFrom<BasisKind>('bernstein', 'bspline', 'linear'), fc.boolean(), fc.boolean(),
      fc.constantFrom('positions', 'normals'), (seed, basis, f32, invert, outputs) => {
        const random = rng(seed);
        const l = randomLattice(random, [4, 3, 4], [basis, basis, basis], 'keep', 0.1);
        const n = 300;
        const pts = pointsAround(l, random, n, 0.2);
        const nrm = pointsAround(l, random, n, 0.2).map((v) => v - 0.5);
        const weights = weightsOf(random, n);
        const opts = { weights, strength: 0.8, invertWeights: invert };
        const Arr = f32 ? Float32Array : Float64Array;
        const make = () => ({ positions: new Arr(3 * n), normals: outputs === 'normals' ? new Arr(3 * n) : undefined, detJ: outputs === 'normals' ? new Arr(n) : undefined });
        const binding = FfdBinding.bind(l, pts, nrm, opts);
        const live = make();
        binding.evaluate(l, live);
        for (let step = 0; step < 4; step++) {
          const q = Math.floor(random() * l.count), p = l.getPoint(q);
          l.setPoint(q, [p[0] + 0.2 * (random() - 0.5), p[1] + 0.2 * (random() - 0.5), p[2] + 0.2 * (random() - 0.5)]);
          binding.sync(l, live);
        }
        const fresh = make();
        FfdBinding.bind(l, pts, nrm, opts).evaluate(l, fresh);
        const tol = f32 ? 2e-5 : 1e-7; // the float64 drag path reads float32 weight tables, as without weights
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(tol);
        if (live.normals) expect(maxAbsDiff(live.normals, fresh.normals!)).toBeLessThan(f32 ? 1e-4 : 1e-6);
        if (live.detJ) expect(maxAbsDiff(live.detJ, fresh.detJ!)).toBeLessThan(f32 ? 1e-4 : 1e-6);
        // a weight-0 point never moved
        for (let p = 0; p < n; p++) {
          if ((invert ? 1 - weights[p] : weights[p]) > 0) continue;
          for (let d = 0; d < 3; d++) expect(live.positions[3 * p + d]).toBe(new Arr([pts[3 * p + d]])[0]);
        }
      }), { numRuns: 30 });
  });

  it('refuses weights of the wrong count, NaN or out of [0, 1], and a non-finite strength', () => {
    expect(() => weightScale(3, { weights: [0, 1] })).toThrow(/expected 3 weights/);
    expect(() => weightScale(2, { weights: [0, NaN] })).toThrow(/point 1 has weight NaN/);
    expect(() => weightScale(2, { weights: [1.5, 0] })).toThrow(/point 0 has weight 1.5/);
    expect(() => weightScale(2, { weights: [-0.1, 0] })).toThrow(/point 0/);
    expect(() => weightScale(2, { strength: Infinity })).toThrow(/strength/);
    expect(weightScale(2, {})).toBeUndefined();
    expect(weightScale(2, { invertWeights: true })).toBeUndefined();
  });
});
