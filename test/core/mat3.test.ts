import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  adjugate, copy, create, determinant, fromColumns, identity, invert, multiply, transformAt, transformTransposedAt,
  transformVec3, transpose,
} from '../../src/core/mat3.js';

const entry = fc.double({ min: -10, max: 10, noNaN: true });
const matrix = fc.array(entry, { minLength: 9, maxLength: 9 }).map((a) => Float64Array.from(a));
const vector = fc.array(entry, { minLength: 3, maxLength: 3 });

/** The plain formulas, written from the definitions (row-major a[3r + c]). */
const at = (a: ArrayLike<number>, r: number, c: number) => a[3 * r + c];
function plainProduct(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const out: number[] = [];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += at(a, r, k) * at(b, k, c);
    out.push(s);
  }
  return out;
}
/** det by the rule of Sarrus. */
function sarrus(a: ArrayLike<number>): number {
  return at(a, 0, 0) * at(a, 1, 1) * at(a, 2, 2) + at(a, 0, 1) * at(a, 1, 2) * at(a, 2, 0) + at(a, 0, 2) * at(a, 1, 0) * at(a, 2, 1)
    - at(a, 0, 2) * at(a, 1, 1) * at(a, 2, 0) - at(a, 0, 0) * at(a, 1, 2) * at(a, 2, 1) - at(a, 0, 1) * at(a, 1, 0) * at(a, 2, 2);
}
function scaleOf(a: ArrayLike<number>): number {
  let m = 1;
  for (let i = 0; i < 9; i++) m = Math.max(m, Math.abs(a[i]));
  return m;
}
function close(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): void {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i])).toBeLessThanOrEqual(tol);
}

describe('mat3', () => {
  it('determinant agrees with the rule of Sarrus', () => {
    fc.assert(fc.property(matrix, (a) => {
      expect(Math.abs(determinant(a) - sarrus(a))).toBeLessThanOrEqual(1e-12 * scaleOf(a) ** 3);
    }));
  });

  it('A·adj(A) = adj(A)·A = det(A)·I', () => {
    fc.assert(fc.property(matrix, (a) => {
      const adj = adjugate(new Float64Array(9), a);
      const d = determinant(a), tol = 1e-12 * scaleOf(a) ** 3;
      const dI = [d, 0, 0, 0, d, 0, 0, 0, d];
      close(plainProduct(a, adj), dI, tol);
      close(plainProduct(adj, a), dI, tol);
    }));
  });

  it('multiply is the plain row-by-column product and may alias its output', () => {
    fc.assert(fc.property(matrix, matrix, (a, b) => {
      const want = plainProduct(a, b), tol = 1e-12 * scaleOf(a) * scaleOf(b);
      close(multiply(new Float64Array(9), a, b), want, tol);
      close(multiply(copy(new Float64Array(9), a), a.slice(), b), want, tol);
      const c = a.slice();
      close(multiply(c, c, b), want, tol);
    }));
  });

  it('invert gives A·A⁻¹ = I on well-conditioned matrices, and null on singular ones', () => {
    fc.assert(fc.property(matrix, (m) => {
      const a = m.map((x, i) => x + (i % 4 === 0 ? 40 : 0)); // diagonally dominant: far from singular
      const inv = invert(new Float64Array(9), a)!;
      expect(inv).not.toBeNull();
      close(plainProduct(a, inv), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12);
      const self = a.slice();
      close(invert(self, self)!, inv, 0); // in place
    }));
    fc.assert(fc.property(vector, vector, entry, entry, (u, v, s, t) => {
      // third column a combination of the first two: exactly singular only when the arithmetic is exact
      const w = [s * u[0] + t * v[0], s * u[1] + t * v[1], s * u[2] + t * v[2]];
      const a = fromColumns(new Float64Array(9), u, v, w);
      if (determinant(a) === 0) expect(invert(new Float64Array(9), a)).toBeNull();
    }));
    const out = Float64Array.of(7, 7, 7, 7, 7, 7, 7, 7, 7);
    expect(invert(out, [1, 2, 3, 2, 4, 6, 0, 1, 5])).toBeNull();
    expect([...out]).toEqual([7, 7, 7, 7, 7, 7, 7, 7, 7]); // untouched
    expect(invert(out, [NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toBeNull();
  });

  it('inversion, adjugate and determinant commute with transposition (so column-major callers can use them)', () => {
    fc.assert(fc.property(matrix, (a) => {
      const at = transpose(new Float64Array(9), a);
      // equal as formulas; the sums may round in another order
      expect(Math.abs(determinant(at) - determinant(a))).toBeLessThanOrEqual(1e-12 * scaleOf(a) ** 3);
      close(adjugate(new Float64Array(9), at), transpose(new Float64Array(9), adjugate(new Float64Array(9), a)), 0);
      const inv = invert(new Float64Array(9), a), invT = invert(new Float64Array(9), at);
      if (inv && invT && Math.abs(determinant(a)) > 1) { // away from singular: the two roundings stay close
        close(invT, transpose(new Float64Array(9), inv), 1e-8 * scaleOf(inv));
      }
    }));
  });

  it('transpose twice is the identity map, also in place', () => {
    fc.assert(fc.property(matrix, (a) => {
      const b = a.slice();
      transpose(b, b);
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(b[3 * r + c]).toBe(a[3 * c + r]);
      expect([...transpose(b, b)]).toEqual([...a]);
    }));
  });

  it('transforms: m·v, mᵀ·v, strided and aliased', () => {
    fc.assert(fc.property(matrix, vector, (m, v) => {
      const want = [0, 1, 2].map((r) => at(m, r, 0) * v[0] + at(m, r, 1) * v[1] + at(m, r, 2) * v[2]);
      const wantT = [0, 1, 2].map((c) => at(m, 0, c) * v[0] + at(m, 1, c) * v[1] + at(m, 2, c) * v[2]);
      close(transformVec3([0, 0, 0], m, v), want, 0);
      const buf = new Float64Array(8);
      buf.set(v, 4);
      transformAt(buf, 1, m, buf, 4);
      close(buf.subarray(1, 4), want, 0);
      const same = Float64Array.from(v);
      close(transformTransposedAt(same, 0, m, same, 0), wantT, 0);
    }));
  });

  it('create, identity, copy and fromColumns', () => {
    expect([...create()]).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect([...identity(new Float64Array(9).fill(3))]).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect([...copy(new Float64Array(9), [1, 2, 3, 4, 5, 6, 7, 8, 9])]).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect([...fromColumns(new Float64Array(9), [1, 2, 3], [4, 5, 6], [7, 8, 9])]).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9]);
  });
});
