import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { FfdBinding, INSIDE_TOLERANCE, Lattice } from '../../../src/core/index.js';
import { STILL_SENTINEL } from '../../../src/three/backends/gpu/deformGlsl.js';
import { encodeBernstein, encodeLocal, encodeLocalCoordinates } from '../../../src/three/backends/gpu/localAttribute.js';
import { pointsAround, randomLattice, rng } from '../../core/helpers.js';

/** Values near the decisions: faces, knots, and just either side of them. */
const nearDecision = (last: number) => fc.tuple(fc.integer({ min: -1, max: last + 1 }), fc.constantFrom(0, 1e-12, -1e-12, 1e-9, -1e-9, 3e-8, -3e-8, 1e-30, -1e-30, 1e-40, -1e-40, 0.25))
  .map(([k, e]) => (k + e) / last);

describe('the encoded local coordinates', () => {
  it('Bernstein: the shader\'s s < 0 and s > 1 (on the float32) are the core\'s float64 answers, and the value moves by < 2e-7', () => {
    fc.assert(fc.property(fc.oneof(fc.double({ min: -2, max: 3, noNaN: true }), nearDecision(1)), (s) => {
      const f = encodeBernstein(s);
      expect(Math.fround(f)).toBe(f);
      expect(f < 0).toBe(s < 0);
      expect(f > 1).toBe(s > 1);
      // the shader's clamp then sees the same clamped value up to float32 rounding
      expect(Math.abs(Math.min(Math.max(f, 0), 1) - Math.min(Math.max(s, 0), 1))).toBeLessThan(2e-7);
    }), { numRuns: 3000 });
  });

  it('local bases: ⌊f⌋ on the float32 is the core\'s cell ⌊s·(n−1)⌋, and f is within 2 ulp of s·(n−1)', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 63 }), fc.oneof(fc.double({ min: -2, max: 3, noNaN: true }), nearDecision(7)), (last, s) => {
      const x = s * last;
      const f = encodeLocal(s, last);
      expect(Math.fround(f)).toBe(f);
      expect(Math.floor(f)).toBe(Math.floor(x));
      expect(Math.abs(f - x)).toBeLessThanOrEqual(Math.max(2.4e-7 * Math.abs(x), 2 ** -125));
    }), { numRuns: 3000 });
  });

  it('keep mode: points the core leaves alone get the sentinel, the others their coordinates', () => {
    const random = rng(5);
    const lattice = randomLattice(random, [3, 4, 5], ['bernstein', 'bspline', 'catmull-rom'], 'keep');
    const points = new Float32Array(pointsAround(lattice, random, 400, 0.4));
    const local = FfdBinding.bind(lattice, points).localCoordinates;
    const encoded = encodeLocalCoordinates(new Float32Array(points.length), lattice, points);
    let still = 0;
    for (let p = 0; p < 400; p++) {
      const inside = [0, 1, 2].every((a) => local[3 * p + a]! >= -INSIDE_TOLERANCE && local[3 * p + a]! <= 1 + INSIDE_TOLERANCE);
      if (!inside) { still++; expect(encoded[3 * p]).toBe(Math.fround(STILL_SENTINEL)); continue; }
      expect(encoded[3 * p]).toBe(encodeBernstein(local[3 * p]!));
      expect(encoded[3 * p + 1]).toBe(encodeLocal(local[3 * p + 1]!, 3));
      expect(encoded[3 * p + 2]).toBe(encodeLocal(local[3 * p + 2]!, 4));
    }
    expect(still).toBeGreaterThan(50);
  });

  it('extend mode: every point is encoded (no sentinel)', () => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 3, 3], basis: 'linear', outside: 'extend' });
    const encoded = encodeLocalCoordinates(new Float32Array(6), lattice, [5, -3, 0.5, 0.5, 0.5, 0.5]);
    expect(Array.from(encoded)).toEqual([10, -6, 1, 1, 1, 1]);
  });
});
