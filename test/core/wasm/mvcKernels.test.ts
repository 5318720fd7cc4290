// The fast mean value kernel: the wasm SIMD module agrees bit for bit with its plain-JS twin (all
// faces, subsets of faces as an edit lists them, odd point counts, blocks), and the twin's
// per-face weights are the robust form's (mvcKernel.mvcFace, the reference's math) to rounding.
import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cageEdges, FACE_NORMAL, mvcEdgeTerms, mvcFace, mvcVertexTerms } from '../../../src/core/cage/mvcKernel.js';
import type { Cage } from '../../../src/core/cage/cage.js';
import { createMvcKernel } from '../../../src/core/wasm/cageKernels.js';
import { MvcKernels } from '../../../src/core/wasm/MvcKernels.js';
import { MVC_KERNELS_WASM } from '../../../src/core/wasm/mvcKernelsBinary.js';
import { mvcRunTopology, type MvcCageRun, type MvcKernel } from '../../../src/core/wasm/mvcLayout.js';
import { MvcTwin, thetaOverSin } from '../../../src/core/wasm/mvcTwin.js';
import { rng } from '../helpers.js';
import { bumpySphere, cup, icosphere } from '../cage/cages.js';

function runOf(cage: Cage, faces: Int32Array | null, values: Float64Array): MvcCageRun {
  return { vertices: cage.vertices, values, ...mvcRunTopology(cage.triangles, faces), tol: 1e-10 };
}

function results(kernel: MvcKernel, run: MvcCageRun, points: Float64Array) {
  const n = points.length / 3, W = new Float64Array(n), S = new Float64Array(3 * n), flag = new Uint8Array(n);
  kernel.run(run, points, W, S, flag);
  return { W, S, flag };
}

describe('mean value kernel', () => {
  it('is available here (Node 20 has WebAssembly SIMD), and createMvcKernel picks it', () => {
    expect(createMvcKernel()).toBeInstanceOf(MvcKernels);
  });

  it('agrees bit for bit with its plain-JS twin: whole cages and face subsets, any point count, flags included', () => {
    const wasm = MvcKernels.create()!, twin = new MvcTwin();
    fc.assert(fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), fc.integer({ min: 1, max: 9000 }), fc.boolean(), fc.boolean(), (seed, count, star, subset) => {
      const random = rng(seed);
      const cage = star ? bumpySphere(random, 1, 0.25) : cup(-0.3 - 0.5 * random());
      const faceCount = cage.triangles.length / 3;
      const faces = subset ? Int32Array.from({ length: 1 + Math.floor(random() * 8) }, () => Math.floor(random() * faceCount)).filter((f, i, a) => a.indexOf(f) === i) : null;
      const values = cage.vertices.map((x) => x + 0.2 * (2 * random() - 1));
      // random points, some of them at listed cage vertices (flagged)
      const run = runOf(cage, faces, values), listed = run.vertexList;
      const points = Float64Array.from({ length: 3 * count }, () => 2.6 * random() - 1.3);
      for (let k = 0; k < Math.min(count, 20); k++) {
        const j = listed[Math.floor(random() * listed.length)];
        points.set(cage.vertices.subarray(3 * j, 3 * j + 3), 3 * Math.floor(random() * count));
      }
      const a = results(wasm, run, points), b = results(twin, run, points);
      expect(Array.from(a.flag)).toEqual(Array.from(b.flag));
      for (let i = 0; i < count; i++) {
        if (a.flag[i]) continue; // W and S are undefined there
        expect([a.W[i], a.S[3 * i], a.S[3 * i + 1], a.S[3 * i + 2]]).toEqual([b.W[i], b.S[3 * i], b.S[3 * i + 1], b.S[3 * i + 2]]);
      }
      expect(a.flag.some((f) => f === 1)).toBe(true); // the cage vertices among the points
    }), { numRuns: 25 });
  });

  it("gives each face's corners the robust form's weights, to rounding", () => {
    const random = rng(9), twin = new MvcTwin();
    for (const cage of [icosphere(1), bumpySphere(random, 1, 0.3), cup()]) {
      const n = cage.vertices.length / 3, t = cage.triangles, { edgeEnds, faceEdges } = cageEdges(n, t);
      const U = new Float64Array(4 * n), T = new Float64Array(edgeEnds.length), w = new Float64Array(3);
      for (let trial = 0; trial < 20; trial++) {
        const x = [0, 1, 2].map(() => 2.4 * random() - 1.2);
        mvcVertexTerms(cage.vertices, x[0], x[1], x[2], null, n, 1e-10, U);
        mvcEdgeTerms(U, edgeEnds, null, edgeEnds.length / 2, T);
        for (let f = 0; f < t.length / 3; f++) {
          if (mvcFace(U, T, t[3 * f], t[3 * f + 1], t[3 * f + 2], faceEdges[3 * f], faceEdges[3 * f + 1], faceEdges[3 * f + 2], w) !== FACE_NORMAL) continue;
          for (let c = 0; c < 3; c++) {
            const values = new Float64Array(3 * n); values[3 * t[3 * f + c]] = 1; // S.x = corner c's weight
            const r = results(twin, runOf(cage, Int32Array.of(f), values), Float64Array.from(x));
            if (r.flag[0]) continue;
            expect(Math.abs(r.S[0] - w[c])).toBeLessThanOrEqual(1e-11 * Math.max(1, Math.abs(w[c])));
          }
        }
      }
    }
  });

  it('takes θ / sin θ within 4 ε (relative) of 2 (θ/2) / (2 pa pb), θ in (0, π)', () => {
    for (let k = 1; k < 20000; k++) {
      const half = (k / 20000) * (Math.PI / 2), pa = Math.sin(half), pb = Math.cos(half);
      const want = (2 * half) / (2 * pa * pb);
      expect(Math.abs(thetaOverSin(pa, pb) - want)).toBeLessThanOrEqual(4 * Number.EPSILON * want);
    }
  });
});

describe('generated mean value binary', () => {
  it('is up to date with mvcKernels.wat (rebuilt in memory with wabt)', async () => {
    const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
    const build = (await import(script)) as {
      compileWat(path: string): Promise<Uint8Array<ArrayBuffer>>;
      mvcBinaryModuleSource(bytes: Uint8Array): string;
      MVC_WAT_PATH: string; MVC_BINARY_TS_PATH: string;
    };
    const bytes = await build.compileWat(build.MVC_WAT_PATH);
    const committed = Uint8Array.from(atob(MVC_KERNELS_WASM), (ch) => ch.charCodeAt(0));
    expect(Buffer.from(committed).equals(Buffer.from(bytes)), 'src/core/wasm/mvcKernelsBinary.ts is stale: run `npm run build:wasm`').toBe(true);
    expect(await readFile(build.MVC_BINARY_TS_PATH, 'utf8')).toBe(build.mvcBinaryModuleSource(bytes));
  });
});
