import { describe, expect, it } from 'vitest';
import { sameWeights, WEIGHT_CHUNK, weightsFromRecord } from '../../../src/app/document/weightsDoc.js';
import { ModelWeights } from '../../../src/app/weights/modelWeights.js';

describe('ModelWeights', () => {
  const n = 2 * WEIGHT_CHUNK + 10;

  it('a snapshot copies only the chunks written since the last one', () => {
    const w = ModelWeights.ones(n);
    const a = w.snapshot();
    expect(w.snapshot()).toBe(a); // nothing changed: the same document value
    w.values[WEIGHT_CHUNK + 3] = 0.25;
    w.touched(WEIGHT_CHUNK + 3);
    const b = w.snapshot();
    expect(b).not.toBe(a);
    expect(b.chunks[0]).toBe(a.chunks[0]);
    expect(b.chunks[2]).toBe(a.chunks[2]);
    expect(b.chunks[1]).not.toBe(a.chunks[1]);
    expect(a.chunks[1]![3]).toBe(1); // the older snapshot is unchanged
    expect(b.chunks[1]![3]).toBe(0.25);
    expect(sameWeights(a, b)).toBe(false);
    expect(b.chunks.map((c) => c.length)).toEqual([WEIGHT_CHUNK, WEIGHT_CHUNK, 10]);
  });

  it('adopt puts an older snapshot back and says which chunks changed; undefined is all ones', () => {
    const w = ModelWeights.ones(n);
    const a = w.snapshot();
    w.values[5] = 0; w.touched(5);
    w.strength = 0.5;
    const b = w.snapshot();
    expect(w.adopt(b)).toBeNull();
    expect(w.adopt(a)).toEqual([0]);
    expect(w.values[5]).toBe(1);
    expect(w.strength).toBe(1);
    expect(w.snapshot()).toBe(a);
    expect(w.adopt(b)).toEqual([0]);
    expect(w.values[5]).toBe(0);
    expect(w.adopt(undefined)).toEqual([0, 1, 2]);
    expect(w.values.every((x) => x === 1)).toBe(true);
  });

  it('binds nothing while every vertex would move fully', () => {
    const w = ModelWeights.ones(4);
    expect(w.bindOptions()).toBeUndefined();
    w.invert = true;
    expect(w.bindOptions()).toEqual({ weights: w.values, strength: 1, invertWeights: true });
  });
});

describe('weightsFromRecord', () => {
  const good = { count: 3, chunks: [new Float32Array([0, 0.5, 1])], strength: 0.5, invert: false };
  it('takes Float32Array chunks and ArrayBuffers (a session file) alike', () => {
    expect(weightsFromRecord(good)).toEqual(good);
    const fromJson = weightsFromRecord({ ...good, chunks: [new Float32Array([0, 0.5, 1]).buffer] });
    expect(Array.from(fromJson!.chunks[0]!)).toEqual([0, 0.5, 1]);
  });
  it('refuses a wrong count, a value outside [0, 1], a NaN, a bad strength', () => {
    expect(weightsFromRecord({ ...good, count: 4 })).toBeUndefined();
    expect(weightsFromRecord({ ...good, chunks: [new Float32Array([0, 1.5, 1])] })).toBeUndefined();
    expect(weightsFromRecord({ ...good, chunks: [new Float32Array([0, NaN, 1])] })).toBeUndefined();
    expect(weightsFromRecord({ ...good, strength: Infinity })).toBeUndefined();
    expect(weightsFromRecord(null)).toBeUndefined();
  });
});
