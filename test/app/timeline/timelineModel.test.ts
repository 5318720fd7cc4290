import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createAnimation, Lattice, type LatticeAnimation } from '../../../src/core/index.js';
import { advance, editDisposition, playRange, playRangeOf, snapToFrame, stepFrame, timeToX, trackEnd, xToTime } from '../../../src/app/timeline/timelineModel.js';

function animation(times: number[]): LatticeAnimation {
  const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2] });
  return createAnimation({ lattice, keys: times.map((time) => ({ time, points: lattice.points })) });
}

describe('timeline maths', () => {
  it('snaps to frames and steps one frame from the nearest one, never before 0', () => {
    expect(snapToFrame(0.52, 24)).toBe(12 / 24);
    expect(snapToFrame(-1, 24)).toBe(0);
    expect(stepFrame(0.5, 24, 1)).toBe(13 / 24);
    expect(stepFrame(0.51, 24, -1)).toBe(11 / 24);
    expect(stepFrame(0, 24, -1)).toBe(0);
  });

  it('plays from the first key to the last, and only with keys that span time', () => {
    expect(playRange(null)).toBeNull();
    expect(playRange(animation([0.5]))).toBeNull();
    expect(playRange(animation([0.5, 1, 2]))).toEqual([0.5, 2]);
    // several lattices: earliest first key to latest last key; one-key animations span nothing
    expect(playRangeOf([])).toBeNull();
    expect(playRangeOf([animation([0.5]), animation([1])])).toBeNull();
    expect(playRangeOf([animation([0.5, 1]), animation([0.25]), animation([0.75, 3])])).toEqual([0.5, 3]);
  });

  it('advance wraps into [start, end) like a loop (property)', () => {
    fc.assert(fc.property(fc.double({ min: 0, max: 5, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true }),
      fc.double({ min: 0.1, max: 4, noNaN: true }), (start, dt, span) => {
        const t = advance(start, dt, [start, start + span]);
        expect(t).toBeGreaterThanOrEqual(start);
        expect(t).toBeLessThan(start + span + 1e-9);
        // the same phase as the unwrapped time
        const phase = ((dt % span) + span) % span;
        expect(Math.abs(t - start - phase) < 1e-9 || Math.abs(Math.abs(t - start - phase) - span) < 1e-9).toBe(true);
      }));
    expect(advance(0.9, 0.2, [0, 1])).toBeCloseTo(0.1, 12);
    expect(advance(0.2, 0.3, [0, 1])).toBeCloseTo(0.5, 12);
  });

  it('an edit on a key edits it; between keys auto-key keys it, otherwise it is not keyed', () => {
    const a = animation([0, 1]);
    expect(editDisposition(null, 0.5, false)).toBe('none');
    expect(editDisposition(a, 1, false)).toBe('key');
    expect(editDisposition(a, 0.5, true)).toBe('autokey');
    expect(editDisposition(a, 0.5, false)).toBe('unkeyed');
  });

  it('maps time and track x both ways; the track shows a second past the last key', () => {
    expect(trackEnd(null, 0)).toBe(2);
    expect(trackEnd(animation([0, 2.5]), 0)).toBe(4);
    fc.assert(fc.property(fc.double({ min: 0, max: 3, noNaN: true }), (t) => {
      expect(xToTime(timeToX(t, 600, 3), 600, 3)).toBeCloseTo(t, 9);
    }));
    expect(xToTime(-5, 600, 3)).toBe(0);
    expect(xToTime(9999, 600, 3)).toBe(3);
  });
});
