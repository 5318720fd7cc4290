import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { PendingChanges } from '../../../src/app/pointEdit/pendingChanges.js';

describe('PendingChanges', () => {
  it('keeps each moved index once, in first-moved order, and empties on take', () => {
    const p = new PendingChanges();
    p.reset(10);
    p.add([3, 1]);
    p.add([1, 7, 3]);
    expect(p.size).toBe(3);
    expect(p.take()).toEqual([3, 1, 7]);
    expect(p.size).toBe(0);
    p.add([1]);
    expect(p.take()).toEqual([1]); // taken indices can be added again
  });

  it('matches a plain Set over random edit sequences', () => {
    fc.assert(fc.property(fc.array(fc.array(fc.integer({ min: 0, max: 19 }), { maxLength: 6 }), { maxLength: 12 }), fc.integer({ min: 1, max: 5 }), (batches, takeEvery) => {
      const p = new PendingChanges();
      p.reset(20);
      let ref = new Set<number>();
      batches.forEach((b, n) => {
        p.add(b);
        for (const i of b) ref.add(i);
        if (n % takeEvery === 0) {
          expect(p.take()).toEqual([...ref]);
          ref = new Set();
        }
      });
      expect(p.take()).toEqual([...ref]);
    }));
  });

  it('reset drops what was pending; indices outside the lattice are refused', () => {
    const p = new PendingChanges();
    p.reset(4);
    p.add([2]);
    p.reset(8);
    expect(p.take()).toEqual([]);
    expect(() => p.add([8])).toThrow(/out of range/);
    expect(() => p.add([-1])).toThrow(/out of range/);
  });
});
