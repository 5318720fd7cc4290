import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { writeCofactorNormal } from '../../src/core/cofactorNormal.js';
import { adjugate, determinant, fromColumns, transformTransposedAt } from '../../src/core/mat3.js';

// thousandths in [-3, 3]: no subnormal products, whose square roots would round away from a unit length
const entry = fc.integer({ min: -3000, max: 3000 }).map((x) => x / 1000);
const vec = fc.tuple(entry, entry, entry);

describe('writeCofactorNormal', () => {
  it('is det J and adj(J)ᵀ·n normalised, as mat3 computes them (J with columns a, b, c)', () => {
    fc.assert(fc.property(vec, vec, vec, vec, fc.nat(4), (a, b, c, n, p) => {
      const J = fromColumns(new Float64Array(9), a, b, c);
      const rest = new Float64Array(15);
      rest.set(n, 3 * p);
      const normals = new Float64Array(15), detJ = new Float64Array(5);
      writeCofactorNormal(p, ...a, ...b, ...c, rest, normals, detJ);
      expect(Math.abs(detJ[p] - determinant(J))).toBeLessThanOrEqual(1e-12 * 27);
      const want = transformTransposedAt(new Float64Array(3), 0, adjugate(new Float64Array(9), J), n, 0);
      const len = Math.hypot(want[0], want[1], want[2]);
      for (let i = 0; i < 3; i++) {
        if (len > 1e-6) expect(Math.abs(normals[3 * p + i] - want[i] / len)).toBeLessThanOrEqual(1e-9 / len);
        else expect(Math.abs(normals[3 * p + i])).toBeLessThanOrEqual(1 + 1e-9); // unit or zero
      }
      if (len === 0) expect([...normals.subarray(3 * p, 3 * p + 3)].map(Math.abs)).toEqual([0, 0, 0]);
    }));
  });

  it('writes only what the target has', () => {
    const rest = Float64Array.of(0, 0, 1);
    const detJ = new Float64Array(1);
    writeCofactorNormal(0, 2, 0, 0, 0, 3, 0, 0, 0, 4, rest, undefined, detJ);
    expect(detJ[0]).toBe(24);
    const normals = new Float32Array(3);
    writeCofactorNormal(0, 2, 0, 0, 0, 3, 0, 0, 0, 4, undefined, normals, undefined);
    expect([...normals]).toEqual([0, 0, 0]); // no rest normals: nothing to transform
    writeCofactorNormal(0, 2, 0, 0, 0, 3, 0, 0, 0, 4, rest, normals, undefined);
    expect([...normals]).toEqual([0, 0, 1]);
  });
});
