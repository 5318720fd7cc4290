import { describe, expect, it } from 'vitest';
import { allLocked, decodeLocks, encodeLocks, withLock } from '../../../src/app/pointEdit/locks.js';

describe('locks', () => {
  it('encode as one digit per point, nothing for no locks, and decode back', () => {
    expect(encodeLocks(new Uint8Array(4))).toBe('');
    const l = Uint8Array.from([0, 1, 6, 7]);
    expect(encodeLocks(l)).toBe('0167');
    expect(Array.from(decodeLocks('0167', 4))).toEqual([0, 1, 6, 7]);
    // wrong length (another lattice) or junk: no locks rather than the wrong points locked
    expect(Array.from(decodeLocks('0167', 5))).toEqual([0, 0, 0, 0, 0]);
    expect(Array.from(decodeLocks('01x7', 4))).toEqual([0, 0, 0, 0]);
    expect(Array.from(decodeLocks(undefined, 2))).toEqual([0, 0]);
  });

  it('withLock sets and clears one axis bit on the given points, null when nothing changes', () => {
    const l = new Uint8Array(3);
    const a = withLock(l, [0, 2], 1, true)!;
    expect(Array.from(a)).toEqual([2, 0, 2]);
    expect(Array.from(l)).toEqual([0, 0, 0]); // input untouched
    expect(withLock(a, [0, 2], 1, true)).toBeNull();
    expect(Array.from(withLock(a, [0], 1, false)!)).toEqual([0, 0, 2]);
    expect(allLocked(a, [0, 2], 1)).toBe(true);
    expect(allLocked(a, [0, 1], 1)).toBe(false);
    expect(allLocked(a, [], 1)).toBe(false);
    expect(() => withLock(l, [3], 0, true)).toThrow(/out of range/);
  });
});
