// Mean value and Green coordinates: the plain references against identities (rest, affine maps for
// MVC, similarities for Green), on random star-shaped and non-star-shaped cages, on the cage
// surface, and the fast binding against the references (full evaluation and edits; 1e-10 of the
// diagonal: the two sum in different orders, and near a face the terms are large and cancel).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cageDiagonal, type Cage } from '../../../src/core/cage/cage.js';
import { CageBinding, type CageCoordinates } from '../../../src/core/cage/cageBinding.js';
import { greenCoordinatesReference, greenDeformReference } from '../../../src/core/cage/greenReference.js';
import { mvcDeformReference, mvcWeightsReference } from '../../../src/core/cage/mvcReference.js';
import type { Vec3 } from '../../../src/core/index.js';
import { rng } from '../helpers.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';
import { bumpySphere, cup, icosphere, posedBy } from './cages.js';

type Map3 = (p: Vec3) => Vec3;
const reference = (kind: CageCoordinates) => (kind === 'mvc' ? mvcDeformReference : greenDeformReference);

function affine(random: () => number): Map3 {
  const m = Array.from({ length: 12 }, () => 2 * random() - 1);
  m[0] += 1.5; m[5] += 1.5; m[10] += 1.5; // keep it well away from singular
  return (p) => [0, 1, 2].map((r) => m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3]) as Vec3;
}

/** A rotation (from a random unit quaternion), a scale in [0.5, 2] and a translation. */
function similarity(random: () => number): Map3 {
  let q = [0, 1, 2, 3].map(() => 2 * random() - 1);
  const l = Math.hypot(...q); q = q.map((x) => x / l);
  const [w, x, y, z] = q, s = 0.5 + 1.5 * random(), t = [0, 1, 2].map(() => 2 * random() - 1);
  const R = [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)];
  return (p) => [0, 1, 2].map((r) => s * (R[3 * r] * p[0] + R[3 * r + 1] * p[1] + R[3 * r + 2] * p[2]) + t[r]) as Vec3;
}

/** Points inside a cage star-shaped about the origin: a random surface point pulled toward the origin. */
function starInside(cage: Cage, random: () => number, n: number): Vec3[] {
  return Array.from({ length: n }, () => {
    const f = Math.floor(random() * cage.triangles.length / 3);
    let a = random(), b = random();
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    const t = 0.05 + 0.9 * random(), v = cage.vertices, tri = cage.triangles;
    return [0, 1, 2].map((k) => t * ((1 - a - b) * v[3 * tri[3 * f] + k] + a * v[3 * tri[3 * f + 1] + k] + b * v[3 * tri[3 * f + 2] + k])) as Vec3;
  });
}

/** Points inside the cup: its floor slab and its walls (the well is outside). */
function cupInside(random: () => number, n: number): Vec3[] {
  const u = () => 2 * random() - 1;
  return Array.from({ length: n }, (_, i) => (i % 2 === 0 ? [0.95 * u(), 0.95 * u(), -0.95 + 0.3 * random()] : [0.6 + 0.3 * random(), 0.9 * u(), -0.5 + 1.1 * random() * 0.5]) as Vec3);
}

function expectNear(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): void {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  expect(worst).toBeLessThanOrEqual(tol);
}

describe('mean value coordinates (reference)', () => {
  it('sum to 1, reproduce the rest cage and affine maps, inside and outside, on convex and non-convex cages', () => {
    const random = rng(1);
    for (const cage of [icosphere(1), bumpySphere(random), cup()]) {
      const d = cageDiagonal(cage.vertices);
      // within the cage's box: 1e-12 of the diagonal; a point a diagonal away loses a digit (the weights cancel)
      const points = [...starInside(icosphere(0), random, 5), [0, 0, 0.2] as Vec3, [3, 0.5, -1] as Vec3];
      for (let trial = 0; trial < 3; trial++) {
        const map = affine(random), posed = posedBy(cage, map);
        points.forEach((x, i) => {
          const tol = (i === points.length - 1 ? 1e-11 : 1e-12) * d;
          const w = mvcWeightsReference(cage, x);
          expect(Math.abs(w.reduce((s, v) => s + v, 0) - 1)).toBeLessThan(1e-13);
          expectNear(mvcDeformReference(cage, cage.vertices, x), x, tol);
          expectNear(mvcDeformReference(cage, posed, x), map(x), tol * 4);
        });
      }
    }
  });

  it('takes the exact limit on a face and at a vertex', () => {
    const cage = icosphere(1), v = cage.vertices, t = cage.triangles, map = affine(rng(2)), posed = posedBy(cage, map);
    const onFace = [0, 1, 2].map((k) => 0.2 * v[3 * t[9] + k] + 0.3 * v[3 * t[10] + k] + 0.5 * v[3 * t[11] + k]) as Vec3;
    const w = mvcWeightsReference(cage, onFace);
    expect([w[t[9]], w[t[10]], w[t[11]]].map((x) => Number(x.toFixed(12)))).toEqual([0.2, 0.3, 0.5]);
    expectNear(mvcDeformReference(cage, posed, onFace), map(onFace), 1e-12 * cageDiagonal(v) * 4);
    const vertex: Vec3 = [v[21], v[22], v[23]];
    expect(mvcDeformReference(cage, posed, vertex)).toEqual([posed[21], posed[22], posed[23]]);
  });
});

describe('Green coordinates (reference)', () => {
  it('Σφ = 1 and Σφ v + Σψ n = η inside; similarities reproduced; outside points stay', () => {
    const random = rng(3);
    for (const cage of [icosphere(1), bumpySphere(random), cup()]) {
      const d = cageDiagonal(cage.vertices);
      const inside = cage.vertices.length === icosphere(1).vertices.length ? starInside(cage, random, 6) : cupInside(random, 6);
      for (const x of inside) {
        const g = greenCoordinatesReference(cage, x);
        expect(g.inside).toBe(true);
        expect(Math.abs(g.phi.reduce((s, v) => s + v, 0) - 1)).toBeLessThan(1e-12);
        expectNear(greenDeformReference(cage, cage.vertices, x), x, 1e-12 * d);
        for (let trial = 0; trial < 3; trial++) {
          const map = similarity(random);
          expectNear(greenDeformReference(cage, posedBy(cage, map), x), map(x), 1e-12 * d * 4);
        }
      }
      const outside: Vec3 = [5, 0.3, -0.2];
      expect(greenCoordinatesReference(cage, outside).inside).toBe(false);
      expect(greenDeformReference(cage, posedBy(cage, similarity(random)), outside)).toEqual(outside);
    }
  });

  it('takes the limit from inside on a face, an edge and at a vertex: the identity and similarities hold there', () => {
    const cage = icosphere(1), v = cage.vertices, t = cage.triangles, d = cageDiagonal(v), map = similarity(rng(4));
    const mix = (f: number, b: Vec3) => [0, 1, 2].map((k) => b[0] * v[3 * t[3 * f] + k] + b[1] * v[3 * t[3 * f + 1] + k] + b[2] * v[3 * t[3 * f + 2] + k]) as Vec3;
    for (const x of [mix(5, [0.2, 0.3, 0.5]), mix(7, [0.6, 0.4, 0]), [v[21], v[22], v[23]] as Vec3]) {
      expectNear(greenDeformReference(cage, v, x), x, 1e-12 * d);
      expectNear(greenDeformReference(cage, posedBy(cage, map), x), map(x), 1e-12 * d * 4);
    }
  });
});

describe('CageBinding (fast path)', () => {
  it('refuses an output that shares memory with the bound points, and a posed cage of another size', () => {
    const cage = icosphere(1), points = new Float64Array([0.1, 0.2, 0.3, 0, 0, 0]);
    expect(ffdErrorMessage(() => CageBinding.bind(cage, points, 'mvc', cage.vertices, points))).toMatch(/^out: must not share memory with the bound points/);
    const binding = CageBinding.bind(cage, points, 'green');
    expect(ffdErrorMessage(() => binding.evaluate(cage.vertices.subarray(3), points.slice()))).toBe('posed cage: 41 vertices, the cage has 42');
    expect(ffdErrorMessage(() => binding.edit(cage.vertices, points.slice(), [42]))).toBe('moved vertex 42 is not a cage vertex (0..41)');
  });

  it('keeps at most 32 bytes a point whatever the cage size (no point × vertex table)', () => {
    for (const kind of ['mvc', 'green'] as const) {
      for (const cage of [icosphere(1), icosphere(3)]) { // 42 and 642 vertices: a float32 table would be 168 and 2568 B a point
        // after a one-vertex edit too (MVC then keeps that vertex's weights)
        const bytes = (n: number) => {
          const points = Float64Array.from({ length: 3 * n }, (_, i) => 0.1 * Math.sin(i)), binding = CageBinding.bind(cage, points, kind);
          const posed = cage.vertices.slice(); posed[3] += 0.1;
          binding.edit(posed, points.slice(), [1]);
          return binding.retainedBytes();
        };
        expect((bytes(400) - bytes(200)) / 200).toBeLessThanOrEqual(32);
      }
    }
  });

  it('mvc: a point the full pass gives the robust path (in a face\'s plane) and an edit the fast one agree with the reference', () => {
    // the two paths' weights must share one scale: the edit divides the fast path's sum by the robust path's W
    const cage = icosphere(1), v = cage.vertices, t = cage.triangles, d = cageDiagonal(v), f = 3;
    const corner = (c: number) => [0, 1, 2].map((k) => v[3 * t[3 * f + c] + k]);
    const [a, b, c] = [corner(0), corner(1), corner(2)];
    // beyond edge (b, c) in the face's plane, outside the cage
    const x = [0, 1, 2].map((k) => a[k] + 2.5 * ((b[k] + c[k]) / 2 - a[k])) as Vec3;
    const points = Float64Array.from(x), out = points.slice();
    const binding = CageBinding.bind(cage, points, 'mvc');
    const far = Array.from({ length: v.length / 3 }, (_, j) => j).find((j) => ![t[3 * f], t[3 * f + 1], t[3 * f + 2]].includes(j) && Math.hypot(v[3 * j] - x[0], v[3 * j + 1] - x[1], v[3 * j + 2] - x[2]) > 1.5)!;
    const posed = v.slice();
    posed[3 * far] += 0.2; posed[3 * far + 2] -= 0.1;
    binding.edit(posed, out, [far]);
    expectNear(out, mvcDeformReference(cage, posed, x), 1e-10 * d);
  });

  it('mvc: a drag (one vertex edited again and again, then another, then several) agrees with the reference at every step', () => {
    const random = rng(12), cage = bumpySphere(random, 1, 0.25), v = cage.vertices, t = cage.triangles, d = cageDiagonal(v);
    const onFace = [0, 1, 2].map((k) => 0.2 * v[3 * t[6] + k] + 0.3 * v[3 * t[7] + k] + 0.5 * v[3 * t[8] + k]) as Vec3;
    const pts: Vec3[] = [...starInside(cage, random, 30), onFace, [v[3 * t[6]], v[3 * t[6] + 1], v[3 * t[6] + 2]], [1.5, -0.4, 0.9]];
    const points = Float64Array.from(pts.flat()), out = points.slice();
    const binding = CageBinding.bind(cage, points, 'mvc');
    const posed = v.slice();
    for (const moved of [[t[6]], [t[6]], [t[6]], [t[7]], [t[6]], [t[6], t[7], 3]]) {
      for (const j of moved) for (let a = 0; a < 3; a++) posed[3 * j + a] += 0.05 * (2 * random() - 1);
      binding.edit(posed, out, moved);
      pts.forEach((x, i) => expectNear(out.subarray(3 * i, 3 * i + 3), mvcDeformReference(cage, posed, x), 1e-10 * d));
    }
  });

  for (const kind of ['mvc', 'green'] as const) {
    it(`${kind}: full evaluation and one- and many-vertex edits agree with the reference on random cages (fast-check)`, () => {
      fc.assert(fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), fc.boolean(), (seed, star) => {
        const random = rng(seed);
        const cage = star ? bumpySphere(random, 1, 0.25) : cup(-0.3 - 0.5 * random());
        const d = cageDiagonal(cage.vertices);
        const inside = star ? starInside(cage, random, 12) : cupInside(random, 12);
        const extra: Vec3[] = kind === 'mvc' ? [[2, 1, 0.5], [0, 0, 0.5]] : [[2, 1, 0.5]];
        const pts = [...inside, ...extra];
        const points = Float64Array.from(pts.flat());
        const out = points.slice();
        const binding = CageBinding.bind(cage, points, kind);
        // a random pose: every vertex jiggled
        const posed = cage.vertices.map((x) => x + 0.1 * (2 * random() - 1));
        binding.evaluate(posed, out);
        pts.forEach((x, i) => expectNear(out.subarray(3 * i, 3 * i + 3), reference(kind)(cage, posed, x), 1e-10 * d));
        // edits: one vertex, then three, from the previous result
        const edited = posed.slice();
        for (const moved of [[Math.floor(random() * cage.vertices.length / 3)], [0, 5, 9]]) {
          for (const j of moved) for (let a = 0; a < 3; a++) edited[3 * j + a] += 0.15 * (2 * random() - 1);
          binding.edit(edited, out, moved);
          pts.forEach((x, i) => expectNear(out.subarray(3 * i, 3 * i + 3), reference(kind)(cage, edited, x), 1e-10 * d));
        }
      }), { numRuns: 12 });
    });

    it(`${kind}: the rest cage is the identity and the binding's surface points take the reference's limits`, () => {
      const cage = icosphere(1), v = cage.vertices, t = cage.triangles, d = cageDiagonal(v);
      const onFace = [0, 1, 2].map((k) => 0.25 * v[3 * t[12] + k] + 0.25 * v[3 * t[13] + k] + 0.5 * v[3 * t[14] + k]);
      const points = Float64Array.from([...onFace, v[3], v[4], v[5], 0.1, -0.2, 0.3]);
      const out = new Float64Array(points.length);
      const binding = CageBinding.bind(cage, points, kind, v, out);
      expectNear(out, points, 1e-12 * d);
      const map = kind === 'mvc' ? affine(rng(5)) : similarity(rng(5));
      const posed = posedBy(cage, map);
      binding.edit(posed, out); // every vertex moved: the edit path on the whole cage
      for (let i = 0; i < 3; i++) expectNear(out.subarray(3 * i, 3 * i + 3), map([points[3 * i], points[3 * i + 1], points[3 * i + 2]]), 1e-11 * d);
    });
  }
});
