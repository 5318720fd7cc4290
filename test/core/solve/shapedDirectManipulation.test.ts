import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DirectManipulation, type Lattice, type Vec3 } from '../../../src/core/index.js';
import { rng } from '../helpers.js';
import { CYLINDERS, SPHERES, cylinderPoints, describeSpec, randomShaped, spherePoints, type ShapedSpec } from '../shape/shapeHelpers.js';
import { coincidentGroups, measuredGroupRows, referenceSolve } from './denseReference.js';

const SPECS: ShapedSpec[] = [...CYLINDERS, ...SPHERES];

/** A random shaped lattice whose tied groups (coincident rest points) are tied: each at its group's mean. */
function tiedLattice(random: () => number, spec: ShapedSpec): Lattice {
  const l = randomShaped(random, spec, 0.15);
  for (const g of coincidentGroups(l)) {
    const mean = [0, 1, 2].map((a) => g.reduce((s, q) => s + l.getPoint(q)[a], 0) / g.length) as Vec3;
    for (const q of g) l.setPoint(q, mean);
  }
  return l;
}

/** n points strictly inside the shape (partial spans within their span), so `keep` moves them. */
function insidePoints(l: Lattice, random: () => number, n: number): Vec3[] {
  const shape = l.shape;
  const inner = shape.kind === 'box' ? 0 : shape.inner;
  const rho: [number, number] = [inner + 0.05, 0.95];
  const flat = shape.kind === 'cylinder' ? cylinderPoints(l, random, n, rho, [0.05, 0.95], [0.02 * shape.span, 0.98 * shape.span]) : spherePoints(l, random, n, rho);
  return Array.from({ length: n }, (_, p) => [flat[3 * p], flat[3 * p + 1], flat[3 * p + 2]] as Vec3);
}

function size(l: Lattice): number {
  const [S, , U] = l.frame.axes;
  return Math.hypot(...S) + Math.hypot(...U);
}

const caseArb = fc.record({ seed: fc.integer(), spec: fc.constantFrom(...SPECS), pins: fc.integer({ min: 0, max: 5 }) });

function setup(c: { seed: number; spec: ShapedSpec; pins: number }) {
  const random = rng(c.seed);
  const lattice = tiedLattice(random, c.spec);
  const pts = insidePoints(lattice, random, 1 + c.pins);
  const before = pts.map((p) => lattice.evaluate(p));
  const d = size(lattice);
  const target = before[0].map((v) => v + 0.2 * d * (random() - 0.5)) as Vec3;
  return { lattice, pts, before, target, d };
}

describe('direct manipulation on cylinders and spheres', () => {
  it('the dragged point lands on its target, pins stay and tied points stay tied (every shape of the shape tests)', () => {
    fc.assert(fc.property(caseArb, (c) => {
      const { lattice, pts, before, target, d } = setup(c);
      const result = new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 }))).solve(target);
      const landed = lattice.evaluate(pts[0]);
      expect(Math.hypot(landed[0] - target[0], landed[1] - target[1], landed[2] - target[2])).toBeLessThan(1e-9 * d);
      for (let i = 1; i < pts.length; i++) {
        const now = lattice.evaluate(pts[i]);
        expect(Math.hypot(now[0] - before[i][0], now[1] - before[i][1], now[2] - before[i][2])).toBeLessThan(1e-9 * d);
      }
      expect(result.residualMax).toBeLessThan(1e-9 * d);
      for (const g of coincidentGroups(lattice)) for (const q of g) expect(lattice.getPoint(q)).toEqual(lattice.getPoint(g[0]));
    }), { numRuns: 120 });
  });

  it('matches the dense minimum-norm solve over the unknowns (each tied group one unknown, B measured through Lattice.evaluate)', () => {
    fc.assert(fc.property(caseArb, (c) => {
      const { lattice, pts, before, target } = setup(c);
      const unknowns = coincidentGroups(lattice);
      const B = measuredGroupRows(lattice, pts, unknowns);
      const start = Float64Array.from(lattice.points);
      new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 }))).solve(target);
      const dX = pts.map((_, i) => (i === 0 ? [0, 1, 2].map((a) => target[a] - before[0][a]) : [0, 0, 0]));
      const ref = referenceSolve(B, dX);
      let scale = 1e-12;
      for (const row of ref) for (const v of row) scale = Math.max(scale, Math.abs(v));
      unknowns.forEach((members, u) => {
        for (const q of members) for (let a = 0; a < 3; a++) expect(Math.abs(lattice.points[3 * q + a] - start[3 * q + a] - ref[u][a])).toBeLessThan(1e-8 * scale);
      });
    }), { numRuns: 60 });
  });

  it('a free set of points (the editor selection) with one member of the axis ring frees the whole ring, which moves as one', () => {
    const random = rng(3);
    const lattice = tiedLattice(random, CYLINDERS[0]);
    const [p] = insidePoints(lattice, random, 1);
    const axisPoint = lattice.index(0, 0, 1), selection = [axisPoint, lattice.index(1, 2, 1), lattice.index(1, 3, 2)];
    const unknowns = [coincidentGroups(lattice).find((g) => g.includes(axisPoint))!, [selection[1]], [selection[2]]];
    const now = lattice.evaluate(p), target: Vec3 = [now[0] + 0.1, now[1] - 0.05, now[2] + 0.08];
    const B = measuredGroupRows(lattice, [p], unknowns);
    const start = Float64Array.from(lattice.points);
    const result = new DirectManipulation(lattice, [{ point: p }], { free: { kind: 'points', indices: selection } }).solve(target);
    expect(Array.from(result.changed)).toEqual([...unknowns[0], selection[1], selection[2]].sort((a, b) => a - b));
    const ref = referenceSolve(B, [[0, 1, 2].map((a) => target[a] - now[a])]);
    unknowns.forEach((members, u) => {
      for (const q of members) for (let a = 0; a < 3; a++) expect(lattice.points[3 * q + a] - start[3 * q + a]).toBeCloseTo(ref[u][a], 10);
    });
  });

  it('cells on a full turn wrap across the seam: a point just past θ = 0 frees the last spoke too, and no far one', () => {
    const random = rng(11);
    const lattice = tiedLattice(random, { shape: { kind: 'cylinder', inner: 0.3 }, counts: [3, 8, 3], basis: ['linear', 'bspline', 'linear'] });
    const [S, T, U] = lattice.frame.axes, o = lattice.frame.origin, th = 0.05;
    const p = [0, 1, 2].map((a) => o[a] + 0.6 * Math.cos(th) * S[a] + 0.6 * Math.sin(th) * T[a] + 0.5 * U[a]) as Vec3;
    const now = lattice.evaluate(p), target: Vec3 = [now[0] + 0.1, now[1], now[2] - 0.1];
    const result = new DirectManipulation(lattice, [{ point: p }], { free: { kind: 'cells', cells: 1 } }).solve(target);
    const spokes = new Set(Array.from(result.changed, (q) => lattice.ijk(q)[1]));
    // the point's ring cell is [0, 1/8): nodes 0 and 1, grown by one cell: 7, 0, 1, 2 (its B-spline support)
    expect([...spokes].sort()).toEqual([0, 1, 2, 7]);
    const landed = lattice.evaluate(p);
    for (let a = 0; a < 3; a++) expect(landed[a]).toBeCloseTo(target[a], 10);
  });

  for (const spec of SPECS) {
    it(`falloff free set on ${describeSpec(spec)}: the target is reached`, () => {
      const random = rng(7);
      const lattice = tiedLattice(random, spec);
      const [p] = insidePoints(lattice, random, 1);
      const now = lattice.evaluate(p), target: Vec3 = [now[0] + 0.1, now[1] + 0.1, now[2]];
      new DirectManipulation(lattice, [{ point: p }], { free: { kind: 'falloff', radius: size(lattice) } }).solve(target);
      const landed = lattice.evaluate(p);
      expect(Math.hypot(landed[0] - target[0], landed[1] - target[1], landed[2] - target[2])).toBeLessThan(1e-9 * size(lattice));
      for (const g of coincidentGroups(lattice)) for (const q of g) expect(lattice.getPoint(q)).toEqual(lattice.getPoint(g[0]));
    });
  }
});
