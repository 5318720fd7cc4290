// What a careless or hostile caller hands the animation API: times that are not numbers, hand-made
// animation objects the exported type allows but that are not valid, numbers beyond float64.
import { describe, expect, it } from 'vitest';
import {
  applyPoseAt, keyTangent, keyWeights, parseAnimation, poseAt, posePointsAt, stringifyAnimation, type LatticeAnimation,
} from '../../../src/core/index.js';
import { randomAnimation } from './fixtures.js';
import { ffdErrorMessage as messageOf } from '../ffdErrorMessage.js';


describe('animation guards', () => {
  it.each([NaN, Infinity, -Infinity])('poseAt, posePointsAt, applyPoseAt and keyWeights refuse the time %s', (t) => {
    for (const interpolation of ['linear', 'smooth', 'step'] as const) {
      const a = randomAnimation(3, 3, interpolation);
      const n = a.keys.length, points = new Float64Array(a.shape.points.length);
      for (const work of [
        () => poseAt(a, t),
        () => posePointsAt(points, a, t, new Float64Array(n)),
        () => applyPoseAt(a.shape.clone(), a, t),
        () => keyWeights(new Float64Array(n), a, t),
      ]) expect(messageOf(work)).toBe(`time: expected a finite number of seconds, got ${t}`);
    }
  });

  it('a hand-made animation without keys is an FfdError at every entry point, not a TypeError', () => {
    const a: LatticeAnimation = { ...randomAnimation(4, 2, 'smooth'), keys: [] };
    const expected = 'keys: expected at least one key';
    expect(messageOf(() => poseAt(a, 0))).toBe(expected);
    expect(messageOf(() => keyWeights(new Float64Array(1), a, 0))).toBe(expected);
    expect(messageOf(() => keyTangent(new Float64Array(1), a, 0))).toBe(expected);
    expect(messageOf(() => applyPoseAt(a.shape.clone(), a, 0))).toBe(expected);
  });

  it('a hand-made animation with keys out of order or of another shape is refused naming the key', () => {
    const a = randomAnimation(4, 3, 'linear');
    const swapped: LatticeAnimation = { ...a, keys: [a.keys[1], a.keys[0], a.keys[2]] };
    expect(messageOf(() => poseAt(swapped, 0))).toMatch(/^keys\[1\]\.time: keys must be in strictly increasing time/);
    const short: LatticeAnimation = { ...a, keys: [a.keys[0], { ...a.keys[1], points: new Float64Array(6) }, a.keys[2]] };
    expect(messageOf(() => poseAt(short, 0))).toMatch(/^keys\[1\]\.points: counts 3×3×2 need 18 control points, got 2$/);
  });

  it('a key time or fps beyond float64 (1e400) is named as such, as the lattice reader does, not "got null"', () => {
    const text = stringifyAnimation(randomAnimation(5, 2, 'linear'));
    // JSON.parse reads 1e400 as Infinity (JSON.stringify would write it as null)
    const withTime = text.replace(/"time": [^,]+,/g, (field, offset) => (offset === text.lastIndexOf('"time"') ? '"time": 1e400,' : field));
    expect(messageOf(() => parseAnimation(withTime, 'A.json')))
      .toBe('A.json: keys[1].time: expected a finite number of seconds ≥ 0, got a number out of float64 range (beyond ±1.7976931348623157e308)');
    const withFps = text.replace(/"fps": [^,]+,/, '"fps": -1e400,');
    expect(messageOf(() => parseAnimation(withFps, 'A.json')))
      .toBe('A.json: fps: expected a positive number, got a negative number out of float64 range (beyond ±1.7976931348623157e308)');
  });
});
