import { describe, expect, it } from 'vitest';
import { PinSet } from '../../../src/app/pins/pinSet.js';

describe('PinSet', () => {
  it('adds, removes, clears and round-trips through flat arrays', () => {
    const pins = new PinSet();
    pins.add([1, 2, 3]);
    pins.add([4, 5, 6]);
    expect(pins.count).toBe(2);
    expect(pins.get(1)).toEqual([4, 5, 6]);
    const flat = pins.toArray();
    flat[0] = 99; // a copy: snapshots never alias the live set
    expect(pins.get(0)).toEqual([1, 2, 3]);
    pins.remove(0);
    expect(pins.toArray()).toEqual([4, 5, 6]);
    expect(() => pins.remove(3)).toThrow(RangeError);
    const other = new PinSet();
    other.set(pins.toArray());
    expect(other.equals(pins.toArray())).toBe(true);
    pins.clear();
    expect(pins.count).toBe(0);
    expect(pins.equals(undefined)).toBe(true);
  });

  it('drops non-finite pins and a trailing partial triple when showing a document', () => {
    const pins = new PinSet();
    pins.set([0, 0, 0, NaN, 1, 1, 2, 2, 2, 7]);
    expect(pins.toArray()).toEqual([0, 0, 0, 2, 2, 2]);
  });
});
