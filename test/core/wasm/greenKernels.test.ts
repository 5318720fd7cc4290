// The fast Green kernel: the wasm SIMD module agrees bit for bit with its plain-JS twin (odd point
// counts, blocks, flags), its log and atan2 are within a few ulps of Math's, the twin's sums are the
// robust path's (greenKernel.ts) to rounding, and points near the surface are flagged.
import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Cage } from '../../../src/core/cage/cage.js';
import { greenGeometry } from '../../../src/core/cage/greenKernel.js';
import { faceNormals, greenFaceTerms } from '../../../src/core/cage/greenPasses.js';
import { createGreenKernel } from '../../../src/core/wasm/cageKernels.js';
import { GreenKernels } from '../../../src/core/wasm/GreenKernels.js';
import { GREEN_KERNELS_WASM } from '../../../src/core/wasm/greenKernelsBinary.js';
import { greenRunFaces, type GreenCageRun, type GreenKernel } from '../../../src/core/wasm/greenLayout.js';
import { atan2Of, GreenTwin, logOf } from '../../../src/core/wasm/greenTwin.js';
import { CageBinding } from '../../../src/core/cage/cageBinding.js';
import { rng } from '../helpers.js';
import { bumpySphere, cup } from '../cage/cages.js';

function runOf(cage: Cage, posed: Float64Array, near = 1e-7): GreenCageRun {
  const g = greenGeometry(cage.vertices, cage.triangles, faceNormals(cage.vertices, cage.triangles));
  const terms = new Float64Array(cage.triangles.length);
  greenFaceTerms(cage.vertices, posed, cage.triangles, null, terms);
  return { vertices: cage.vertices, values: posed, edgeEnds: g.edgeEnds, edgeDir: g.edgeDir, ...greenRunFaces(cage.triangles, g.faceEdges, g.normals, g.edgeNormals, g.edgeLength, terms), near };
}

function results(kernel: GreenKernel, run: GreenCageRun, points: Float64Array) {
  const n = points.length / 3, T = new Float64Array(n), S = new Float64Array(3 * n), flag = new Uint8Array(n);
  kernel.run(run, points, T, S, flag);
  return { T, S, flag };
}

describe('Green kernel', () => {
  it('is available here (Node 20 has WebAssembly SIMD), and createGreenKernel picks it', () => {
    expect(createGreenKernel()).toBeInstanceOf(GreenKernels);
  });

  it('agrees bit for bit with its plain-JS twin, flags included, any point count', () => {
    const wasm = GreenKernels.create()!, twin = new GreenTwin();
    fc.assert(fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), fc.integer({ min: 1, max: 5000 }), fc.boolean(), (seed, count, star) => {
      const random = rng(seed);
      const cage = star ? bumpySphere(random, 1, 0.25) : cup(-0.3 - 0.5 * random());
      const posed = cage.vertices.map((x) => x + 0.2 * (2 * random() - 1));
      const run = runOf(cage, posed);
      const points = Float64Array.from({ length: 3 * count }, () => 2.6 * random() - 1.3);
      // some points at cage vertices and on faces (flagged)
      const n = cage.vertices.length / 3, t = cage.triangles;
      for (let k = 0; k < Math.min(count, 20); k++) {
        const at = 3 * Math.floor(random() * count);
        if (k % 2) { const j = Math.floor(random() * n); points.set(cage.vertices.subarray(3 * j, 3 * j + 3), at); }
        else { const f = Math.floor(random() * t.length / 3); for (let a = 0; a < 3; a++) points[at + a] = (cage.vertices[3 * t[3 * f] + a] + cage.vertices[3 * t[3 * f + 1] + a] + cage.vertices[3 * t[3 * f + 2] + a]) / 3; }
      }
      const a = results(wasm, run, points), b = results(twin, run, points);
      expect(Array.from(a.flag)).toEqual(Array.from(b.flag));
      for (let i = 0; i < count; i++) {
        if (a.flag[i]) continue; // T and S are undefined there
        expect([a.T[i], a.S[3 * i], a.S[3 * i + 1], a.S[3 * i + 2]]).toEqual([b.T[i], b.S[3 * i], b.S[3 * i + 1], b.S[3 * i + 2]]);
      }
      expect(a.flag.some((f) => f === 1)).toBe(true);
      if (count > 40) expect(a.flag.some((f) => f === 0)).toBe(true);
    }), { numRuns: 20 });
  });

  it('takes log within 2 ulps of Math.log and atan2 within 2 ulps of π (absolute) of Math.atan2', () => {
    const random = rng(5), bits = new Float64Array(1), hi = new Uint32Array(bits.buffer);
    for (let k = 0; k < 20000; k++) {
      const x = Math.exp(80 * random() - 40);
      const want = Math.log(x);
      expect(Math.abs(logOf(x, bits, hi) - want)).toBeLessThanOrEqual(2 * Number.EPSILON * Math.max(1, Math.abs(want)));
      const y = Math.abs(Math.tan(Math.PI * (random() - 0.5))) * random(), xx = 4 * random() - 2;
      expect(Math.abs(atan2Of(y, xx) - Math.atan2(y, xx))).toBeLessThanOrEqual(2 * Number.EPSILON * Math.PI);
    }
    expect(atan2Of(1, 0)).toBe(Math.PI / 2);
    expect(atan2Of(0, -1)).toBe(Math.PI);
  });

  it("gives the robust path's deformed points to 1e-12 of the diagonal where it does not flag", () => {
    const random = rng(21), twin = new GreenTwin();
    for (const cage of [bumpySphere(random, 1, 0.3), cup()]) {
      const posed = cage.vertices.map((x) => x + 0.1 * (2 * random() - 1));
      const points = Float64Array.from({ length: 600 }, () => 2.4 * random() - 1.2);
      const robustOut = points.slice(), fastOut = points.slice();
      // the robust path alone: a kernel that flags every point
      const flagAll: GreenKernel = { run: (_c, p, _T, _S, flag) => flag.fill(1, 0, p.length / 3), dispose: () => {} };
      CageBinding.bind(cage, points, 'green', posed, robustOut, { greenKernel: flagAll });
      CageBinding.bind(cage, points, 'green', posed, fastOut, { greenKernel: twin });
      const r = results(twin, runOf(cage, posed), points);
      expect(r.flag.filter((f) => f === 0).length).toBeGreaterThan(150);
      for (let i = 0; i < robustOut.length; i++) expect(Math.abs(fastOut[i] - robustOut[i])).toBeLessThanOrEqual(1e-12 * 4);
    }
  });
});

describe('generated Green binary', () => {
  it('is up to date with greenKernels.wat (rebuilt in memory with wabt)', async () => {
    const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
    const build = (await import(script)) as {
      compileWat(path: string): Promise<Uint8Array<ArrayBuffer>>;
      greenBinaryModuleSource(bytes: Uint8Array): string;
      GREEN_WAT_PATH: string; GREEN_BINARY_TS_PATH: string;
    };
    const bytes = await build.compileWat(build.GREEN_WAT_PATH);
    const committed = Uint8Array.from(atob(GREEN_KERNELS_WASM), (ch) => ch.charCodeAt(0));
    expect(Buffer.from(committed).equals(Buffer.from(bytes)), 'src/core/wasm/greenKernelsBinary.ts is stale: run `npm run build:wasm`').toBe(true);
    expect(await readFile(build.GREEN_BINARY_TS_PATH, 'utf8')).toBe(build.greenBinaryModuleSource(bytes));
  });
});
