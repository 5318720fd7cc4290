import { describe, expect, it } from 'vitest';
import { Lattice } from '../../../../src/core/index.js';
import { DEFAULT_TRANSFORM, effectiveRadius, pivotFor, unitAxes } from '../../../../src/app/tools/transform/transformSettings.js';
import { viewPosition } from '../../../../src/app/viewport/views.js';

const lattice = () => new Lattice({ counts: [2, 2, 2], frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 3, 0], [0, 0, 6]] } });

describe('pivot and transform settings', () => {
  it('median is the centroid, individual the centroid with the per-point flag, cursor the cursor; none without a selection', () => {
    const l = lattice();
    const a = l.index(0, 0, 0), b = l.index(1, 1, 1);
    expect(pivotFor('median', l, [a, b], [9, 9, 9])).toEqual({ point: [1, 1.5, 3], individual: false });
    expect(pivotFor('individual', l, [a, b], [9, 9, 9])).toEqual({ point: [1, 1.5, 3], individual: true });
    expect(pivotFor('cursor', l, [a], [9, 8, 7])).toEqual({ point: [9, 8, 7], individual: false });
    expect(pivotFor('median', l, [], [0, 0, 0])).toBeNull();
  });

  it('the default radius is a third of the lattice size; unit axes', () => {
    expect(effectiveRadius(DEFAULT_TRANSFORM, lattice().frame)).toBe(2);
    expect(effectiveRadius({ ...DEFAULT_TRANSFORM, radius: 0.5 }, lattice().frame)).toBe(0.5);
    expect(unitAxes(lattice().frame)).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  });

  it('numpad views put the camera on the view axis at the same distance', () => {
    expect(viewPosition('front', [1, 2, 3], 5)).toEqual([1, 2, 8]);
    expect(viewPosition('left', [0, 0, 0], 2)).toEqual([-2, 0, 0]);
    const top = viewPosition('top', [0, 0, 0], 4);
    expect(Math.hypot(...top)).toBeCloseTo(4, 12);
    expect(top[1]).toBeCloseTo(4, 6);
    expect(top[2]).toBeGreaterThan(0); // nudged so the screen's up is -z
  });
});
