import { describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, localCoordinates } from '../../../src/core/index.js';
import { pointsAround, randomLattice, rng } from '../../core/helpers.js';

describe('localCoordinates (core)', () => {
  it('gives the binding\'s own (s,t,u), bit for bit, also chunk by chunk', () => {
    const random = rng(3);
    const lattice = randomLattice(random, [4, 3, 5], ['bspline', 'bernstein', 'linear'], 'keep');
    const points = new Float32Array(pointsAround(lattice, random, 500));
    const expected = FfdBinding.bind(lattice, points).localCoordinates;
    expect(localCoordinates(new Float64Array(points.length), lattice.frame, points)).toEqual(expected);
    const chunk = new Float64Array(3 * 100);
    for (let first = 0; first < 500; first += 100) {
      localCoordinates(chunk, lattice.frame, points, first);
      expect(chunk).toEqual(expected.subarray(3 * first, 3 * (first + 100)));
    }
  });

  it('maps the frame corners to 0 and 1', () => {
    const frame = { origin: [1, 2, 3] as [number, number, number], axes: [[2, 0, 0], [0, 3, 0], [0, 0, 4]] as [[number, number, number], [number, number, number], [number, number, number]] };
    expect(Array.from(localCoordinates(new Float64Array(6), frame, [1, 2, 3, 3, 5, 7]))).toEqual([0, 0, 0, 1, 1, 1]);
  });

  it('names the bad argument', () => {
    const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };
    expect(() => localCoordinates(new Float64Array(4), frame, [0, 0, 0])).toThrow(FfdError);
    expect(() => localCoordinates(new Float64Array(6), frame, [0, 0, 0])).toThrow(/firstPoint/);
  });
});
