import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { AxisBasis, FfdBinding, Lattice, type Vec3 } from '../../../src/core/index.js';
import { maxAbsDiff, rng } from '../helpers.js';
import { atFrame, CYLINDERS, cylinderPoints, describeSpec, randomShaped, roundFrame, SPHERES, spherePoints } from './shapeHelpers.js';
import { periodicWeights, referenceShapeDeform, referenceShapeLocal } from './shapeReference.js';

function evaluateAll(l: Lattice, pts: Float64Array): Float64Array {
  const out = new Float64Array(pts.length);
  FfdBinding.bind(l, pts).evaluate(l, { positions: out });
  return out;
}

function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

describe('periodic B-spline axis', () => {
  it('weights 1/6, 4/6, 1/6 on j−1, j, j+1 at the rest angle of node j (wrapping at the seam)', () => {
    for (const n of [3, 4, 8, 13]) {
      const basis = new AxisBasis('bspline', n, true);
      const idx = new Int32Array(4), w = new Float64Array(4);
      for (let j = 0; j < n; j++) {
        basis.eval(j / n, idx, w, null);
        const dense = new Array<number>(n).fill(0);
        for (let e = 0; e < 4; e++) dense[idx[e]] += w[e];
        const expected = new Array<number>(n).fill(0);
        expected[(j + n - 1) % n] += 1 / 6; expected[j] += 4 / 6; expected[(j + 1) % n] += 1 / 6;
        expect(maxAbsDiff(dense, expected)).toBeLessThan(1e-15);
      }
    }
  });

  it('weights and derivatives against the plain periodic formula (property)', () => {
    fc.assert(fc.property(fc.integer({ min: 3, max: 20 }), fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true }), (n, t) => {
      const basis = new AxisBasis('bspline', n, true);
      const idx = new Int32Array(4), w = new Float64Array(4), dw = new Float64Array(4);
      basis.eval(t, idx, w, dw);
      const dense = new Array<number>(n).fill(0), slope = new Array<number>(n).fill(0);
      for (let e = 0; e < 4; e++) { dense[idx[e]] += w[e]; slope[idx[e]] += dw[e]; }
      expect(maxAbsDiff(dense, periodicWeights(n, t))).toBeLessThan(1e-14);
      const h = 1e-7, up = periodicWeights(n, t + h), down = periodicWeights(n, t - h);
      const fd = up.map((v, j) => (v - down[j]) / (2 * h));
      expect(maxAbsDiff(slope, fd)).toBeLessThan(1e-5 * n);
    }));
  });

  it('the strided weights (the kernel path) equal eval on a periodic axis', () => {
    const basis = new AxisBasis('bspline', 7, true), random = rng(3);
    const idx = new Int32Array(4), w = new Float64Array(4), dw = new Float64Array(4), ws = new Float64Array(4), ds = new Float64Array(4);
    for (let e = 0; e < 50; e++) {
      const t = random();
      basis.eval(t, idx, w, dw);
      basis.evalStrided(t, ws, ds, 0, 1);
      expect([...ws]).toEqual([...w]);
      expect([...ds]).toEqual([...dw]);
    }
  });
});

describe('cylindrical and spherical lattices', () => {
  for (const spec of [...CYLINDERS, ...SPHERES]) {
    const name = describeSpec(spec);
    const isCylinder = (typeof spec.shape === 'string' ? spec.shape : spec.shape.kind) === 'cylinder';
    const inner = typeof spec.shape === 'string' ? 0 : spec.shape.inner ?? 0;
    const span = typeof spec.shape === 'string' ? 2 * Math.PI : spec.shape.span ?? 2 * Math.PI;
    // inside the shape (outside mode keep)
    const around = (l: Lattice, random: () => number, n: number): Float64Array =>
      isCylinder ? cylinderPoints(l, random, n, [inner, 1], [0, 1], [0, span]) : spherePoints(l, random, n, [inner, 1]);
    // the all-Bernstein partial span drags on float32 weight tables (as the box does)
    const dragTolerance = spec.basis?.every((b) => b === 'bernstein') ? 1e-6 : 1e-12;

    it(`${name}: the rest lattice is the identity exactly (positions, det J, normals)`, () => {
      const random = rng(11);
      const l = new Lattice({ frame: roundFrame(random, 1.3, 2), ...spec });
      const pts = around(l, random, 500);
      const out = new Float64Array(pts.length), normals = new Float64Array(pts.length), det = new Float64Array(pts.length / 3);
      const restNormals = pts.map((v, i) => (i % 3 === 0 ? 1 : 0));
      FfdBinding.bind(l, pts, restNormals).evaluate(l, { positions: out, normals, detJ: det });
      expect([...out]).toEqual([...pts]);
      expect(det.every((d) => d === 1)).toBe(true);
      expect([...normals]).toEqual([...restNormals]);
      expect(l.evaluate([pts[0], pts[1], pts[2]])).toEqual([pts[0], pts[1], pts[2]]);
    });

    it(`${name}: full evaluation and single points match the plain reference`, () => {
      const random = rng(21);
      const l = randomShaped(random, spec);
      const pts = around(l, random, 300);
      const out = evaluateAll(l, pts);
      const local = FfdBinding.bind(l, pts).localCoordinates;
      for (let p = 0; p < 300; p++) {
        const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
        const ref = referenceShapeDeform(l, X);
        expect(distance(out.subarray(3 * p), ref)).toBeLessThan(1e-12);
        expect(distance(l.evaluate(X), ref)).toBeLessThan(1e-12);
        // the binding's (s,t,u) are the textbook ones, and evaluateLocal maps them back through the rings
        const stu = referenceShapeLocal(l, X);
        expect(maxAbsDiff(local.subarray(3 * p, 3 * p + 3), stu)).toBeLessThan(1e-12);
        expect(distance(l.evaluateLocal(stu), ref)).toBeLessThan(1e-12);
      }
    });

    it(`${name}: incremental update and sync agree with a full evaluation (a tied axis or pole point moved too)`, () => {
      const random = rng(31);
      const l = randomShaped(random, spec);
      const pts = around(l, random, 400);
      const binding = FfdBinding.bind(l, pts);
      const target = { positions: new Float64Array(pts.length) };
      binding.evaluate(l, target);
      for (const q of [0, l.index(0, 1, 0), l.index(1, 2, 1), l.count - 1]) {
        const p = l.getPoint(q);
        l.setPoint(q, [p[0] + 0.1, p[1] - 0.05, p[2] + 0.2]);
        binding.update(l, [q], target);
        expect(maxAbsDiff(target.positions, evaluateAll(l, pts))).toBeLessThan(dragTolerance);
      }
      l.setPoint(l.index(0, 0, l.counts[2] - 1), [0, 0, 0]);
      binding.sync(l, target);
      expect(maxAbsDiff(target.positions, evaluateAll(l, pts))).toBeLessThan(dragTolerance);
    });
  }

  it('float32 positions (the editor\'s drag, on dense weight tables) follow a full evaluation, tied points too', () => {
    for (const spec of [CYLINDERS[0], CYLINDERS[1], SPHERES[0]]) {
      const random = rng(33);
      const l = randomShaped(random, { ...spec, outside: 'extend' });
      const pts = spec === SPHERES[0] ? spherePoints(l, random, 3000, [0, 1.2]) : cylinderPoints(l, random, 3000, [0, 1.2], [-0.2, 1.2]);
      const binding = FfdBinding.bind(l, pts);
      const live = { positions: new Float32Array(pts.length) };
      binding.evaluate(l, live);
      for (const q of [l.index(1, 2, 1), l.index(0, 3, 0), l.index(2, l.counts[1] - 1, l.counts[2] - 1)]) {
        const p = l.getPoint(q);
        l.setPoint(q, [p[0] + 0.1, p[1] - 0.05, p[2] + 0.2]);
        binding.update(l, [q], live);
        const fresh = { positions: new Float32Array(pts.length) };
        FfdBinding.bind(l, pts).evaluate(l, fresh);
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-5);
      }
    }
  });

  it('float32 drags with normals and det J (J kept, rank-one updates with each point\'s ∂(s,t,u)/∂X) follow a full evaluation', () => {
    for (const spec of [CYLINDERS[0], CYLINDERS[3], SPHERES[1]]) {
      const random = rng(34);
      const l = randomShaped(random, { ...spec, outside: 'extend' });
      const pts = spec === SPHERES[1] ? spherePoints(l, random, 3000, [0.2, 1.2]) : cylinderPoints(l, random, 3000, [0.05, 1.2], [-0.2, 1.2]);
      const rn = pts.map(() => random() - 0.5);
      const binding = FfdBinding.bind(l, pts, rn);
      const live = { positions: new Float32Array(pts.length), normals: new Float32Array(pts.length), detJ: new Float32Array(pts.length / 3) };
      binding.evaluate(l, live);
      const steps: number[][] = [[l.index(1, 2, 1)], [l.index(0, 1, 0)], [l.index(2, 0, 1), l.index(1, 1, 2), l.index(3 % l.counts[0], 2, 0)]];
      for (const qs of steps) {
        for (const q of qs) { const p = l.getPoint(q); l.setPoint(q, [p[0] + 0.1, p[1] - 0.05, p[2] + 0.2]); }
        binding.update(l, qs, live);
        const fresh = { positions: new Float32Array(pts.length), normals: new Float32Array(pts.length), detJ: new Float32Array(pts.length / 3) };
        FfdBinding.bind(l, pts, rn).evaluate(l, fresh);
        expect(maxAbsDiff(live.positions, fresh.positions)).toBeLessThan(1e-5);
        expect(maxAbsDiff(live.normals, fresh.normals)).toBeLessThan(1e-4);
        expect(maxAbsDiff(live.detJ, fresh.detJ)).toBeLessThan(1e-4);
      }
    }
  });

  it('a cylinder is continuous across the seam (θ = ±1e-9) and across the axis (ρ = ±1e-9)', () => {
    for (const spec of CYLINDERS) {
      const random = rng(41);
      const l = randomShaped(random, spec);
      const full = typeof spec.shape === 'string' || spec.shape.span === undefined;
      const inner = typeof spec.shape === 'string' ? 0 : spec.shape.inner ?? 0;
      for (let e = 0; e < 20; e++) {
        const rho = inner + 0.05 + 0.9 * (1 - inner) * random(), c = random();
        if (full) {
          const a = l.evaluate(atFrame(l, rho * Math.cos(1e-9), rho * Math.sin(1e-9), c));
          const b = l.evaluate(atFrame(l, rho * Math.cos(-1e-9), rho * Math.sin(-1e-9), c));
          expect(distance(a, b)).toBeLessThan(1e-7);
        }
        // a partial span's apex edge: across it lies outside the sector
        if (inner === 0 && full) {
          const th = random() * 2 * Math.PI;
          const on = l.evaluate(atFrame(l, 0, 0, c));
          const plus = l.evaluate(atFrame(l, 1e-9 * Math.cos(th), 1e-9 * Math.sin(th), c));
          const minus = l.evaluate(atFrame(l, -1e-9 * Math.cos(th), -1e-9 * Math.sin(th), c));
          expect(distance(plus, on)).toBeLessThan(1e-7);
          expect(distance(minus, on)).toBeLessThan(1e-7);
        }
      }
    }
  });

  it('a sphere is continuous across its seam, at both poles and at its centre (±1e-9 across)', () => {
    for (const spec of SPHERES) {
      const random = rng(51);
      const l = randomShaped(random, spec);
      const inner = typeof spec.shape === 'string' ? 0 : spec.shape.inner ?? 0;
      for (let e = 0; e < 20; e++) {
        const r = inner + 0.05 + 0.9 * (1 - inner) * random(), z = 2 * random() - 1, s = Math.sqrt(1 - z * z);
        const a = l.evaluate(atFrame(l, r * s * Math.cos(1e-9), r * s * Math.sin(1e-9), r * z));
        const b = l.evaluate(atFrame(l, r * s * Math.cos(-1e-9), r * s * Math.sin(-1e-9), r * z));
        expect(distance(a, b)).toBeLessThan(1e-7);
        for (const pole of [1, -1]) {
          const th = random() * 2 * Math.PI, at = l.evaluate(atFrame(l, 0, 0, pole * r));
          const plus = l.evaluate(atFrame(l, 1e-9 * Math.cos(th), 1e-9 * Math.sin(th), pole * r));
          const minus = l.evaluate(atFrame(l, -1e-9 * Math.cos(th), -1e-9 * Math.sin(th), pole * r));
          expect(distance(plus, at)).toBeLessThan(1e-7);
          expect(distance(minus, at)).toBeLessThan(1e-7);
        }
        if (inner === 0) {
          const centre = l.evaluate(atFrame(l, 0, 0, 0));
          const d = [2 * random() - 1, 2 * random() - 1, 2 * random() - 1], k = 1e-9 / Math.hypot(...d);
          expect(distance(l.evaluate(atFrame(l, k * d[0], k * d[1], k * d[2])), centre)).toBeLessThan(1e-7);
          expect(distance(l.evaluate(atFrame(l, -k * d[0], -k * d[1], -k * d[2])), centre)).toBeLessThan(1e-7);
        }
      }
    }
  });

  it('the rest control points sit on rings: a solid cylinder\'s s = 0 ring on the axis, a sphere\'s poles on the axis', () => {
    const random = rng(61);
    const c = new Lattice({ frame: roundFrame(random, 1.3, 2), counts: [3, 6, 3], shape: 'cylinder' });
    for (let j = 1; j < 6; j++) expect(c.restPoint(c.index(0, j, 1))).toEqual(c.restPoint(c.index(0, 0, 1)));
    const ring = c.restPoint(c.index(2, 3, 0));
    expect(distance(ring, c.frame.origin)).toBeCloseTo(1.3, 12);
    const s = new Lattice({ frame: roundFrame(random, 1.3, 1.3), counts: [3, 6, 4], shape: 'sphere' });
    for (let j = 1; j < 6; j++) {
      expect(s.restPoint(s.index(2, j, 0))).toEqual(s.restPoint(s.index(2, 0, 0)));
      expect(s.restPoint(s.index(2, j, 3))).toEqual(s.restPoint(s.index(2, 0, 3)));
    }
  });
});
