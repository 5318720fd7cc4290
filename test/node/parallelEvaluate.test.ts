// Parallel full evaluation is bit-identical to one binding of all the points: every basis, both
// outside modes, float32 and float64 targets, positions, normals and det J, chunks cut anywhere.
import { afterAll, describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, type BasisKind, type DeformTarget, type Lattice, type OutsideMode, type Vec3 } from '../../src/core/index.js';
import { ParallelEvaluator, evaluateParallel, isShared, sharedFloat32, sharedFloat64 } from '../../src/node/index.js';
import { splitIntoChunks } from '../../src/parallel/chunkTask.js';
import { ALL_BASES, pointsAround, randomLattice, rng } from '../core/helpers.js';

const pool = new ParallelEvaluator({ threads: 2, chunkSize: 777 });
afterAll(() => pool.destroy());

function unitNormals(random: () => number, n: number): Float64Array {
  const out = new Float64Array(3 * n);
  for (let p = 0; p < n; p++) {
    const x = random() - 0.5, y = random() - 0.5, z = random() - 0.5, len = Math.hypot(x, y, z) || 1;
    out[3 * p] = x / len; out[3 * p + 1] = y / len; out[3 * p + 2] = z / len;
  }
  return out;
}

type Make = (n: number) => Float32Array | Float64Array;
const f64: Make = (n) => new Float64Array(n), f32: Make = (n) => new Float32Array(n);

function targetOf(make: Make, n: number, withNormals: boolean): DeformTarget {
  return { positions: make(3 * n), normals: withNormals ? make(3 * n) : undefined, detJ: make(n) };
}

const bytes = (a: ArrayBufferView | undefined) => (a ? Buffer.from(a.buffer, a.byteOffset, a.byteLength) : undefined);

function expectSame(got: DeformTarget, want: DeformTarget): void {
  expect(bytes(got.positions)!.equals(bytes(want.positions)!)).toBe(true);
  if (want.normals) expect(bytes(got.normals)!.equals(bytes(want.normals)!)).toBe(true);
  if (want.detJ) expect(bytes(got.detJ)!.equals(bytes(want.detJ)!)).toBe(true);
}

const counts: Record<BasisKind, Vec3> = { bernstein: [4, 3, 5], bspline: [7, 5, 6], linear: [3, 4, 2], 'catmull-rom': [6, 4, 5] };
const cases: Array<[string, [BasisKind, BasisKind, BasisKind], Vec3]> = [
  ...ALL_BASES.map((b): [string, [BasisKind, BasisKind, BasisKind], Vec3] => [b, [b, b, b], counts[b]]),
  ['bernstein-4 (cubic kernel)', ['bernstein', 'bernstein', 'bernstein'], [4, 4, 4]],
  ['mixed', ['bspline', 'bernstein', 'catmull-rom'], [6, 4, 5]],
];

describe('ParallelEvaluator', () => {
  for (const [name, basis, c] of cases) {
    for (const outside of ['keep', 'extend'] as OutsideMode[]) {
      for (const [type, make] of [['float64', f64], ['float32', f32]] as const) {
        it(`${name}, ${outside}, ${type} target: bit-identical to one binding`, async () => {
          const random = rng(name.length * 7 + outside.length * 3 + type.length);
          const lattice: Lattice = randomLattice(random, c, basis, outside, 0.25);
          const n = 6000;
          const positions = pointsAround(lattice, random, n, 0.3);
          const normals = unitNormals(random, n);
          const want = targetOf(make, n, true);
          FfdBinding.bind(lattice, positions, normals).evaluate(lattice, want);
          const got = targetOf(make, n, true);
          await pool.evaluate(lattice, positions, normals, got);
          expectSame(got, want);
          // the comparison means something: the lattice moved the points
          let moved = 0;
          for (let i = 0; i < 3 * n; i++) if (Math.fround(positions[i]) !== Math.fround(want.positions[i])) moved++;
          expect(moved).toBeGreaterThan(n / 2);
        });
      }
    }
  }

  it('writes into shared targets in place, without normals too', async () => {
    const random = rng(99);
    const lattice = randomLattice(random, [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const n = 5000;
    const positions = sharedFloat64(3 * n);
    positions.set(pointsAround(lattice, random, n));
    const got = { positions: sharedFloat32(3 * n), detJ: sharedFloat64(n) };
    await pool.evaluate(lattice, positions, undefined, got);
    expect(isShared(got.positions)).toBe(true);
    const want = { positions: new Float32Array(3 * n), detJ: new Float64Array(n) };
    FfdBinding.bind(lattice, positions).evaluate(lattice, want);
    expectSame(got, want);
  });

  it('evaluateParallel with the default chunking and threads: 1 agree with one binding', async () => {
    const random = rng(5);
    const lattice = randomLattice(random, [10, 10, 10], ['bspline', 'bspline', 'bspline'], 'extend');
    const n = 40000; // above two default chunks
    const positions = pointsAround(lattice, random, n);
    const want = { positions: new Float64Array(3 * n) };
    FfdBinding.bind(lattice, positions).evaluate(lattice, want);
    for (const threads of [1, 2]) {
      const got = { positions: new Float64Array(3 * n) };
      await evaluateParallel(lattice, positions, undefined, got, { threads });
      expectSame(got, want);
    }
  });

  it('starts no more workers than there are chunks of work, however many threads are allowed', async () => {
    const random = rng(8);
    const lattice = randomLattice(random, [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const n = 40000; // two default chunks
    const positions = pointsAround(lattice, random, n);
    const want = { positions: new Float64Array(3 * n) };
    FfdBinding.bind(lattice, positions).evaluate(lattice, want);
    const evaluator = new ParallelEvaluator({ threads: 64 });
    try {
      expect(evaluator.workers).toBe(0);
      const got = { positions: new Float64Array(3 * n) };
      await evaluator.evaluate(lattice, positions, undefined, got);
      expectSame(got, want);
      expect(evaluator.workers).toBe(splitIntoChunks(n, 64).length);
      expect(evaluator.workers).toBe(2);
    } finally {
      await evaluator.destroy();
    }
    expect(evaluator.workers).toBe(0);
  });

  it('refuses bad threads, targets and points with FfdError before any work', async () => {
    const random = rng(3);
    const lattice = randomLattice(random, [3, 3, 3], ['linear', 'linear', 'linear'], 'keep');
    expect(() => new ParallelEvaluator({ threads: 0 })).toThrow(/threads/);
    expect(() => new ParallelEvaluator({ threads: 1.5 })).toThrow(FfdError);
    const positions = pointsAround(lattice, random, 2000);
    await expect(pool.evaluate(lattice, positions, undefined, { positions: new Float64Array(3) })).rejects.toThrow(/target.positions/);
    await expect(pool.evaluate(lattice, positions, undefined, { positions: new Float64Array(6000), normals: new Float64Array(6000) })).rejects.toThrow(/rest normals/);
    positions[4000] = Number.NaN;
    await expect(pool.evaluate(lattice, positions, undefined, { positions: new Float64Array(6000) })).rejects.toThrow(/point 1333/);
  });
});

describe('splitIntoChunks', () => {
  it('covers 0..count with contiguous, non-empty ranges', () => {
    for (const [count, threads, size] of [[0, 2, undefined], [10, 3, undefined], [100000, 2, undefined], [5000, 2, 777], [1, 8, 1]] as const) {
      const ranges = splitIntoChunks(count, threads, size);
      let at = 0;
      for (const [from, to] of ranges) { expect(from).toBe(at); expect(to).toBeGreaterThan(from); at = to; }
      expect(at).toBe(count);
      if (size) expect(ranges.every(([a, b]) => b - a <= size)).toBe(true);
    }
    expect(splitIntoChunks(1_000_000, 2).length).toBe(8);
  });
});
