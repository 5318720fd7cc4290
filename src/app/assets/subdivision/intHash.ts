/**
 * Small open-addressing hash helpers over typed arrays (no JS Map of strings in the hot paths).
 * Tables have a power-of-two size; -1 marks an empty slot.
 */

export function tableSizeFor(entries: number): number {
  let size = 16;
  while (size < entries * 2) size *= 2;
  return size;
}

/** A 32-bit mix of up to three integers (any sign). */
export function hash3(a: number, b: number, c: number): number {
  let h = Math.imul(a | 0, 0x9e3779b1) ^ Math.imul(b | 0, 0x85ebca77) ^ Math.imul(c | 0, 0xc2b2ae3d);
  h ^= h >>> 15;
  h = Math.imul(h, 0x2c1b3c6d);
  h ^= h >>> 12;
  return h >>> 0;
}

/** Interns pairs of non-negative integers: id(a, b) gives 0, 1, 2, ... in first-seen order. */
export class PairIds {
  private keys: Int32Array;
  private ids: Int32Array;
  private mask: number;
  count = 0;

  constructor(capacity: number) {
    const size = tableSizeFor(capacity);
    this.keys = new Int32Array(size * 2).fill(-1);
    this.ids = new Int32Array(size);
    this.mask = size - 1;
  }

  id(a: number, b: number): number {
    const keys = this.keys;
    let slot = hash3(a, b, 0) & this.mask;
    for (;;) {
      const k = keys[2 * slot];
      if (k === -1) {
        keys[2 * slot] = a;
        keys[2 * slot + 1] = b;
        this.ids[slot] = this.count;
        if (++this.count * 4 > 3 * (this.mask + 1)) this.grow();
        return this.count - 1;
      }
      if (k === a && keys[2 * slot + 1] === b) return this.ids[slot];
      slot = (slot + 1) & this.mask;
    }
  }

  private grow(): void {
    const oldKeys = this.keys, oldIds = this.ids;
    const size = 2 * (this.mask + 1);
    this.keys = new Int32Array(size * 2).fill(-1);
    this.ids = new Int32Array(size);
    this.mask = size - 1;
    for (let i = 0; i < oldIds.length; i++) {
      const a = oldKeys[2 * i];
      if (a === -1) continue;
      const b = oldKeys[2 * i + 1];
      let slot = hash3(a, b, 0) & this.mask;
      while (this.keys[2 * slot] !== -1) slot = (slot + 1) & this.mask;
      this.keys[2 * slot] = a;
      this.keys[2 * slot + 1] = b;
      this.ids[slot] = oldIds[i];
    }
  }
}
