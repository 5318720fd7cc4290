// Threads carry a lattice's shape: a cylinder or sphere evaluated on workers matches one FfdBinding bit for bit.
import { describe, expect, it } from 'vitest';
import { FfdBinding } from '../../src/core/index.js';
import { ParallelBinding, ParallelEvaluator, sharedFloat32 } from '../../src/node/index.js';
import { rng } from '../core/helpers.js';
import { cylinderPoints, randomShaped, spherePoints } from '../core/shape/shapeHelpers.js';

const same = (a: ArrayBufferView, b: ArrayBufferView) =>
  Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));

describe('parallel evaluation of shaped lattices', () => {
  for (const shape of ['cylinder', 'sphere'] as const) {
    it(`${shape}: ParallelBinding and ParallelEvaluator match one FfdBinding bit for bit`, async () => {
      const random = rng(141);
      const lattice = randomShaped(random, { shape, counts: [4, 8, 4], outside: 'extend' });
      const n = 7001;
      const positions = shape === 'cylinder' ? cylinderPoints(lattice, random, n, [0, 1.2], [-0.1, 1.1]) : spherePoints(lattice, random, n, [0, 1.2]);
      const normals = positions.map(() => random() - 0.5);
      const want = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
      FfdBinding.bind(lattice, positions, normals).evaluate(lattice, want);
      const parallel = await ParallelBinding.bind(lattice, positions, normals, { threads: 3 });
      try {
        const got = { positions: sharedFloat32(3 * n), normals: sharedFloat32(3 * n) };
        await parallel.evaluate(lattice, got);
        expect(same(got.positions, want.positions)).toBe(true);
        expect(same(got.normals, want.normals)).toBe(true);
      } finally {
        await parallel.dispose();
      }
      const evaluator = new ParallelEvaluator({ threads: 2, chunkSize: 2000 });
      try {
        const got = { positions: sharedFloat32(3 * n), normals: sharedFloat32(3 * n) };
        await evaluator.evaluate(lattice, positions, normals, got);
        expect(same(got.positions, want.positions)).toBe(true);
        expect(same(got.normals, want.normals)).toBe(true);
      } finally {
        await evaluator.destroy();
      }
    });
  }
});
