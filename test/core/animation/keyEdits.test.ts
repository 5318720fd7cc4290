import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  deleteKey, FfdBinding, keyLattice, moveKey, poseAt, resampleAnimation, reshapeAnimation, setKey, withInterpolation, Lattice,
} from '../../../src/core/index.js';
import { maxAbsDiff, pointsAround, rng } from '../helpers.js';
import { arbInterpolation, randomAnimation, restOf } from './fixtures.js';

describe('key edits (pure: the old animation is unchanged)', () => {
  it('setKey inserts in time order, or replaces the key at that time keeping its name', () => {
    const a = randomAnimation(1, 3, 'linear');
    const pose = keyLattice(a, 0);
    pose.points[0] += 1;
    const mid = (a.keys[0].time + a.keys[1].time) / 2;
    const b = setKey(a, mid, pose, 'new');
    expect(b.keys.map((k) => k.time)).toEqual([a.keys[0].time, mid, a.keys[1].time, a.keys[2].time]);
    expect(b.keys[1].points).toEqual(pose.points);
    expect(a.keys).toHaveLength(3);
    const c = setKey(b, mid, keyLattice(a, 2));
    expect(c.keys).toHaveLength(4);
    expect(c.keys[1].name).toBe('new');
    expect(c.keys[1].points).toEqual(a.keys[2].points);
  });

  it('setKey at a time between keys makes poseAt there return the new pose', () => {
    fc.assert(fc.property(fc.integer(), arbInterpolation, fc.double({ min: 0, max: 6, noNaN: true }), (seed, interpolation, t) => {
      const a = randomAnimation(seed, 3, interpolation);
      const pose = poseAt(a, t);
      pose.points[5] += 0.25;
      expect(poseAt(setKey(a, t, pose), t).points).toEqual(pose.points);
    }), { numRuns: 40 });
  });

  it('setKey refuses a pose of another shape', () => {
    const a = randomAnimation(1, 2, 'linear');
    expect(() => setKey(a, 0, a.shape.with({ counts: [4, 4, 4] }))).toThrow(/^pose: /);
  });

  it('moveKey re-sorts, and refuses to land on another key', () => {
    const a = randomAnimation(2, 3, 'smooth');
    const b = moveKey(a, 0, a.keys[2].time + 1);
    expect(b.keys.map((k) => k.points)).toEqual([a.keys[1].points, a.keys[2].points, a.keys[0].points]);
    expect(() => moveKey(a, 0, a.keys[1].time)).toThrow(/^time: key 1 is already at/);
    expect(() => moveKey(a, 7, 0)).toThrow(/key index 7 is out of range/);
  });

  it('deleteKey removes one key but never the last', () => {
    const a = randomAnimation(2, 2, 'step');
    const b = deleteKey(a, 0);
    expect(b.keys).toEqual([a.keys[1]]);
    expect(() => deleteKey(b, 0)).toThrow(/^keys: cannot delete the only key/);
  });

  it('withInterpolation validates the name', () => {
    const a = randomAnimation(2, 2, 'step');
    expect(withInterpolation(a, 'smooth').interpolation).toBe('smooth');
    expect(() => withInterpolation(a, 'bezier' as never)).toThrow(/^interpolation: /);
  });
});

describe('keys follow the lattice shape', () => {
  it('resampleAnimation keeps every pose\'s deformation (Bernstein elevation: exact) and so poseAt at every time', () => {
    const random = rng(3);
    const base = new Lattice({ frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 1, 0], [0.2, 0, 1]] }, counts: [3, 3, 3] });
    let a = randomAnimation(4, 3, 'smooth');
    a = resampleAnimation(a, [3, 3, 3], 'bernstein');
    a = reshapeAnimation(a, base);
    const fine = resampleAnimation(a, [5, 4, 6]);
    expect(fine.shape.counts).toEqual([5, 4, 6]);
    expect(maxAbsDiff(fine.shape.points, restOf(fine.shape))).toBe(0);
    const pts = pointsAround(a.shape, random, 100, 0);
    const mesh = (l: Lattice) => { const out = new Float64Array(pts.length); FfdBinding.bind(l, pts).evaluate(l, { positions: out }); return out; };
    for (let s = 0; s <= 10; s++) {
      const t = a.keys[0].time + (s / 10) * (a.keys[2].time - a.keys[0].time);
      expect(maxAbsDiff(mesh(poseAt(fine, t)), mesh(poseAt(a, t)))).toBeLessThan(1e-11);
    }
  });

  it('reshapeAnimation carries each key\'s displacements to a moved rest lattice', () => {
    const a = randomAnimation(6, 2, 'linear');
    const moved = a.shape.with({ frame: { origin: [5, 0, 0], axes: a.shape.frame.axes } });
    const b = reshapeAnimation(a, moved);
    b.keys.forEach((k, i) => {
      const before = keyLattice(a, i).displacements(), after = keyLattice(b, i).displacements();
      expect(maxAbsDiff(before, after)).toBeLessThan(1e-12);
    });
    expect(() => reshapeAnimation(a, a.shape.with({ counts: [2, 2, 2] }))).toThrow(/^lattice: counts 2×2×2 differ/);
  });
});
