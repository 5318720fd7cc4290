import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, keyTangent, keyWeights, poseAt, posePointsAt, type LatticeAnimation } from '../../../src/core/index.js';
import { maxAbsDiff, pointsAround, rng } from '../helpers.js';
import { arbInterpolation, randomAnimation } from './fixtures.js';

/** Plain reference for `smooth`: Catmull–Rom (non-uniform, one-sided at the ends) Hermite on the points themselves. */
function smoothReference(a: LatticeAnimation, t: number): Float64Array {
  const k = a.keys, n = k.length;
  if (n === 1 || t <= k[0].time) return Float64Array.from(k[0].points);
  if (t >= k[n - 1].time) return Float64Array.from(k[n - 1].points);
  let s = 0;
  while (!(t < k[s + 1].time)) s++;
  const tangent = (j: number, e: number) => {
    const lo = Math.max(0, j - 1), hi = Math.min(n - 1, j + 1);
    return (k[hi].points[e] - k[lo].points[e]) / (k[hi].time - k[lo].time);
  };
  const dt = k[s + 1].time - k[s].time, u = (t - k[s].time) / dt;
  const out = new Float64Array(k[0].points.length);
  for (let e = 0; e < out.length; e++) {
    out[e] = (2 * u ** 3 - 3 * u ** 2 + 1) * k[s].points[e] + (u ** 3 - 2 * u ** 2 + u) * dt * tangent(s, e)
      + (-2 * u ** 3 + 3 * u ** 2) * k[s + 1].points[e] + (u ** 3 - u ** 2) * dt * tangent(s + 1, e);
  }
  return out;
}

/** glTF 2.0 CUBICSPLINE (spec, Appendix C) on the one-hot values with keyTangent as in- and out-tangents. */
function gltfCubicWeights(a: LatticeAnimation, t: number): Float64Array {
  const k = a.keys, n = k.length;
  const one = (i: number) => Float64Array.from({ length: n }, (_, j) => (j === i ? 1 : 0));
  if (t <= k[0].time) return one(0);
  if (t >= k[n - 1].time) return one(n - 1);
  let s = 0;
  while (!(t < k[s + 1].time)) s++;
  const td = k[s + 1].time - k[s].time, u = (t - k[s].time) / td;
  const b = keyTangent(new Float64Array(n), a, s), an = keyTangent(new Float64Array(n), a, s + 1);
  const vk = one(s), vk1 = one(s + 1);
  return Float64Array.from({ length: n }, (_, j) => (2 * u ** 3 - 3 * u ** 2 + 1) * vk[j] + td * (u ** 3 - 2 * u ** 2 + u) * b[j]
    + (-2 * u ** 3 + 3 * u ** 2) * vk1[j] + td * (u ** 3 - u ** 2) * an[j]);
}

const arbSeed = fc.integer();
const arbCount = fc.integer({ min: 1, max: 6 });

describe('poseAt', () => {
  it('at every key time is that key, bit for bit, for every interpolation', () => {
    fc.assert(fc.property(arbSeed, arbCount, arbInterpolation, (seed, n, interpolation) => {
      const a = randomAnimation(seed, n, interpolation);
      a.keys.forEach((key) => expect(poseAt(a, key.time).points).toEqual(key.points));
    }), { numRuns: 60 });
  });

  it('clamps to the first key before it and to the last key after it', () => {
    fc.assert(fc.property(arbSeed, arbCount, arbInterpolation, fc.double({ min: 0.001, max: 1e6, noNaN: true }), (seed, n, interpolation, d) => {
      const a = randomAnimation(seed, n, interpolation);
      expect(poseAt(a, a.keys[0].time - d).points).toEqual(a.keys[0].points);
      expect(poseAt(a, a.keys[n - 1].time + d).points).toEqual(a.keys[n - 1].points);
    }), { numRuns: 60 });
  });

  it('linear: the midpoint of two keys is the mean of their points', () => {
    fc.assert(fc.property(arbSeed, fc.integer({ min: 2, max: 6 }), (seed, n) => {
      const a = randomAnimation(seed, n, 'linear');
      for (let i = 0; i + 1 < n; i++) {
        const mid = poseAt(a, (a.keys[i].time + a.keys[i + 1].time) / 2).points;
        const mean = a.keys[i].points.map((p, e) => (p + a.keys[i + 1].points[e]) / 2);
        expect(maxAbsDiff(mid, mean)).toBeLessThan(1e-12);
      }
    }), { numRuns: 60 });
  });

  it('step: holds each key until the next key time', () => {
    fc.assert(fc.property(arbSeed, fc.integer({ min: 2, max: 6 }), fc.double({ min: 0, max: 0.999, noNaN: true }), (seed, n, u) => {
      const a = randomAnimation(seed, n, 'step');
      for (let i = 0; i + 1 < n; i++) {
        const t = a.keys[i].time + u * (a.keys[i + 1].time - a.keys[i].time);
        expect(poseAt(a, t).points).toEqual(a.keys[i].points);
      }
    }), { numRuns: 60 });
  });

  it('smooth equals the plain Catmull–Rom-in-time Hermite reference and is C¹ at the keys', () => {
    fc.assert(fc.property(arbSeed, fc.integer({ min: 2, max: 6 }), fc.double({ min: 0, max: 1, noNaN: true }), (seed, n, f) => {
      const a = randomAnimation(seed, n, 'smooth');
      const [t0, t1] = [a.keys[0].time, a.keys[n - 1].time];
      const t = t0 + f * (t1 - t0);
      expect(maxAbsDiff(poseAt(a, t).points, smoothReference(a, t))).toBeLessThan(1e-10);
      for (let i = 1; i + 1 < n; i++) {
        const h = 1e-6, ti = a.keys[i].time;
        const left = poseAt(a, ti).points.map((p, e) => (p - poseAt(a, ti - h).points[e]) / h);
        const right = poseAt(a, ti + h).points.map((p, e) => (p - poseAt(a, ti).points[e]) / h);
        expect(maxAbsDiff(left, right)).toBeLessThan(1e-3);
      }
    }), { numRuns: 40 });
  });

  it('smooth with two keys is the straight line (the end tangents are the chord)', () => {
    const a = randomAnimation(3, 2, 'smooth');
    const b = { ...a, interpolation: 'linear' as const };
    for (const f of [0.1, 0.37, 0.5, 0.9]) {
      const t = a.keys[0].time + f * (a.keys[1].time - a.keys[0].time);
      expect(maxAbsDiff(poseAt(a, t).points, poseAt(b, t).points)).toBeLessThan(1e-12);
    }
  });

  it('key weights are what the glTF samplers compute from one-hot values (CUBICSPLINE with keyTangent tangents)', () => {
    fc.assert(fc.property(arbSeed, fc.integer({ min: 2, max: 6 }), fc.double({ min: -0.2, max: 1.2, noNaN: true }), (seed, n, f) => {
      const a = randomAnimation(seed, n, 'smooth');
      const t = a.keys[0].time + f * (a.keys[n - 1].time - a.keys[0].time);
      expect(maxAbsDiff(keyWeights(new Float64Array(n), a, t), gltfCubicWeights(a, t))).toBeLessThan(1e-12);
    }), { numRuns: 60 });
  });

  it('blending key meshes with the key weights is the mesh of the blended pose (why morph targets replay it)', () => {
    const random = rng(8);
    for (const interpolation of ['linear', 'smooth', 'step'] as const) {
      const a = randomAnimation(11, 4, interpolation);
      const pts = pointsAround(a.shape, random, 100, 0.3);
      const mesh = (points: Float64Array) => {
        const l = a.shape.with({ points }), out = new Float64Array(pts.length);
        FfdBinding.bind(l, pts).evaluate(l, { positions: out });
        return out;
      };
      const keyMeshes = a.keys.map((k) => mesh(k.points));
      for (let s = 0; s <= 20; s++) {
        const t = a.keys[0].time + (s / 20) * (a.keys[3].time - a.keys[0].time);
        const w = keyWeights(new Float64Array(4), a, t);
        const blended = pts.map((x, e) => x + keyMeshes.reduce((sum, m, i) => sum + w[i] * (m[e] - x), 0));
        expect(maxAbsDiff(blended, mesh(posePointsAt(new Float64Array(a.shape.points.length), a, t, new Float64Array(4))))).toBeLessThan(1e-12);
      }
    }
  });
});
