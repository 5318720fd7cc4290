import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DirectManipulation, fitLattice, VolumeKeeper, type BasisKind, type Lattice, type Vec3 } from '../../../src/core/index.js';
import { ReferenceVolumeKeeper } from '../../../src/core/solve/volumeKeeperReference.js';
import { maxAbsDiff, rng } from '../helpers.js';
import { coincidentGroups } from './denseReference.js';
import { icosphere } from './meshes.js';

interface Case { shape: 'cylinder' | 'sphere'; counts: Vec3; basis: BasisKind }
const CASES: Case[] = [
  { shape: 'cylinder', counts: [3, 8, 4], basis: 'bernstein' },
  { shape: 'cylinder', counts: [4, 6, 5], basis: 'catmull-rom' },
  { shape: 'sphere', counts: [3, 8, 4], basis: 'bernstein' },
  { shape: 'sphere', counts: [4, 7, 5], basis: 'linear' },
];

/** The enclosed volume of the mesh with every vertex moved by Lattice.evaluate (plain triple products). */
function plainVolume(lattice: Lattice, mesh: { positions: Float64Array; index: Uint32Array }): number {
  const p: Vec3[] = [];
  for (let v = 0; v < mesh.positions.length / 3; v++) p.push(lattice.evaluate([mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]]));
  let sum = 0;
  for (let t = 0; t < mesh.index.length; t += 3) {
    const [a, b, c] = [p[mesh.index[t]], p[mesh.index[t + 1]], p[mesh.index[t + 2]]];
    sum += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return sum / 6;
}

/** The lattice with every unknown (a tied group moving as one, or a single point) moved at random by up to `amount`. */
function perturbed(lattice: Lattice, random: () => number, amount: number): Float64Array {
  const p = Float64Array.from(lattice.points);
  for (const g of coincidentGroups(lattice)) {
    const d = [0, 1, 2].map(() => amount * (random() - 0.5));
    for (const q of g) for (let a = 0; a < 3; a++) p[3 * q + a] += d[a];
  }
  return p;
}

function expectTied(lattice: Lattice): void {
  for (const g of coincidentGroups(lattice)) for (const q of g) expect(lattice.getPoint(q)).toEqual(lattice.getPoint(g[0]));
}

describe('preserve volume on cylinders and spheres', () => {
  it('restores the volume after any edit (measured through Lattice.evaluate), and tied points stay tied', () => {
    fc.assert(fc.property(fc.integer(), fc.constantFrom(...CASES), (seed, c) => {
      const mesh = icosphere(2, 0.6, [0.1, 0, 0.05]);
      const lattice = fitLattice(mesh.positions, { shape: c.shape, counts: c.counts, basis: c.basis, padding: 0.05 });
      const keeper = new VolumeKeeper(lattice, mesh.positions, mesh.index);
      expect(keeper.targetVolume).toBeCloseTo(plainVolume(lattice, mesh), 12);
      lattice.setPoints(perturbed(lattice, rng(seed), 0.2));
      const result = keeper.correct(lattice);
      expect(result.relativeError).toBeLessThanOrEqual(1e-9);
      expect(Math.abs(plainVolume(lattice, mesh) - keeper.targetVolume) / keeper.targetVolume).toBeLessThanOrEqual(1e-9);
      expectTied(lattice);
    }), { numRuns: 24 });
  });

  it('moves along ∂V/∂P over the unknowns: one correction is parallel to the gradient measured by central differences', () => {
    for (const c of CASES) {
      const mesh = icosphere(2, 0.6, [0.1, 0, 0.05]);
      const lattice = fitLattice(mesh.positions, { shape: c.shape, counts: c.counts, basis: c.basis, padding: 0.05 });
      const keeper = new VolumeKeeper(lattice, mesh.positions, mesh.index, { maxIterations: 1 });
      lattice.setPoints(perturbed(lattice, rng(5), 0.2));
      const unknowns = coincidentGroups(lattice), start = Float64Array.from(lattice.points), h = 1e-5;
      const probe = lattice.clone(), grad: number[] = [];
      for (const g of unknowns) for (let a = 0; a < 3; a++) {
        const at = (e: number): number => { const p = Float64Array.from(start); for (const q of g) p[3 * q + a] += e; probe.setPoints(p); return plainVolume(probe, mesh); };
        grad.push((at(h) - at(-h)) / (2 * h));
      }
      keeper.correct(lattice);
      const step = unknowns.flatMap((g) => [0, 1, 2].map((a) => lattice.points[3 * g[0] + a] - start[3 * g[0] + a]));
      const dot = step.reduce((s, v, i) => s + v * grad[i], 0), norms = Math.hypot(...step) * Math.hypot(...grad);
      expect(Math.abs(dot) / norms).toBeGreaterThan(1 - 1e-8);
      expectTied(lattice);
    }
  });

  it('VolumeKeeper agrees with ReferenceVolumeKeeper, and during a drag the drag and the pin still hold', () => {
    for (const c of CASES) {
      const mesh = icosphere(2, 0.6, [0.1, 0, 0.05]);
      const fast = fitLattice(mesh.positions, { shape: c.shape, counts: c.counts, basis: c.basis, padding: 0.05 });
      const plain = fast.clone();
      const keeper = new VolumeKeeper(fast, mesh.positions, mesh.index);
      const reference = new ReferenceVolumeKeeper(plain, mesh.positions, mesh.index);
      const grab: Vec3 = [0.1, 0.6, 0.05], pin: Vec3 = [0.1, -0.6, 0.05];
      const constraints = [{ point: grab }, { point: pin, pinned: true }];
      const sa = new DirectManipulation(fast, constraints), sb = new DirectManipulation(plain, constraints);
      const pinAt = fast.evaluate(pin);
      for (let step = 1; step <= 3; step++) {
        const target: Vec3 = [0.1 + 0.05 * step, 0.6 - 0.08 * step, 0.05];
        sa.solve(target); sb.solve(target);
        const before = Float64Array.from(plain.points);
        const a = keeper.correct(fast, sa.system), b = reference.correct(plain, sb.system);
        expect(a.iterations).toBe(b.iterations);
        expect(Array.from(a.changed)).toEqual(Array.from(b.changed));
        expect(maxAbsDiff(fast.points, plain.points)).toBeLessThanOrEqual(1e-10 * maxAbsDiff(plain.points, before));
        expect(a.relativeError).toBeLessThanOrEqual(1e-9);
        expect(maxAbsDiff(fast.evaluate(grab), target)).toBeLessThan(1e-9);
        expect(maxAbsDiff(fast.evaluate(pin), pinAt)).toBeLessThan(1e-9);
        expectTied(fast);
      }
    }
  });
});
