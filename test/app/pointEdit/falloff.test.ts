import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FALLOFF_SHAPES, falloffWeight, proportionalWeights } from '../../../src/app/pointEdit/falloff.js';

/** Plain reference: Blender's formulas written out per shape, x = 1 - d/r. */
function reference(shape: string, t: number): number {
  if (t >= 1) return 0;
  const x = 1 - Math.max(0, t);
  return ({
    smooth: 3 * x ** 2 - 2 * x ** 3, sphere: Math.sqrt(2 * x - x ** 2), root: Math.sqrt(x),
    sharp: x ** 2, linear: x, constant: 1,
  } as Record<string, number>)[shape]!;
}

describe('falloffWeight', () => {
  it('matches the formulas, 1 at the centre, 0 at and beyond the radius', () => {
    for (const shape of FALLOFF_SHAPES) {
      expect(falloffWeight(shape, 0)).toBe(1);
      expect(falloffWeight(shape, 1)).toBe(0);
      expect(falloffWeight(shape, 2)).toBe(0);
      expect(falloffWeight(shape, Number.NaN)).toBe(0);
      for (const t of [0.1, 0.25, 0.5, 0.9]) expect(falloffWeight(shape, t)).toBeCloseTo(reference(shape, t), 14);
    }
    expect(falloffWeight('smooth', 0.5)).toBeCloseTo(0.5, 14);
    expect(falloffWeight('linear', 0.25)).toBe(0.75);
  });

  it('stays at most 1 just inside the selection (3x² − 2x³ rounds past 1 at x = 1 − 3e-16)', () => {
    for (const shape of FALLOFF_SHAPES) expect(falloffWeight(shape, 2.775557561562892e-16)).toBeLessThanOrEqual(1);
  });

  it('is in [0, 1] and never increases with distance', () => {
    fc.assert(fc.property(fc.constantFrom(...FALLOFF_SHAPES), fc.double({ min: 0, max: 1.5, noNaN: true }), fc.double({ min: 0, max: 1.5, noNaN: true }), (shape, a, b) => {
      const [near, far] = a <= b ? [a, b] : [b, a];
      const wn = falloffWeight(shape, near), wf = falloffWeight(shape, far);
      return wn >= 0 && wn <= 1 && wf >= 0 && wf <= 1 && wf <= wn + 1e-15;
    }));
  });
});

describe('proportionalWeights', () => {
  const rest = Float64Array.from([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 0, 4, 0]); // a row of 4 and one far point

  it('weighs each point by the falloff of its distance to the nearest selected point', () => {
    const w = proportionalWeights(new Float64Array(5), rest, [0], 2, 'linear');
    expect(Array.from(w)).toEqual([1, 0.5, 0, 0, 0]);
    const two = proportionalWeights(new Float64Array(5), rest, [0, 3], 2, 'linear');
    expect(Array.from(two)).toEqual([1, 0.5, 0.5, 1, 0]);
    const c = proportionalWeights(new Float64Array(5), rest, [1], 1.5, 'constant');
    expect(Array.from(c)).toEqual([1, 1, 1, 0, 0]);
  });

  it('radius 0 moves only the selection; bad input is refused', () => {
    expect(Array.from(proportionalWeights(new Float64Array(5), rest, [2], 0, 'smooth'))).toEqual([0, 0, 1, 0, 0]);
    expect(() => proportionalWeights(new Float64Array(6), rest, [0], 1, 'smooth')).toThrow(/rest points/);
    expect(() => proportionalWeights(new Float64Array(5), rest, [0], -1, 'smooth')).toThrow(/radius/);
  });
});
