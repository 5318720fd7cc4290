import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, localToWorld, resampleLattice, restShape, worldToLocal, type BasisKind, type Vec3 } from '../../src/core/index.js';
import { falloffCurve, falloffSlope } from '../../src/core/outsideFalloff.js';
import { ALL_BASES, maxAbsDiff, pointsAround, randomLattice, rng } from './helpers.js';

const basisArb = fc.constantFrom<BasisKind>(...ALL_BASES);
const curveArb = fc.constantFrom<'smooth' | 'linear'>('smooth', 'linear');

function fading(random: () => number, basis: [BasisKind, BasisKind, BasisKind], distance: number, curve: 'smooth' | 'linear'): { fade: Lattice; extend: Lattice } {
  const extend = randomLattice(random, [4, 3, 4], basis, 'extend', 0.2);
  return { extend, fade: extend.with({ outside: 'falloff', falloff: { distance, curve } }) };
}

/** Plain reference: X + φ(|X − world(clamp(local X))| / d)·D_extend(X), φ written out again. */
function reference(extend: Lattice, X: Vec3, d: number, curve: 'smooth' | 'linear'): Vec3 {
  const L = worldToLocal(extend.frame, X);
  const Y = localToWorld(extend.frame, L.map((v) => Math.min(1, Math.max(0, v))) as Vec3);
  const t = Math.hypot(X[0] - Y[0], X[1] - Y[1], X[2] - Y[2]) / d;
  if (t >= 1) return X;
  const phi = curve === 'linear' ? 1 - t : 2 * t * t * t - 3 * t * t + 1;
  const D = extend.evaluate(X);
  return [X[0] + phi * (D[0] - X[0]), X[1] + phi * (D[1] - X[1]), X[2] + phi * (D[2] - X[2])];
}

describe('outside mode "falloff"', () => {
  it('the curves: φ(0) = 1, φ(1) = 0, smooth has zero slope at both ends', () => {
    for (const c of ['smooth', 'linear'] as const) { expect(falloffCurve(c, 0)).toBe(1); expect(falloffCurve(c, 1)).toBe(0); }
    expect(falloffSlope('smooth', 0)).toBe(-0); expect(falloffSlope('smooth', 1)).toBe(-0);
  });

  it('the binding equals the plain reference; inside the box it is the extend binding bit for bit; beyond d the input bits', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(basisArb, basisArb, basisArb), curveArb, fc.double({ min: 0.05, max: 1.5, noNaN: true }),
      (seed, basis, curve, d) => {
        const random = rng(seed);
        const { fade, extend } = fading(random, basis, d, curve);
        const n = 200;
        const pts = pointsAround(fade, random, n, 0.6);
        const got = new Float64Array(3 * n), ext = new Float64Array(3 * n);
        FfdBinding.bind(fade, pts).evaluate(fade, { positions: got });
        FfdBinding.bind(extend, pts).evaluate(extend, { positions: ext });
        for (let p = 0; p < n; p++) {
          const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
          const want = reference(extend, X, d, curve);
          for (let k = 0; k < 3; k++) expect(Math.abs(got[3 * p + k] - want[k])).toBeLessThan(1e-12);
          const L = worldToLocal(fade.frame, X);
          if (L.every((v) => v >= 0 && v <= 1)) for (let k = 0; k < 3; k++) expect(got[3 * p + k]).toBe(ext[3 * p + k]);
          if (want === X) for (let k = 0; k < 3; k++) expect(got[3 * p + k]).toBe(X[k]);
          // single-point evaluation agrees
          const one = fade.evaluate(X);
          for (let k = 0; k < 3; k++) expect(Math.abs(one[k] - got[3 * p + k])).toBeLessThan(1e-12);
        }
      }), { numRuns: 30 });
  });

  it('is continuous across the faces: points 1e-9 inside and outside a face land 1e-8 apart', () => {
    const random = rng(3);
    const { fade } = fading(random, ['bspline', 'bernstein', 'catmull-rom'], 0.4, 'smooth');
    const pts: number[] = [];
    for (let e = 0; e < 50; e++) {
      const axis = e % 3, side = (e >> 1) % 2;
      const L: Vec3 = [random(), random(), random()];
      for (const off of [-1e-9, 1e-9]) { const M = [...L] as Vec3; M[axis] = side + (side ? off : -off); pts.push(...localToWorld(fade.frame, M)); }
    }
    const out = new Float64Array(pts.length);
    FfdBinding.bind(fade, pts).evaluate(fade, { positions: out });
    for (let p = 0; p < pts.length / 6; p++) for (let k = 0; k < 3; k++) expect(Math.abs(out[6 * p + k] - out[6 * p + 3 + k])).toBeLessThan(1e-8);
  });

  it('normals and det J use the exact Jacobian I + φ·∂D/∂X + D ⊗ ∇φ (checked against finite differences)', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(basisArb, basisArb, basisArb), curveArb, (seed, basis, curve) => {
      const random = rng(seed);
      const { fade } = fading(random, basis, 0.8, curve);
      const n = 40;
      const pts = pointsAround(fade, random, n, 0.4);
      const detJ = new Float64Array(n);
      FfdBinding.bind(fade, pts).evaluate(fade, { positions: new Float64Array(3 * n), detJ });
      const h = 1e-6;
      for (let p = 0; p < n; p++) {
        const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
        const J = fade.jacobian(X);
        const F = new Float64Array(9);
        for (let k = 0; k < 3; k++) {
          const a = [...X] as Vec3, b = [...X] as Vec3; a[k] += h; b[k] -= h;
          const fa = fade.evaluate(a), fb = fade.evaluate(b);
          for (let r = 0; r < 3; r++) F[3 * r + k] = (fa[r] - fb[r]) / (2 * h);
        }
        // the linear curve has a kink at the falloff distance and the box has edges: skip points near them
        const L = worldToLocal(fade.frame, X);
        const edge = L.some((v) => Math.abs(v) < 1e-4 || Math.abs(v - 1) < 1e-4);
        if (!edge) expect(maxAbsDiff(J, F)).toBeLessThan(1e-5);
        const det = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) + J[2] * (J[3] * J[7] - J[4] * J[6]);
        expect(Math.abs(detJ[p] - det)).toBeLessThan(1e-9);
      }
    }), { numRuns: 20 });
  });

  it('drags (positions on the SIMD kernel; normals fall back to full evaluation) match a fresh evaluation', () => {
    fc.assert(fc.property(fc.integer(), fc.constantFrom<BasisKind>('bernstein', 'bspline'), fc.boolean(), fc.boolean(), (seed, basis, f32, normals) => {
      const random = rng(seed);
      const { fade } = fading(random, [basis, basis, basis], 0.5, 'smooth');
      const n = 200;
      const pts = pointsAround(fade, random, n, 0.5);
      const nrm = pointsAround(fade, random, n, 0.5).map((v) => v - 0.4);
      const Arr = f32 ? Float32Array : Float64Array;
      const make = () => ({ positions: new Arr(3 * n), normals: normals ? new Arr(3 * n) : undefined });
      const opts = { weights: Float32Array.from({ length: n }, () => random()), strength: 0.9 };
      const binding = FfdBinding.bind(fade, pts, nrm, opts);
      const live = make();
      binding.evaluate(fade, live);
      for (let step = 0; step < 3; step++) {
        const q = Math.floor(random() * fade.count), P = fade.getPoint(q);
        fade.setPoint(q, [P[0] + 0.1, P[1] - 0.1, P[2] + 0.05]);
        binding.sync(fade, live);
      }
      const fresh = make();
      FfdBinding.bind(fade, pts, nrm, opts).evaluate(fade, fresh);
      expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(f32 ? 2e-5 : 1e-7);
      if (normals) expect(maxAbsDiff(live.normals!, fresh.normals!)).toBeLessThan(f32 ? 1e-4 : 1e-6);
    }), { numRuns: 20 });
  });

  it('resampling and the rest shape keep the falloff', () => {
    const { fade } = fading(rng(4), ['bernstein', 'bernstein', 'bernstein'], 0.7, 'linear');
    expect(resampleLattice(fade, [5, 5, 5]).falloff).toEqual({ distance: 0.7, curve: 'linear' });
    expect(restShape(fade).falloff).toEqual({ distance: 0.7, curve: 'linear' });
  });

  it('refuses a falloff without a positive distance or with an unknown curve, and a falloff on another mode', () => {
    const frame = { origin: [0, 0, 0] as Vec3, axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };
    expect(() => new Lattice({ frame, counts: [2, 2, 2], outside: 'falloff' })).toThrow(/needs \{ distance, curve \}/);
    expect(() => new Lattice({ frame, counts: [2, 2, 2], outside: 'falloff', falloff: { distance: 0 } })).toThrow(/distance: expected a positive/);
    expect(() => new Lattice({ frame, counts: [2, 2, 2], outside: 'falloff', falloff: { distance: 1, curve: 'cubic' as 'smooth' } })).toThrow(/curve/);
    expect(() => new Lattice({ frame, counts: [2, 2, 2], outside: 'keep', falloff: { distance: 1 } })).toThrow(/only for outside "falloff"/);
    expect(new Lattice({ frame, counts: [2, 2, 2], outside: 'falloff', falloff: { distance: 1 } }).falloff).toEqual({ distance: 1, curve: 'smooth' });
  });
});
