// Test page (served by Vite's dev server in webParallel.test.ts): evaluates with WebParallelEvaluator
// on Web Workers and with one FfdBinding, and reports whether the bytes agree.
import { FfdBinding, type BasisKind, type OutsideMode } from '../../src/core/index.js';
import { WebParallelEvaluator } from '../../src/web/index.js';
import { pointsAround, randomLattice, rng } from '../core/helpers.js';

const same = (a: ArrayBufferView, b: ArrayBufferView): boolean => {
  const x = new Uint8Array(a.buffer, a.byteOffset, a.byteLength), y = new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
  if (x.length !== y.length) return false;
  for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
  return true;
};

async function run(): Promise<{ sharesMemory: boolean; results: string[] }> {
  const evaluator = new WebParallelEvaluator({
    threads: 2, chunkSize: 999,
    createWorker: () => new Worker(new URL('/src/web/evaluateWorker.ts', location.href), { type: 'module' }),
  });
  const results: string[] = [];
  const cases: Array<[BasisKind, OutsideMode, boolean]> = [['bernstein', 'keep', false], ['bspline', 'extend', true], ['catmull-rom', 'keep', true], ['linear', 'extend', false]];
  for (const [basis, outside, f32] of cases) {
    const random = rng(basis.length);
    const lattice = randomLattice(random, [5, 4, 4], [basis, basis, basis], outside);
    const n = 5000;
    const positions = pointsAround(lattice, random, n, 0.3), normals = pointsAround(lattice, random, n, 0);
    const Out = f32 ? Float32Array : Float64Array;
    const want = { positions: new Out(3 * n), normals: new Out(3 * n), detJ: new Out(n) };
    const got = { positions: new Out(3 * n), normals: new Out(3 * n), detJ: new Out(n) };
    FfdBinding.bind(lattice, positions, normals).evaluate(lattice, want);
    await evaluator.evaluate(lattice, positions, normals, got);
    const ok = same(got.positions, want.positions) && same(got.normals, want.normals) && same(got.detJ, want.detJ) && got.positions.some((v, i) => v !== positions[i]);
    results.push(`${basis} ${outside} ${f32 ? 'f32' : 'f64'}: ${ok ? 'identical' : 'DIFFERENT'}`);
  }
  evaluator.dispose();
  return { sharesMemory: evaluator.sharesMemory, results };
}

(window as unknown as { __result: Promise<unknown> }).__result = run().catch((e: Error) => ({ error: String(e.stack ?? e) }));
