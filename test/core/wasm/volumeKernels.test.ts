import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createVolumeScatter } from '../../../src/core/wasm/kernels.js';
import { VolumeKernels } from '../../../src/core/wasm/VolumeKernels.js';
import { VOLUME_KERNELS_WASM } from '../../../src/core/wasm/volumeKernelsBinary.js';
import type { VolumeScatter } from '../../../src/core/wasm/volumeLayout.js';
import { ReferenceVolumeScatter } from '../../../src/core/wasm/volumeScatterReference.js';
import { rng } from '../helpers.js';

/** Both implementations filled with the same random weights and gradients. */
function filled(seed: number, vertices: number, m: [number, number, number]): VolumeScatter[] {
  const s = m[0] + m[1] + m[2], nodes = m[0] * m[1] * m[2];
  const pair = [VolumeKernels.create()!, new ReferenceVolumeScatter()].map((k) => k.reserve(vertices, s, nodes));
  const random = rng(seed);
  const w = Float64Array.from({ length: vertices * s }, () => random());
  const g = Float64Array.from({ length: 4 * vertices }, (_, i) => (i % 4 === 3 ? 0 : 2 * random() - 1));
  for (const k of pair) { k.weights.set(w); k.grad.set(g); }
  return pair;
}

describe('volume-gradient scatter kernel', () => {
  it('is available here (Node 20 has WebAssembly SIMD), and createVolumeScatter picks it', () => {
    expect(createVolumeScatter()).toBeInstanceOf(VolumeKernels);
  });

  it('agrees bit for bit with its plain-JS twin, runs of any length, offset and node counts', () => {
    fc.assert(fc.property(fc.integer(), fc.tuple(fc.integer({ min: 1, max: 5 }), fc.integer({ min: 1, max: 5 }), fc.integer({ min: 1, max: 5 })),
      fc.integer({ min: 1, max: 300 }), fc.integer({ min: 0, max: 40 }), (seed, m, n, first) => {
        const [wasm, twin] = filled(seed, first + n + 3, m);
        for (const k of [wasm, twin]) { k.acc.fill(0.25); k.scatterRun(first, n, ...m); }
        expect(Array.from(wasm.acc)).toEqual(Array.from(twin.acc));
      }), { numRuns: 60 });
  });

  it('is the sum over the run of (wx_a·wy_b)·wz_c·∂V/∂x (written out per node)', () => {
    const m: [number, number, number] = [2, 3, 4], n = 7, first = 2, s = 9;
    const [wasm] = filled(5, 12, m);
    wasm.scatterRun(first, n, ...m);
    const W = wasm.weights, G = wasm.grad;
    for (let a = 0; a < 2; a++) for (let b = 0; b < 3; b++) for (let c = 0; c < 4; c++) for (let d = 0; d < 3; d++) {
      let sum = 0;
      for (let v = first; v < first + n; v++) sum += W[v * s + a] * W[v * s + 2 + b] * W[v * s + 5 + c] * G[4 * v + d];
      expect(wasm.acc[4 * ((a * 3 + b) * 4 + c) + d]).toBeCloseTo(sum, 13);
    }
    expect(wasm.acc.filter((_, i) => i % 4 === 3).every((x) => x === 0)).toBe(true);
  });

  it('refuses a run outside the reserved room, and empties its views on dispose', () => {
    for (const k of [VolumeKernels.create()!, new ReferenceVolumeScatter()] as VolumeScatter[]) {
      k.reserve(10, 12, 64);
      expect(() => k.scatterRun(5, 6, 4, 4, 4)).toThrow(RangeError);
      expect(() => k.scatterRun(0, 1, 4, 4, 5)).toThrow(RangeError);
      expect(() => k.scatterRun(0, 0, 4, 4, 4)).toThrow(RangeError);
      k.dispose();
      expect(k.weights.length + k.grad.length + k.acc.length).toBe(0);
    }
  });
});

describe('generated volume binary', () => {
  it('is up to date with volumeKernels.wat (rebuilt in memory with wabt)', async () => {
    const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
    const build = (await import(script)) as {
      compileWat(path: string): Promise<Uint8Array<ArrayBuffer>>;
      volumeBinaryModuleSource(bytes: Uint8Array): string;
      VOLUME_WAT_PATH: string; VOLUME_BINARY_TS_PATH: string;
    };
    const bytes = await build.compileWat(build.VOLUME_WAT_PATH);
    const committed = Uint8Array.from(atob(VOLUME_KERNELS_WASM), (ch) => ch.charCodeAt(0));
    expect(Buffer.from(committed).equals(Buffer.from(bytes)),
      'src/core/wasm/volumeKernelsBinary.ts is stale: run `npm run build:wasm`').toBe(true);
    expect(await readFile(build.VOLUME_BINARY_TS_PATH, 'utf8')).toBe(build.volumeBinaryModuleSource(bytes));
    expect(WebAssembly.validate(bytes)).toBe(true);
  });
});
