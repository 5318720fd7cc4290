import { describe, expect, it } from 'vitest';
import { modalHeaderPlace } from '../../../../src/app/tools/modal/modalHeaderPlace.js';

// a 600 px canvas, a 24 px header 48 px from the top (or 12 px from the bottom), 10 px margin
const place = (...ys: number[]) => modalHeaderPlace(ys.map((y) => [300, y] as const), 600, 24, 48, 12);

describe('modalHeaderPlace', () => {
  it('stays at the top unless something it must not cover is in its band (with the margin)', () => {
    expect(place(300)).toBe('top');
    expect(place(37)).toBe('top'); // above the band and its margin
    expect(place(38)).toBe('bottom');
    expect(place(60)).toBe('bottom');
    expect(place(82)).toBe('bottom');
    expect(place(83)).toBe('top');
  });

  it('goes to the bottom for any one of the points, and back to the top when the bottom band is taken too', () => {
    expect(place(300, 60)).toBe('bottom');
    expect(place(60, 580)).toBe('top');
  });
});
