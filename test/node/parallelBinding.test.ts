// ParallelBinding: bound once on worker threads, evaluated after edits, bit-identical to FfdBinding.
import { describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, Lattice, type BasisKind, type OutsideMode } from '../../src/core/index.js';
import { ParallelBinding, sharedFloat32 } from '../../src/node/index.js';
import { pointsAround, randomLattice, rng } from '../core/helpers.js';

const same = (a: ArrayBufferView, b: ArrayBufferView) =>
  Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));

describe('ParallelBinding', () => {
  for (const [basis, outside] of [['bernstein', 'keep'], ['bspline', 'extend'], ['catmull-rom', 'keep'], ['linear', 'extend']] as Array<[BasisKind, OutsideMode]>) {
    it(`${basis}, ${outside}: evaluations after edits match one FfdBinding bit for bit`, async () => {
      const random = rng(basis.length + outside.length);
      const lattice = randomLattice(random, [5, 4, 6], [basis, basis, basis], outside);
      const n = 7001;
      const positions = pointsAround(lattice, random, n, 0.3);
      const normals = pointsAround(lattice, random, n, 0);
      const parallel = await ParallelBinding.bind(lattice, positions, normals, { threads: 3 });
      const one = FfdBinding.bind(lattice, positions, normals);
      try {
        for (let edit = 0; edit < 2; edit++) {
          const got = { positions: sharedFloat32(3 * n), normals: new Float64Array(3 * n), detJ: new Float32Array(n) };
          const want = { positions: new Float32Array(3 * n), normals: new Float64Array(3 * n), detJ: new Float32Array(n) };
          await parallel.evaluate(lattice, got);
          one.evaluate(lattice, want);
          expect(same(got.positions, want.positions)).toBe(true);
          expect(same(got.normals, want.normals)).toBe(true);
          expect(same(got.detJ, want.detJ)).toBe(true);
          const p = lattice.getPoint(7);
          lattice.setPoint(7, [p[0] + 0.3, p[1] - 0.1, p[2]]);
        }
      } finally {
        await parallel.dispose();
      }
      await expect(parallel.evaluate(lattice, { positions: new Float32Array(3 * n) })).rejects.toThrow(/after dispose/);
    });
  }

  it('refuses a lattice of another shape, naming the cause', async () => {
    const random = rng(11);
    const lattice = randomLattice(random, [4, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const positions = pointsAround(lattice, random, 100);
    const parallel = await ParallelBinding.bind(lattice, positions, undefined, { threads: 2 });
    try {
      const other = randomLattice(random, [5, 4, 4], ['bernstein', 'bernstein', 'bernstein'], 'keep');
      await expect(parallel.evaluate(other, { positions: new Float64Array(300) })).rejects.toThrow(/bind again/);
      // same counts, another frame or basis: the owner's shape check (the workers get only the points)
      const f = lattice.frame;
      const moved = new Lattice({ frame: { origin: [f.origin[0] + 1, f.origin[1], f.origin[2]], axes: f.axes }, counts: [4, 4, 4], basis: 'bernstein' });
      const rebased = new Lattice({ frame: f, counts: [4, 4, 4], basis: 'bspline' });
      await expect(parallel.evaluate(moved, { positions: new Float64Array(300) })).rejects.toThrow(FfdError);
      await expect(parallel.evaluate(rebased, { positions: new Float64Array(300) })).rejects.toThrow(/frame, counts, bases or outside mode/);
      await expect(parallel.evaluate(lattice, { positions: new Float64Array(300), normals: new Float64Array(300) })).rejects.toThrow(/rest normals/);
    } finally {
      await parallel.dispose();
    }
  });
});
