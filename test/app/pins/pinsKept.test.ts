import { describe, expect, it } from 'vitest';
import { pinsKept, restBox, type PinObject } from '../../../src/app/pins/pinsKept.js';

const teapot = { kind: 'builtin', name: 'teapot' } as const, sphere = { kind: 'builtin', name: 'sphere' } as const;
const unit = (x: number) => [x - 1, -1, -1, x + 1, 1, 1];
const A: PinObject = { id: 'o1', ref: teapot, box: unit(0) };
const B: PinObject = { id: 'o2', ref: sphere, box: unit(3) };
const onA = [0.5, 1, 0], onB = [3.2, -1, 0.4], nowhere = [10, 10, 10];

describe('pinsKept (which pins a change of the scene\'s objects keeps)', () => {
  it('keeps every pin when no object goes (an object added, a subdivision)', () => {
    expect(pinsKept([...onA, ...nowhere], [A], [A, B])).toEqual([...onA, ...nowhere]);
    expect(pinsKept([...onA, ...onB], [A, B], [{ ...A, box: unit(0.001) }, B])).toEqual([...onA, ...onB]);
  });

  it('drops the pins of an object taken out, whichever object it was, and keeps the others\' in order', () => {
    expect(pinsKept([...onB, ...onA], [A, B], [A])).toEqual(onA);
    expect(pinsKept([...onB, ...onA], [A, B], [B])).toEqual(onB);
    // a pin on the box edge (rounding of the barycentric rest point) counts as on it
    expect(pinsKept([1 + 1e-9, 0, 0], [A, B], [B])).toEqual([]);
  });

  it('keeps a pin that lies on an object staying too, and one on no object', () => {
    const overlapping: PinObject = { id: 'o3', ref: sphere, box: unit(0.5) };
    expect(pinsKept([...onA, ...nowhere], [A, overlapping], [overlapping])).toEqual([...onA, ...nowhere]);
  });

  it('drops every pin when every object goes: another model in the same place, or a new scene', () => {
    expect(pinsKept(onA, [A], [{ ...A, ref: sphere }])).toEqual([]);
    expect(pinsKept(onA, [A], [{ ...B, id: 'o1', box: unit(0) }])).toEqual([]);
    expect(pinsKept(onA, [A], [{ ...A }])).toEqual(onA); // the same model again
  });

  it('restBox bounds a vertex range', () => {
    const rest = [0, 0, 0, 5, 5, 5, -1, 2, 3, 4, -2, 1];
    expect(restBox(rest, 2, 4)).toEqual([-1, -2, 1, 4, 2, 3]);
    expect(restBox(rest, 1, 1)).toEqual([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
  });
});
