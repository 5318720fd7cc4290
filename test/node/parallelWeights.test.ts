// Weights and the falloff outside mode on the threads: bit-identical to one binding of all the points.
import { afterAll, describe, expect, it } from 'vitest';
import { FfdBinding, type DeformTarget } from '../../src/core/index.js';
import { ParallelBinding, ParallelEvaluator } from '../../src/node/index.js';
import { pointsAround, randomLattice, rng } from '../core/helpers.js';

const pool = new ParallelEvaluator({ threads: 2, chunkSize: 777 });
afterAll(() => pool.destroy());

const bytes = (a: ArrayBufferView | undefined) => (a ? Buffer.from(a.buffer, a.byteOffset, a.byteLength) : undefined);
function expectSame(got: DeformTarget, want: DeformTarget): void {
  expect(bytes(got.positions)!.equals(bytes(want.positions)!)).toBe(true);
  expect(bytes(got.normals)!.equals(bytes(want.normals)!)).toBe(true);
  expect(bytes(got.detJ)!.equals(bytes(want.detJ)!)).toBe(true);
}

describe('threads with weights and falloff', () => {
  for (const outside of ['keep', 'falloff'] as const) {
    it(`${outside}: ParallelEvaluator and ParallelBinding equal one weighted binding bit for bit`, async () => {
      const random = rng(outside === 'keep' ? 11 : 12);
      const base = randomLattice(random, [4, 4, 4], ['bspline', 'bernstein', 'bspline'], 'extend', 0.2);
      const l = outside === 'keep' ? base.with({ outside: 'keep' }) : base.with({ outside: 'falloff', falloff: { distance: 0.6 } });
      const n = 5000;
      const pts = pointsAround(l, random, n, 0.5);
      const nrm = pointsAround(l, random, n, 0.5).map((v) => v - 0.5);
      const weights = { weights: Float32Array.from({ length: n }, (_, p) => (p % 5 === 0 ? 0 : random())), strength: 0.7, invertWeights: outside === 'keep' };
      const make = (): DeformTarget => ({ positions: new Float32Array(3 * n), normals: new Float32Array(3 * n), detJ: new Float32Array(n) });
      const want = make();
      FfdBinding.bind(l, pts, nrm, weights).evaluate(l, want);
      const got = make();
      await pool.evaluate(l, pts, nrm, got, weights);
      expectSame(got, want);
      const pb = await ParallelBinding.bind(l, pts, nrm, { threads: 2 }, weights);
      try {
        const again = make();
        await pb.evaluate(l, again);
        expectSame(again, want);
      } finally { await pb.dispose(); }
    });
  }

  it('refuses bad weights before any worker starts, naming the point in the whole set', async () => {
    const random = rng(5);
    const l = randomLattice(random, [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const n = 3000, pts = pointsAround(l, random, n);
    const weights = new Float32Array(n).fill(0.5); weights[2500] = 2;
    await expect(pool.evaluate(l, pts, undefined, { positions: new Float64Array(3 * n) }, { weights })).rejects.toThrow(/point 2500 has weight 2/);
    await expect(ParallelBinding.bind(l, pts, undefined, { threads: 2 }, { weights: weights.subarray(1) })).rejects.toThrow(/expected 3000 weights/);
  });
});
