import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DirectManipulation, FfdError, Lattice, type BasisKind, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { ALL_BASES, pointsAround, randomLattice, rng } from '../helpers.js';
import { measuredRows, referenceSolve } from './denseReference.js';

const basisArb = fc.constantFrom(...ALL_BASES);
const caseArb = fc.record({
  seed: fc.integer(),
  counts: fc.tuple(fc.integer({ min: 2, max: 5 }), fc.integer({ min: 2, max: 5 }), fc.integer({ min: 2, max: 5 })),
  basis: fc.tuple(basisArb, basisArb, basisArb),
  outside: fc.constantFrom<OutsideMode>('keep', 'extend'),
  pins: fc.integer({ min: 0, max: 6 }),
});

function diagonal(l: Lattice): number {
  const [S, T, U] = l.frame.axes;
  return Math.hypot(S[0] + T[0] + U[0], S[1] + T[1] + U[1], S[2] + T[2] + U[2]);
}

/**
 * Points in the box, and for `extend` lattices of local bases up to 0.3 outside it. (Bernstein clamps
 * the coordinate outside, so points past the same face share rows there and may be dependent: that
 * case is the rank-deficient one, tested on its own.)
 */
function points(l: Lattice, random: () => number, n: number): Vec3[] {
  const flat = pointsAround(l, random, n, l.outside === 'keep' || l.basis.includes('bernstein') ? 0 : 0.3);
  return Array.from({ length: n }, (_, p) => [flat[3 * p], flat[3 * p + 1], flat[3 * p + 2]] as Vec3);
}

function setup(c: { seed: number; counts: [number, number, number]; basis: [BasisKind, BasisKind, BasisKind]; outside: OutsideMode; pins: number }) {
  const random = rng(c.seed);
  const lattice = randomLattice(random, c.counts, c.basis, c.outside, 0.15);
  const pins = Math.min(c.pins, Math.floor(lattice.count / 3) - 1);
  const pts = points(lattice, random, 1 + Math.max(pins, 0));
  const before = pts.map((p) => lattice.evaluate(p));
  const d = diagonal(lattice);
  const target: Vec3 = [before[0][0] + 0.2 * d * (random() - 0.5), before[0][1] + 0.2 * d * (random() - 0.5), before[0][2] + 0.2 * d * (random() - 0.5)];
  return { lattice, pts, before, target, d };
}

describe('direct manipulation: exactness (float64)', () => {
  it('a dragged point lands on its target and pinned points stay, within 1e-9 of the diagonal, every basis and outside mode', () => {
    fc.assert(fc.property(caseArb, (c) => {
      const { lattice, pts, before, target, d } = setup(c);
      const session = new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 })));
      const result = session.solve(target);
      const landed = lattice.evaluate(pts[0]);
      expect(Math.hypot(landed[0] - target[0], landed[1] - target[1], landed[2] - target[2])).toBeLessThan(1e-9 * d);
      for (let i = 1; i < pts.length; i++) {
        const now = lattice.evaluate(pts[i]);
        expect(Math.hypot(now[0] - before[i][0], now[1] - before[i][1], now[2] - before[i][2])).toBeLessThan(1e-9 * d);
      }
      expect(result.residualMax).toBeLessThan(1e-9 * d);
      expect(result.rank).toBe(pts.length);
    }), { numRuns: 150 });
  });

  it('matches an independent dense minimum-norm solve (B measured through Lattice.evaluate, Gauss–Jordan)', () => {
    fc.assert(fc.property(caseArb, (c) => {
      const { lattice, pts, before, target } = setup(c);
      const B = measuredRows(lattice, pts);
      const start = Float64Array.from(lattice.points);
      new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 }))).solve(target);
      const dX = pts.map((_, i) => (i === 0 ? [0, 1, 2].map((a) => target[a] - before[0][a]) : [0, 0, 0]));
      const ref = referenceSolve(B, dX);
      let scale = 1e-12;
      for (const row of ref) for (const v of row) scale = Math.max(scale, Math.abs(v));
      for (let q = 0; q < lattice.count; q++) for (let a = 0; a < 3; a++) {
        expect(Math.abs(lattice.points[3 * q + a] - start[3 * q + a] - ref[q][a])).toBeLessThan(1e-8 * scale);
      }
    }), { numRuns: 80 });
  });

  it('with more constraints than control points it is the (weighted) least-squares solution, and reports its residual', () => {
    fc.assert(fc.property(fc.integer(), basisArb, fc.constantFrom<OutsideMode>('keep', 'extend'), fc.boolean(), (seed, basis, outside, weighted) => {
      const random = rng(seed);
      const lattice = randomLattice(random, [2, 2, 2], [basis, basis, basis], outside, 0.1);
      const m = 12;
      // Strictly inside the box, so every control point carries weight and the normal matrix has full
      // rank 8. (Outside an `extend` box, points past a face can leave a control point with no weight at
      // all: rank 7, the pseudo-inverse case, tested on its own below.)
      const inside = pointsAround(lattice, random, m, 0);
      const pts = Array.from({ length: m }, (_, p) => [inside[3 * p], inside[3 * p + 1], inside[3 * p + 2]] as Vec3);
      const before = pts.map((p) => lattice.evaluate(p));
      const targets = before.map((p) => p.map((v) => v + 0.3 * (random() - 0.5)) as Vec3);
      const weights = pts.map(() => (weighted ? 0.2 + 2 * random() : 1));
      const B = measuredRows(lattice, pts);
      const start = Float64Array.from(lattice.points);
      const result = new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, weight: weights[i] }))).solve(targets.flat());
      const ref = referenceSolve(B, targets.map((t, i) => [0, 1, 2].map((a) => t[a] - before[i][a])), { c: weights });
      for (let q = 0; q < lattice.count; q++) for (let a = 0; a < 3; a++) expect(lattice.points[3 * q + a] - start[3 * q + a]).toBeCloseTo(ref[q][a], 8);
      // residual of the reference answer, measured with the reference rows
      let max = 0;
      pts.forEach((_, i) => {
        const moved = [0, 1, 2].map((a) => before[i][a] + B[i].reduce((s, w, q) => s + w * ref[q][a], 0) - targets[i][a]);
        max = Math.max(max, Math.hypot(...moved));
      });
      expect(result.residualMax).toBeCloseTo(max, 8);
      expect(result.residualMax).toBeGreaterThan(1e-6);
      expect(result.rank).toBe(8);
    }), { numRuns: 200, examples: [[-848937344, 'linear', 'extend', false]] });
  });

  it('the same point dragged twice to two targets lands halfway (rank-deficient: pseudo-inverse)', () => {
    const lattice = randomLattice(rng(5), [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'keep', 0.1);
    const p: Vec3 = [lattice.frame.origin[0] + 0.5, lattice.frame.origin[1] + 0.6, lattice.frame.origin[2] + 0.4];
    const now = lattice.evaluate(p);
    const a: Vec3 = [now[0] + 0.2, now[1], now[2]], b: Vec3 = [now[0], now[1] + 0.2, now[2]];
    const result = new DirectManipulation(lattice, [{ point: p }, { point: p }]).solve([...a, ...b]);
    const landed = lattice.evaluate(p);
    for (let d = 0; d < 3; d++) expect(landed[d]).toBeCloseTo((a[d] + b[d]) / 2, 10);
    expect(result.rank).toBe(1);
    expect(result.residualMax).toBeCloseTo(Math.hypot(0.1, 0.1), 10);
  });

  it('hundreds of constraints with duplicates (past the Jacobi fallback) still land each pair halfway', () => {
    const random = rng(17);
    const lattice = randomLattice(random, [16, 16, 16], ['bspline', 'bspline', 'bspline'], 'keep', 0.01);
    const distinct = points(lattice, random, 160);
    const now = distinct.map((p) => lattice.evaluate(p));
    const offsets = distinct.map(() => [0, 1, 2].map(() => 0.02 * (random() - 0.5)));
    const constraints = distinct.flatMap((p) => [{ point: p }, { point: p }]);
    const targets = now.flatMap((x, i) => [...x.map((v, d) => v + offsets[i][d]), ...x.map((v, d) => v - offsets[i][d] + 0.01)]);
    const result = new DirectManipulation(lattice, constraints).solve(targets);
    expect(result.rank).toBe(160);
    distinct.forEach((p, i) => {
      const landed = lattice.evaluate(p);
      for (let d = 0; d < 3; d++) expect(Math.abs(landed[d] - (now[i][d] + 0.005))).toBeLessThan(1e-6);
    });
  });

  it('damping (Tikhonov) matches Bᵀ(BBᵀ + λI)⁻¹ΔX and is off by default', () => {
    const random = rng(9);
    const lattice = randomLattice(random, [4, 3, 5], ['bernstein', 'catmull-rom', 'bspline'], 'extend', 0.1);
    const pts = points(lattice, random, 5);
    const before = pts.map((p) => lattice.evaluate(p));
    const B = measuredRows(lattice, pts);
    const start = Float64Array.from(lattice.points);
    const target: Vec3 = [before[0][0] + 0.3, before[0][1] - 0.1, before[0][2] + 0.2];
    const result = new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 })), { damping: 0.01 }).solve(target);
    const ref = referenceSolve(B, pts.map((_, i) => (i === 0 ? [0.3, -0.1, 0.2] : [0, 0, 0])), { damping: 0.01 });
    for (let q = 0; q < lattice.count; q++) for (let a = 0; a < 3; a++) expect(lattice.points[3 * q + a] - start[3 * q + a]).toBeCloseTo(ref[q][a], 10);
    expect(result.residualMax).toBeGreaterThan(1e-4); // damping trades exactness for smaller moves
  });

  it('each step solves from the drag start, so the result does not depend on the path; cancel restores the lattice', () => {
    const random = rng(3);
    const lattice = randomLattice(random, [5, 5, 5], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.1);
    const original = Float64Array.from(lattice.points);
    const pts = points(lattice, random, 3);
    const constraints = pts.map((p, i) => ({ point: p, pinned: i === 2 }));
    const session = new DirectManipulation(lattice, constraints);
    session.solve([0, 0, 0, 1, 1, 1].map((v, i) => session.startPositions[i] + 0.1 * v));
    session.solve([0.05, 0, 0, 0, 0.05, 0].map((v, i) => session.startPositions[i] + v));
    const viaPath = Float64Array.from(lattice.points);
    const fresh = new Lattice({ frame: lattice.frame, counts: lattice.counts, basis: lattice.basis, outside: lattice.outside, points: original });
    const direct = new DirectManipulation(fresh, constraints);
    direct.solve([0.05, 0, 0, 0, 0.05, 0].map((v, i) => direct.startPositions[i] + v));
    for (let i = 0; i < viaPath.length; i++) expect(viaPath[i]).toBeCloseTo(fresh.points[i], 12);
    session.cancel();
    expect(Array.from(lattice.points)).toEqual(Array.from(original));
  });
});

describe('direct manipulation: the bench case', () => {
  it('32 constraints on a 16×16×16 lattice are met to 1e-9, every basis', () => {
    for (const basis of ALL_BASES) {
      const random = rng(21);
      const lattice = randomLattice(random, [16, 16, 16], [basis, basis, basis], 'keep', 0.01);
      const pts = points(lattice, random, 32);
      const before = pts.map((p) => lattice.evaluate(p));
      const target: Vec3 = [before[0][0] + 0.3, before[0][1] - 0.2, before[0][2] + 0.1];
      const result = new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 }))).solve(target);
      expect(result.rank).toBe(32);
      expect(Math.hypot(...lattice.evaluate(pts[0]).map((v, d) => v - target[d]))).toBeLessThan(1e-9);
      for (let i = 1; i < 32; i++) expect(Math.hypot(...lattice.evaluate(pts[i]).map((v, d) => v - before[i][d]))).toBeLessThan(1e-9);
    }
  });
});

describe('direct manipulation: pins after an edit', () => {
  it('a pinned constraint with a target puts the pin back using only the free points', () => {
    const random = rng(31);
    const lattice = randomLattice(random, [5, 5, 5], ['bspline', 'bspline', 'bspline'], 'keep', 0.05);
    const pins = points(lattice, random, 4);
    const held = pins.map((p) => lattice.evaluate(p));
    // an edit moves a few control points (a modal transform of a selection), dragging the pins along
    const selection = [lattice.index(2, 2, 2), lattice.index(2, 3, 2), lattice.index(3, 2, 2)];
    for (const q of selection) { const p = lattice.getPoint(q); lattice.setPoint(q, [p[0] + 0.2, p[1] + 0.1, p[2]]); }
    const edited = selection.map((q) => lattice.getPoint(q));
    expect(Math.max(...pins.map((p, i) => Math.hypot(...lattice.evaluate(p).map((v, d) => v - held[i][d]))))).toBeGreaterThan(1e-3);
    const others = [...Array(lattice.count).keys()].filter((q) => !selection.includes(q));
    new DirectManipulation(lattice, pins.map((p, i) => ({ point: p, pinned: true, target: held[i] })), { free: { kind: 'points', indices: others } }).solve([]);
    pins.forEach((p, i) => expect(Math.hypot(...lattice.evaluate(p).map((v, d) => v - held[i][d]))).toBeLessThan(1e-9));
    selection.forEach((q, s) => expect(lattice.getPoint(q)).toEqual(edited[s]));
  });
});

describe('direct manipulation: free sets', () => {
  it('cells: only control points in the box around the dragged point move, and the constraints still hold', () => {
    for (const basis of ALL_BASES) {
      const random = rng(11);
      const lattice = randomLattice(random, [8, 8, 8], [basis, basis, basis], 'keep', 0.05);
      const start = Float64Array.from(lattice.points);
      const o = lattice.frame.origin, [S, T, U] = lattice.frame.axes;
      const at = (s: number, t: number, u: number): Vec3 => [0, 1, 2].map((d) => o[d] + s * S[d] + t * T[d] + u * U[d]) as Vec3;
      const drag = at(0.5, 0.5, 0.5), pin = at(0.55, 0.45, 0.6);
      const now = lattice.evaluate(drag), pinned = lattice.evaluate(pin);
      const target: Vec3 = [now[0] + 0.1, now[1] + 0.05, now[2]];
      const result = new DirectManipulation(lattice, [{ point: drag }, { point: pin, pinned: true }], { free: { kind: 'cells', cells: 1 } }).solve(target);
      // s = 0.5 on 8 points is x = 3.5: cell 3, grown by one: nodes 2..5
      for (let q = 0; q < lattice.count; q++) {
        const [i, j, k] = lattice.ijk(q);
        const inBox = [i, j, k].every((v) => v >= 2 && v <= 5);
        const moved = Math.hypot(lattice.points[3 * q] - start[3 * q], lattice.points[3 * q + 1] - start[3 * q + 1], lattice.points[3 * q + 2] - start[3 * q + 2]);
        if (!inBox) expect(moved).toBe(0);
        if (moved > 0) expect(result.changed).toContain(q);
      }
      expect(Math.hypot(...lattice.evaluate(drag).map((v, d) => v - target[d]))).toBeLessThan(1e-9);
      expect(Math.hypot(...lattice.evaluate(pin).map((v, d) => v - pinned[d]))).toBeLessThan(1e-9);
    }
  });

  it('falloff: a weighted minimum-norm solve over the points within the radius (matches the reference with W)', () => {
    const random = rng(12);
    const lattice = randomLattice(random, [5, 5, 5], ['bernstein', 'bspline', 'catmull-rom'], 'extend', 0.02);
    const pts = points(lattice, random, 3);
    const before = pts.map((p) => lattice.evaluate(p));
    const start = Float64Array.from(lattice.points);
    const radius = 0.9;
    const free: number[] = [], w: number[] = [];
    for (let q = 0; q < lattice.count; q++) {
      const dist = Math.hypot(start[3 * q] - before[0][0], start[3 * q + 1] - before[0][1], start[3 * q + 2] - before[0][2]);
      if (dist < radius) { const x = 1 - dist / radius; free.push(q); w.push(x * x * (3 - 2 * x)); }
    }
    const B = measuredRows(lattice, pts);
    new DirectManipulation(lattice, pts.map((p, i) => ({ point: p, pinned: i > 0 })), { free: { kind: 'falloff', radius } }).solve([before[0][0], before[0][1] + 0.1, before[0][2]]);
    const ref = referenceSolve(B, [[0, 0.1, 0], [0, 0, 0], [0, 0, 0]], { free, w });
    for (let q = 0; q < lattice.count; q++) for (let a = 0; a < 3; a++) expect(lattice.points[3 * q + a] - start[3 * q + a]).toBeCloseTo(ref[q][a], 10);
    expect(free.length).toBeLessThan(lattice.count);
  });

  it('points: an explicit list with weights', () => {
    const random = rng(13);
    const lattice = randomLattice(random, [3, 3, 3], ['linear', 'linear', 'linear'], 'keep', 0.05);
    const pts = points(lattice, random, 2);
    const before = pts.map((p) => lattice.evaluate(p));
    const start = Float64Array.from(lattice.points);
    const free = [0, 1, 3, 4, 9, 10, 12, 13, 14, 22, 26], w = free.map((_, f) => 1 + f / 4);
    const B = measuredRows(lattice, pts);
    new DirectManipulation(lattice, [{ point: pts[0] }, { point: pts[1], pinned: true }], { free: { kind: 'points', indices: free, weights: w } })
      .solve([before[0][0] + 0.05, before[0][1], before[0][2] - 0.05]);
    const ref = referenceSolve(B, [[0.05, 0, -0.05], [0, 0, 0]], { free, w });
    for (let q = 0; q < lattice.count; q++) for (let a = 0; a < 3; a++) expect(lattice.points[3 * q + a] - start[3 * q + a]).toBeCloseTo(ref[q][a], 10);
  });
});

describe('direct manipulation: outside "falloff"', () => {
  // the lattice moves a point in the fade zone by φ·Σ w·d: the rows must carry φ, or a drag there falls short
  const frame = { origin: [0, 0, 0] as Vec3, axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };
  for (const [name, options] of [
    ['box', { counts: [3, 3, 3] as Vec3 }],
    ['cylinder', { counts: [3, 6, 3] as Vec3, shape: 'cylinder' as const }],
  ] as const) {
    it(`${name}: a dragged point in the fade zone lands and a pinned one there stays; beyond the distance a point is refused`, () => {
      const lattice = new Lattice({ frame, ...options, outside: 'falloff', falloff: { distance: 1 } });
      const dragged: Vec3 = [1.3, 0.4, 0.5], pinned: Vec3 = [0.45, 0.2, 1.35];
      const now = lattice.evaluate(dragged), target: Vec3 = [now[0] + 0.1, now[1] - 0.05, now[2] + 0.02];
      const result = new DirectManipulation(lattice, [{ point: dragged }, { point: pinned, pinned: true }]).solve(target);
      const landed = lattice.evaluate(dragged), held = lattice.evaluate(pinned);
      expect(Math.hypot(landed[0] - target[0], landed[1] - target[1], landed[2] - target[2])).toBeLessThan(1e-12);
      expect(Math.hypot(held[0] - pinned[0], held[1] - pinned[1], held[2] - pinned[2])).toBeLessThan(1e-12);
      expect(result.residualMax).toBeLessThan(1e-12);
      expect(() => new DirectManipulation(lattice, [{ point: [0.5, 0.5, 0.5] }, { point: [3, 0.5, 0.5] }]))
        .toThrow(new FfdError('constraint 1: point (3, 0.5, 0.5) is beyond the lattice\'s falloff distance (1), so the lattice cannot move it; use a larger distance or lattice'));
    });
  }
});

describe('direct manipulation: bad input', () => {
  it('refuses a constraint outside a keep lattice, naming it', () => {
    const lattice = randomLattice(rng(1), [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'keep', 0);
    const far: Vec3 = [lattice.frame.origin[0] - 5, 0, 0];
    expect(() => new DirectManipulation(lattice, [{ point: [0.1, 0.1, 0.1].map((v, d) => v + lattice.frame.origin[d]) as Vec3 }, { point: far, pinned: true }]))
      .toThrow(/constraint 1: point .* is outside the lattice, which has outside "keep"/);
    expect(() => new DirectManipulation(lattice.with({ outside: 'extend' }), [{ point: far }])).not.toThrow();
  });

  it('refuses bad targets, weights, damping and free sets with FfdError', () => {
    const lattice = randomLattice(rng(2), [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'extend', 0);
    const session = new DirectManipulation(lattice, [{ point: [0, 0, 0] }]);
    expect(() => session.solve([1, 2])).toThrow(FfdError);
    expect(() => session.solve([1, NaN, 2])).toThrow(/non-finite/);
    expect(() => new DirectManipulation(lattice, [{ point: [0, 0, 0], weight: 0 }])).toThrow(/weight/);
    expect(() => new DirectManipulation(lattice, [{ point: [0, 0, 0] }], { damping: -1 })).toThrow(/damping/);
    expect(() => new DirectManipulation(lattice, [{ point: [0, 0, 0] }], { free: { kind: 'falloff', radius: 0 } })).toThrow(/radius/);
    expect(() => new DirectManipulation(lattice, [{ point: [0, 0, 0] }], { free: { kind: 'points', indices: [99] } })).toThrow(/out of range/);
    expect(() => new DirectManipulation(lattice, [{ point: [0, NaN, 0] }])).toThrow(/finite/);
  });
});

describe('direct manipulation: targets float64 cannot reach', () => {
  it('a finite target whose control points overflow names its constraint and leaves the lattice as it was', () => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 3, 3], basis: 'bspline' });
    const before = Float64Array.from(lattice.points);
    const session = new DirectManipulation(lattice, [{ point: [0.5, 0.5, 0.5], pinned: true }, { point: [0.2, 0.3, 0.4] }, { point: [0.7, 0.6, 0.5] }]);
    expect(() => session.solve([0.2, 0.3, 0.5, 1e308, 0.6, 0.5])).toThrow(new FfdError(
      'constraint 2: the target (1e+308, 0.6, 0.5) is too far from where the lattice puts the point: the control points that would move it there are beyond float64\'s range'));
    expect(lattice.points).toEqual(before);
  });
});
