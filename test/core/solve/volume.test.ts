import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  DirectManipulation, FfdBinding, FfdError, fitLattice, latticeVolumeRatio, meshClosure, meshVolume, signedVolume, VolumeKeeper,
  type BasisKind, type Lattice, type Vec3,
} from '../../../src/core/index.js';
import { gaussLegendre } from '../../../src/core/solve/gaussLegendre.js';
import { ALL_BASES, randomLattice, rng } from '../helpers.js';
import { icosphere, unitCube } from './meshes.js';

function deformed(lattice: Lattice, positions: Float64Array): Float64Array {
  const out = new Float64Array(positions.length);
  FfdBinding.bind(lattice, positions).evaluate(lattice, { positions: out });
  return out;
}

describe('meshVolume', () => {
  it('is the enclosed volume of closed meshes, negative when inside out, and reports open meshes', () => {
    const cube = unitCube();
    expect(meshVolume(cube.positions, cube.index)).toEqual({ volume: expect.closeTo(1, 14), closed: true, openEdges: 0 });
    const flipped = Uint32Array.from(cube.index);
    for (let t = 0; t < flipped.length; t += 3) [flipped[t + 1], flipped[t + 2]] = [flipped[t + 2], flipped[t + 1]];
    expect(meshVolume(cube.positions, flipped).volume).toBeCloseTo(-1, 14);
    const open = meshVolume(cube.positions, cube.index.slice(3));
    expect(open.closed).toBe(false);
    expect(open.openEdges).toBe(3);
    const oneFlipped = Uint32Array.from(cube.index);
    [oneFlipped[1], oneFlipped[2]] = [oneFlipped[2], oneFlipped[1]];
    expect(meshVolume(cube.positions, oneFlipped)).toMatchObject({ closed: false, openEdges: 3 }); // inconsistently oriented
    const sphere = icosphere(4);
    const v = meshVolume(sphere.positions, sphere.index);
    expect(v.closed).toBe(true);
    expect(v.volume).toBeGreaterThan(0.99 * (4 / 3) * Math.PI);
    expect(v.volume).toBeLessThan((4 / 3) * Math.PI);
  });

  it('welds vertices at identical positions (seams) and does not depend on where the origin is', () => {
    const cube = unitCube();
    // split every triangle onto its own three vertices: still closed geometrically
    const positions = new Float64Array(cube.index.length * 3), index = new Uint32Array(cube.index.length);
    cube.index.forEach((v, i) => { positions.set(cube.positions.subarray(3 * v, 3 * v + 3), 3 * i); index[i] = i; });
    expect(meshClosure(positions, index)).toBe(0);
    for (let i = 0; i < positions.length; i++) positions[i] += [5, -3, 2][i % 3];
    expect(signedVolume(positions, index)).toBeCloseTo(1, 12);
  });

  it('refuses bad indices', () => {
    expect(() => meshVolume(new Float64Array(9), [0, 1, 3])).toThrow(FfdError);
    expect(() => meshVolume(new Float64Array(9), [0, 1])).toThrow(/3 vertices per triangle/);
  });
});

describe('latticeVolumeRatio', () => {
  it('Gauss–Legendre rules are exact for degree 2n − 1', () => {
    for (const n of [1, 2, 5, 23, 95]) {
      const { nodes, weights } = gaussLegendre(n);
      for (const k of [0, 1, 2 * n - 1]) {
        let sum = 0;
        for (let i = 0; i < n; i++) sum += weights[i] * nodes[i] ** k;
        expect(sum).toBeCloseTo(1 / (k + 1), 13);
      }
    }
  });

  it('is 1 for the rest lattice and det A for an affine map of a Bernstein or linear lattice', () => {
    for (const basis of ALL_BASES) expect(latticeVolumeRatio(randomLattice(rng(1), [4, 3, 5], [basis, basis, basis], 'keep', 0))).toBeCloseTo(1, 12);
    for (const basis of ['bernstein', 'linear'] as BasisKind[]) {
      const l = randomLattice(rng(2), [5, 4, 3], [basis, basis, basis], 'keep', 0);
      const A = [1.2, 0.3, -0.1, 0.2, 0.7, 0.1, 0, -0.2, 1.1], det = 1.2 * (0.7 * 1.1 + 0.02) - 0.3 * (0.2 * 1.1 - 0) - 0.1 * (0.2 * -0.2);
      const p = Float64Array.from(l.points);
      for (let q = 0; q < l.count; q++) {
        const [x, y, z] = [p[3 * q], p[3 * q + 1], p[3 * q + 2]];
        for (let r = 0; r < 3; r++) p[3 * q + r] = A[3 * r] * x + A[3 * r + 1] * y + A[3 * r + 2] * z + 0.5;
      }
      l.setPoints(p);
      expect(latticeVolumeRatio(l)).toBeCloseTo(det, 12);
    }
  });

  it('matches a higher-order quadrature of det(lattice.jacobian) on random lattices, every basis', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(fc.constantFrom(...ALL_BASES), fc.constantFrom(...ALL_BASES), fc.constantFrom(...ALL_BASES)),
      fc.tuple(fc.integer({ min: 2, max: 5 }), fc.integer({ min: 2, max: 5 }), fc.integer({ min: 2, max: 5 })), (seed, basis, counts) => {
        const l = randomLattice(rng(seed), counts, basis, 'keep', 0.15);
        expect(latticeVolumeRatio(l)).toBeCloseTo(referenceRatio(l), 11);
      }), { numRuns: 25 });
  });

  it('equals the volume of the deformed lattice box divided by the rest box (fine mesh of the box surface)', () => {
    const l = randomLattice(rng(7), [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep', 0.15);
    const { positions, index } = boxSurface(l, 40);
    const rest = signedVolume(positions, index);
    expect(signedVolume(deformed(l, positions), index) / rest).toBeCloseTo(latticeVolumeRatio(l), 3);
  });
});

/** Composite rule: every lattice cell per axis × 8 Gauss points, through the public Jacobian. */
function referenceRatio(l: Lattice): number {
  const { nodes, weights } = gaussLegendre(8);
  const axis = (n: number) => {
    const s: number[] = [], w: number[] = [];
    for (let c = 0; c < n - 1; c++) nodes.forEach((x, i) => { s.push((c + x) / (n - 1)); w.push(weights[i] / (n - 1)); });
    return { s, w };
  };
  const [X, Y, Z] = l.counts.map(axis);
  const [S, T, U] = l.frame.axes, o = l.frame.origin;
  let total = 0;
  X.s.forEach((s, a) => Y.s.forEach((t, b) => Z.s.forEach((u, c) => {
    const J = l.jacobian([0, 1, 2].map((d) => o[d] + s * S[d] + t * T[d] + u * U[d]) as Vec3);
    const det = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) + J[2] * (J[3] * J[7] - J[4] * J[6]);
    total += X.w[a] * Y.w[b] * Z.w[c] * det;
  })));
  return total;
}

/** The lattice box's surface as a closed grid mesh, k×k quads a face. */
function boxSurface(l: Lattice, k: number): { positions: Float64Array; index: Uint32Array } {
  const [S, T, U] = l.frame.axes, o = l.frame.origin;
  const pos: number[] = [], idx: number[] = [];
  const at = (s: number, t: number, u: number) => [0, 1, 2].map((d) => o[d] + s * S[d] + t * T[d] + u * U[d]);
  const faces: ((a: number, b: number) => number[])[] = [
    (a, b) => at(0, b, a), (a, b) => at(1, a, b), (a, b) => at(a, 0, b), (a, b) => at(b, 1, a), (a, b) => at(b, a, 0), (a, b) => at(a, b, 1),
  ];
  for (const face of faces) {
    const base = pos.length / 3;
    for (let i = 0; i <= k; i++) for (let j = 0; j <= k; j++) pos.push(...face(i / k, j / k));
    for (let i = 0; i < k; i++) for (let j = 0; j < k; j++) {
      const v = base + i * (k + 1) + j;
      idx.push(v, v + k + 1, v + 1, v + 1, v + k + 1, v + k + 2);
    }
  }
  return { positions: Float64Array.from(pos), index: Uint32Array.from(idx) };
}

describe('preserve volume', () => {
  for (const basis of ['bernstein', 'bspline'] as BasisKind[]) {
    it(`squashing a sphere to 60% of its height by a drag keeps its volume within 1e-4 every step, holds the constraints, and it bulges (${basis})`, () => {
      const sphere = icosphere(3);
      const lattice = fitLattice(sphere.positions, { counts: basis === 'bernstein' ? [4, 4, 4] : [5, 5, 5], basis, padding: 0.05 });
      const keeper = new VolumeKeeper(lattice, sphere.positions, sphere.index);
      const V0 = keeper.targetVolume;
      let top = 0, bottom = 0;
      for (let v = 0; v < sphere.positions.length / 3; v++) {
        if (sphere.positions[3 * v + 1] > sphere.positions[3 * top + 1]) top = v;
        if (sphere.positions[3 * v + 1] < sphere.positions[3 * bottom + 1]) bottom = v;
      }
      const topPoint = Array.from(sphere.positions.subarray(3 * top, 3 * top + 3)) as Vec3;
      const bottomPoint = Array.from(sphere.positions.subarray(3 * bottom, 3 * bottom + 3)) as Vec3;
      const height = topPoint[1] - bottomPoint[1];
      const session = new DirectManipulation(lattice, [{ point: topPoint }, { point: bottomPoint, pinned: true }]);
      for (let step = 1; step <= 5; step++) {
        const target: Vec3 = [topPoint[0], topPoint[1] - (0.4 * height * step) / 5, topPoint[2]];
        session.solve(target);
        const fix = keeper.correct(lattice, session.system);
        const out = deformed(lattice, sphere.positions);
        const V = signedVolume(out, sphere.index);
        expect(Math.abs(V - V0) / V0).toBeLessThanOrEqual(1e-4);
        expect(fix.relativeError).toBeLessThanOrEqual(1e-9);
        expect(fix.iterations).toBeGreaterThan(0);
        expect(Math.hypot(...lattice.evaluate(topPoint).map((x, d) => x - target[d]))).toBeLessThan(1e-9);
        expect(Math.hypot(...lattice.evaluate(bottomPoint).map((x, d) => x - bottomPoint[d]))).toBeLessThan(1e-9);
      }
      const out = deformed(lattice, sphere.positions);
      let equator = 0, yMax = -Infinity, yMin = Infinity;
      for (let v = 0; v < out.length / 3; v++) {
        equator = Math.max(equator, Math.hypot(out[3 * v], out[3 * v + 2]));
        yMax = Math.max(yMax, out[3 * v + 1]); yMin = Math.min(yMin, out[3 * v + 1]);
      }
      expect(equator).toBeGreaterThan(1.05); // it bulges (Bernstein 4³: 1.20, B-spline 5³: 1.08)
      expect((yMax - yMin) / height).toBeLessThan(0.8); // and stays squashed (the correction lifts the cap around the pinned pole a little)
      // and without the correction it would have lost volume
      session.solve([topPoint[0], topPoint[1] - 0.4 * height, topPoint[2]]);
      expect(keeper.volume(lattice) / V0).toBeLessThan(0.9);
    });
  }

  it('restores the volume after any edit, unconstrained, on every basis and outside mode', () => {
    fc.assert(fc.property(fc.integer(), fc.constantFrom(...ALL_BASES), fc.constantFrom<'keep' | 'extend'>('keep', 'extend'), (seed, basis, outside) => {
      const sphere = icosphere(2, 0.6, [0.1, 0, 0]);
      const random = rng(seed);
      const lattice = fitLattice(sphere.positions, { counts: [4, 4, 4], basis, outside, padding: 0.02 });
      const keeper = new VolumeKeeper(lattice, sphere.positions, sphere.index);
      const p = Float64Array.from(lattice.points);
      for (let i = 0; i < p.length; i++) p[i] += 0.15 * (random() - 0.5);
      lattice.setPoints(p);
      keeper.correct(lattice);
      const V = signedVolume(deformed(lattice, sphere.positions), sphere.index);
      expect(Math.abs(V - keeper.targetVolume) / keeper.targetVolume).toBeLessThanOrEqual(1e-9);
    }), { numRuns: 30 });
  });

  it('refuses an open mesh and a lattice of another shape', () => {
    const cube = unitCube();
    const lattice = fitLattice(cube.positions, { counts: [3, 3, 3] });
    expect(() => new VolumeKeeper(lattice, cube.positions, cube.index.slice(3))).toThrow(/open/);
    const keeper = new VolumeKeeper(lattice, cube.positions, cube.index);
    expect(() => keeper.correct(lattice.with({ counts: [4, 4, 4] }))).toThrow(/make a new VolumeKeeper/);
  });
});
