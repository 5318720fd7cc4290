import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { TensorKernels } from '../../../src/core/wasm/TensorKernels.js';
import { TENSOR_KERNELS_WASM } from '../../../src/core/wasm/tensorKernelsBinary.js';
import {
  ReferenceTensorKernels, contract32Reference, contractReference, contractWithDerivativesReference,
} from '../../../src/core/wasm/contractReference.js';
import { createTensorContractor } from '../../../src/core/wasm/kernels.js';
import { strideFor, type TensorContractor } from '../../../src/core/wasm/tensorLayout.js';
import { AxisBasis } from '../../../src/core/basis.js';

/** Deterministic values in [-1, 1) (Park–Miller), so a fast-check seed reproduces a case. */
function filler(seed: number): () => number {
  let s = (seed % 2147483646) + 1;
  return () => (s = (s * 48271) % 2147483647) / 1073741823.5 - 1;
}

/** Writes the same random group into both; padding lanes of the wasm side get garbage. */
function fillGroup(k: TensorContractor, r: TensorContractor, P: number, mx: number, my: number,
  mz: number, derivatives: boolean, seed: number): void {
  const rnd = filler(seed);
  const rows = (a: Float64Array, b: Float64Array, m: number) => {
    for (let i = 0; i < m; i++) {
      for (let p = 0; p < P; p++) { const v = rnd(); a[i * k.stride + p] = v; b[i * r.stride + p] = v; }
      for (let p = P; p < k.stride; p++) a[i * k.stride + p] = p % 2 ? NaN : 1e300;
    }
  };
  rows(k.wx, r.wx, mx); rows(k.wy, r.wy, my); rows(k.wz, r.wz, mz);
  if (derivatives) { rows(k.dx, r.dx, mx); rows(k.dy, r.dy, my); rows(k.dz, r.dz, mz); }
  const n = mx * my * mz * 3;
  for (let i = 0; i < n; i++) { const v = rnd() * 10; k.block[i] = v; r.block[i] = v; }
}

/** max |wasm − reference| over the valid lanes, relative to max(1, max |reference|). */
function relError(k: TensorContractor, r: TensorContractor, P: number, rowCount: number): number {
  let err = 0, scale = 1;
  for (let c = 0; c < rowCount; c++) {
    for (let p = 0; p < P; p++) {
      const a = k.out[c * k.stride + p], b = r.out[c * r.stride + p];
      err = Math.max(err, Math.abs(a - b));
      scale = Math.max(scale, Math.abs(b));
      if (!Number.isFinite(a)) return Infinity;
    }
  }
  return err / scale;
}

const size = fc.oneof(fc.constantFrom(1, 2, 4), fc.integer({ min: 1, max: 16 }));
const points = fc.oneof(fc.constantFrom(1, 2, 3, 4, 5, 7, 255, 299), fc.integer({ min: 1, max: 300 }));

describe('TensorKernels (wasm SIMD) vs the plain-JS reference', () => {
  const kernels = TensorKernels.create();

  it('is available on Node 20+', () => {
    expect(kernels).not.toBeNull();
    expect(createTensorContractor()).toBeInstanceOf(TensorKernels);
  });

  it('agrees on random groups (one instance reused: capacities grow between cases)', () => {
    const k = kernels!;
    fc.assert(fc.property(points, size, size, size, fc.boolean(), fc.nat(),
      (P, mx, my, mz, derivatives, seed) => {
        const r = new ReferenceTensorKernels();
        k.reserve(P, mx, my, mz, derivatives); r.reserve(P, mx, my, mz, derivatives);
        fillGroup(k, r, P, mx, my, mz, derivatives, seed);
        k.contract(P, mx, my, mz); r.contract(P, mx, my, mz);
        expect(relError(k, r, P, 3)).toBeLessThanOrEqual(1e-12);
        if (derivatives) {
          k.contractWithDerivatives(P, mx, my, mz); r.contractWithDerivatives(P, mx, my, mz);
          expect(relError(k, r, P, 12)).toBeLessThanOrEqual(1e-12);
        }
      }), { numRuns: 300 });
  });

  it('agrees on a fresh instance per case, including groups over one wasm chunk', () => {
    fc.assert(fc.property(fc.integer({ min: 4000, max: 9000 }), size, size, fc.nat(),
      (P, mx, mz, seed) => {
        const k = TensorKernels.create()!, r = new ReferenceTensorKernels();
        const my = 3;
        k.reserve(P, mx, my, mz, true); r.reserve(P, mx, my, mz, true);
        fillGroup(k, r, P, mx, my, mz, true, seed);
        k.contractWithDerivatives(P, mx, my, mz); r.contractWithDerivatives(P, mx, my, mz);
        expect(relError(k, r, P, 12)).toBeLessThanOrEqual(1e-12);
        k.contract(P, mx, my, mz); r.contract(P, mx, my, mz);
        expect(relError(k, r, P, 3)).toBeLessThanOrEqual(1e-12);
      }), { numRuns: 8 });
  });

  it('computes a tiny 2×1×2 case by hand (wasm and reference)', () => {
    // d[a][0][c]: (1,2,3) (4,5,6) / (7,8,9) (10,11,12); one point.
    // e = Σ_c wz·d = (2.5,3.5,4.5), (8.5,9.5,10.5); f = 2e; D = .25 f0 + .75 f1 = (14,16,18)
    // ∂s: −f0 + f1 = (12,12,12); ∂t: Σ wx·(1·e) = (7,8,9); ∂u: e' = (3,3,3) both, h = 6 → (6,6,6)
    const expected = [14, 16, 18, 12, 12, 12, 7, 8, 9, 6, 6, 6];
    for (const k of [kernels!, new ReferenceTensorKernels(), TensorKernels.create()!] as TensorContractor[]) {
      k.reserve(1, 2, 1, 2, true);
      const S = k.stride;
      k.wx[0] = 0.25; k.wx[S] = 0.75; k.wy[0] = 2; k.wz[0] = 0.5; k.wz[S] = 0.5;
      k.dx[0] = -1; k.dx[S] = 1; k.dy[0] = 1; k.dz[0] = -1; k.dz[S] = 1;
      k.block.set([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
      k.contractWithDerivatives(1, 2, 1, 2);
      expect(Array.from({ length: 12 }, (_, c) => k.out[c * S])).toEqual(expected);
      k.out.fill(0);
      k.contract(1, 2, 1, 2);
      expect([k.out[0], k.out[S], k.out[2 * S]]).toEqual([14, 16, 18]);
    }
  });

  it('the reference functions match the hand case too', () => {
    const S = 4, out = new Float64Array(12 * S);
    const row = (...v: number[]) => { const a = new Float64Array(v.length * S); v.forEach((x, i) => { a[i * S] = x; }); return a; };
    const block = Float64Array.from([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
    contractReference(1, 2, 1, 2, S, row(0.25, 0.75), row(2), row(0.5, 0.5), block, out);
    expect([out[0], out[S], out[2 * S]]).toEqual([14, 16, 18]);
    contractWithDerivativesReference(1, 2, 1, 2, S, row(0.25, 0.75), row(2), row(0.5, 0.5),
      row(-1, 1), row(1), row(-1, 1), block, out);
    expect(Array.from({ length: 12 }, (_, c) => out[c * S])).toEqual([14, 16, 18, 12, 12, 12, 7, 8, 9, 6, 6, 6]);
  });

  it('reserve keeps views when the group fits, replaces them when it grows', () => {
    const k = TensorKernels.create()!;
    k.reserve(10, 4, 4, 4, false);
    expect(k.stride).toBe(strideFor(10));
    expect(k.stride % 4).toBe(0);
    expect(k.dx.length).toBe(0);
    const wx = k.wx, out = k.out;
    expect(k.reserve(9, 3, 4, 2, false)).toBe(k);
    expect(k.wx).toBe(wx); expect(k.out).toBe(out);
    k.reserve(100_000, 4, 4, 4, true); // grows the memory: old buffer detached
    expect(k.wx === wx).toBe(false);
    expect(wx.length).toBe(0); // the old view's buffer was detached by memory.grow
    expect(k.wx.length).toBeGreaterThanOrEqual(4 * k.stride);
    expect(k.dz.length).toBeGreaterThanOrEqual(4 * k.stride);
    expect(k.out.length).toBe(12 * k.stride);
    expect(k.block.length).toBe(4 * 4 * 4 * 3);
    expect(() => k.contract(k.stride + 1, 4, 4, 4)).toThrow(RangeError);
    expect(() => k.contract(4, 5, 4, 4)).toThrow(RangeError);
    k.contract(0, 4, 4, 4); // no-op
  });

  it('strideFor: multiples of 8 (the f32 kernel takes 8 points per iteration), never a multiple of 128', () => {
    for (let P = 0; P < 2000; P++) {
      const s = strideFor(P);
      expect(s % 8).toBe(0);
      expect(s).toBeGreaterThanOrEqual(Math.max(P, 8));
      expect(s % 128).not.toBe(0);
    }
  });
});

describe('generated binary', () => {
  it('is up to date with tensorKernels.wat (rebuilt in memory with wabt)', async () => {
    const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
    const build = (await import(script)) as {
      compileTensorKernels(): Promise<Uint8Array<ArrayBuffer>>;
      binaryModuleSource(bytes: Uint8Array): string;
      BINARY_TS_PATH: string;
    };
    const bytes = await build.compileTensorKernels();
    const committed = Uint8Array.from(atob(TENSOR_KERNELS_WASM), (ch) => ch.charCodeAt(0));
    expect(Buffer.from(committed).equals(Buffer.from(bytes)),
      'src/core/wasm/tensorKernelsBinary.ts is stale: run `npm run build:wasm`').toBe(true);
    expect(await readFile(build.BINARY_TS_PATH, 'utf8')).toBe(build.binaryModuleSource(bytes));
    expect(WebAssembly.validate(bytes)).toBe(true);
  });
});

describe('cubic weights in the kernel', () => {
  it('match AxisBasis for Bernstein-4, B-spline and Catmull-Rom, inside and outside [0,1], with derivatives', async () => {
    const { AxisBasis } = await import('../../../src/core/basis.js');
    const wasm = TensorKernels.create()!;
    expect(wasm).not.toBeNull();
    fc.assert(fc.property(fc.constantFrom(0, 1, 2), fc.integer({ min: 2, max: 20 }), fc.integer({ min: 1, max: 37 }), fc.integer(), (kind, n0, P, seed) => {
      const n = kind === 0 ? 4 : n0;
      const basis = new AxisBasis((['bernstein', 'bspline', 'catmull-rom'] as const)[kind], n);
      const K = wasm.reserve(P, 4, 4, 4, true).reservePoints(P, P);
      let x = seed >>> 0;
      const coords: number[] = [];
      for (let p = 0; p < P; p++) {
        x = (x * 1103515245 + 12345) >>> 0;
        coords.push((x / 2 ** 32) * 1.6 - 0.3);
      }
      for (let axis = 0; axis < 3; axis++) {
        coords.forEach((c, p) => { K.pointCoords[axis * K.pointStride + p] = c; });
        K.cubicWeightsFrom(axis, kind as 0 | 1 | 2, 0, P, n - 1, true);
        const w = [K.wx, K.wy, K.wz][axis], d = [K.dx, K.dy, K.dz][axis];
        const idx = new Int32Array(basis.m), rw = new Float64Array(basis.m), rd = new Float64Array(basis.m);
        coords.forEach((c, p) => {
          basis.eval(c, idx, rw, rd);
          for (let a = 0; a < 4; a++) {
            expect(w[a * K.stride + p]).toBeCloseTo(rw[a], 12);
            expect(d[a * K.stride + p]).toBeCloseTo(rd[a], 10);
          }
        });
      }
    }), { numRuns: 60 });
  });
});

describe('point rows in the kernel (cubicWeightsFrom, finish, finishRows, gather) vs the plain-JS twin', () => {
  /** Loads the same point rows into both: coordinates in [-0.3, 1.3), rest, a permutation as index. */
  function loadRows(k: TensorContractor, rows: number, targets: number, seed: number): Int32Array {
    const rnd = filler(seed);
    k.reservePoints(rows, targets);
    const perm = Int32Array.from({ length: targets }, (_, i) => i);
    for (let i = targets - 1; i > 0; i--) { const j = Math.floor(((rnd() + 1) / 2) * (i + 1)) % (i + 1); [perm[i], perm[j]] = [perm[j], perm[i]]; }
    const S = k.pointStride;
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < 3; c++) { k.pointCoords[c * S + r] = 0.5 + 0.8 * rnd(); k.pointRest[c * S + r] = 10 * rnd(); }
      k.pointIndex[r] = perm[r];
    }
    return perm;
  }

  it('agree on random rows, chunks at odd offsets, every cubic kind, with and without derivatives', () => {
    const wasm = TensorKernels.create()!;
    fc.assert(fc.property(fc.integer({ min: 1, max: 600 }), fc.integer({ min: 0, max: 40 }), fc.nat(), fc.constantFrom(0, 1, 2),
      fc.integer({ min: 2, max: 12 }), fc.boolean(), (rows, extra, seed, kind, n0, derivatives) => {
        const n = kind === 0 ? 4 : n0, targets = rows + extra;
        const twin = new ReferenceTensorKernels();
        for (const k of [wasm, twin] as TensorContractor[]) { k.reserve(256, 4, 4, 4, true); loadRows(k, rows, targets, seed); }
        const from = (seed % rows), P = Math.min(rows - from, 1 + (seed % 256));
        for (let axis = 0; axis < 3; axis++) {
          wasm.cubicWeightsFrom(axis, kind as 0 | 1 | 2, from, P, n - 1, derivatives);
          twin.cubicWeightsFrom(axis, kind as 0 | 1 | 2, from, P, n - 1, derivatives);
          const rowsOf = (k: TensorContractor) => [[k.wx, k.wy, k.wz][axis], ...(derivatives ? [[k.dx, k.dy, k.dz][axis]] : [])];
          const a = rowsOf(wasm), b = rowsOf(twin);
          for (let m = 0; m < a.length; m++) for (let e = 0; e < 4; e++) for (let p = 0; p < P; p++) {
            expect(Math.abs(a[m][e * wasm.stride + p] - b[m][e * twin.stride + p])).toBeLessThanOrEqual(1e-12 * Math.max(1, n));
          }
        }
        // the same out rows in both, then finish / finishRows + gather
        const rnd = filler(seed + 1);
        for (let c = 0; c < 3; c++) for (let p = 0; p < P; p++) { const v = rnd(); wasm.out[c * wasm.stride + p] = v; twin.out[c * twin.stride + p] = v; }
        wasm.positions32.fill(-7); twin.positions32.fill(-7);
        wasm.finish(from, P); twin.finish(from, P);
        expect(Array.from(wasm.positions32.subarray(0, 3 * targets))).toEqual(Array.from(twin.positions32.subarray(0, 3 * targets)));
        for (let e = 0; e < P; e++) {
          const r = from + e, i = twin.pointIndex[r];
          for (let c = 0; c < 3; c++) {
            expect(twin.positions32[3 * i + c]).toBe(Math.fround(twin.pointRest[c * twin.pointStride + r] + twin.out[c * twin.stride + e]));
          }
        }
        for (const k of [wasm, twin] as TensorContractor[]) {
          k.rows32.fill(0);
          k.finishRows(from, P);
          for (let i = 0; i < targets; i++) k.pointMap[i] = (i * 7919) % (targets + 1);
          k.gather(targets);
        }
        expect(Array.from(wasm.rows32.subarray(0, 3 * (targets + 1)))).toEqual(Array.from(twin.rows32.subarray(0, 3 * (targets + 1))));
        expect(Array.from(wasm.positions32.subarray(0, 3 * targets))).toEqual(Array.from(twin.positions32.subarray(0, 3 * targets)));
        for (let i = 0; i < targets; i++) for (let c = 0; c < 3; c++) {
          expect(twin.positions32[3 * i + c]).toBe(twin.rows32[3 * twin.pointMap[i] + c]);
        }
      }), { numRuns: 80 });
  });

  it('point rows survive a reserve that grows the group area; bad indices and ranges throw instead of writing', () => {
    const k = TensorKernels.create()!;
    k.reserve(8, 2, 2, 2, false);
    loadRows(k, 50, 60, 3);
    const coords = Array.from(k.pointCoords.subarray(0, 3 * k.pointStride));
    const rest = Array.from(k.pointRest.subarray(0, 3 * k.pointStride));
    const index = Array.from(k.pointIndex.subarray(0, 50));
    k.positions32.fill(1.5);
    const p32 = Array.from(k.positions32);
    k.reserve(50_000, 10, 10, 10, true); // grows: the point area moves behind the larger group area
    expect(Array.from(k.pointCoords.subarray(0, 3 * k.pointStride))).toEqual(coords);
    expect(Array.from(k.pointRest.subarray(0, 3 * k.pointStride))).toEqual(rest);
    expect(Array.from(k.pointIndex.subarray(0, 50))).toEqual(index);
    expect(Array.from(k.positions32)).toEqual(p32);
    expect(() => k.finish(k.pointStride - 5, 10)).toThrow(RangeError);
    expect(() => k.finish32(k.pointStride - 5, 10)).toThrow(RangeError);
    expect(() => k.cubicWeightsFrom(0, 1, 0, k.pointStride, 9, false)).toThrow(RangeError);
    for (const K of [TensorKernels.create()!.reserve(8, 4, 4, 4, false), new ReferenceTensorKernels().reserve(8, 4, 4, 4, false)] as TensorContractor[]) {
      K.reservePoints(4, 4);
      K.pointIndex.set([0, 1, 2, 4]); // 4 is out of range
      expect(() => K.finish(0, 4)).toThrow();
      K.pointMap.set([0, 1, 2, 9]);
      expect(() => K.gather(4)).toThrow();
    }
  });
});

describe('float32 kernels (contract32, weightsTo32, cubic/Bernstein weights, finish32, finishRows32) vs the plain-JS twin', () => {
  /** Random f32 weights and block into both; padding lanes of the wasm side get garbage. */
  function fill32(k: TensorContractor, r: TensorContractor, P: number, mx: number, my: number, mz: number, seed: number): void {
    const rnd = filler(seed);
    const rows = (a: Float32Array, b: Float32Array, m: number) => {
      for (let i = 0; i < m; i++) {
        for (let p = 0; p < P; p++) { const v = rnd(); a[i * k.stride + p] = v; b[i * r.stride + p] = v; }
        for (let p = P; p < k.stride; p++) a[i * k.stride + p] = p % 2 ? NaN : 1e30;
      }
    };
    rows(k.wx32, r.wx32, mx); rows(k.wy32, r.wy32, my); rows(k.wz32, r.wz32, mz);
    for (let i = 0; i < mx * my * mz * 3; i++) { const v = rnd() * 10; k.block32[i] = v; r.block32[i] = v; }
  }

  it('contract32 agrees with the twin bit for bit (float32 rounding after every operation), and with f64 to float32 accuracy', () => {
    const k = TensorKernels.create()!;
    fc.assert(fc.property(points, size, size, size, fc.nat(), (P, mx, my, mz, seed) => {
      const r = new ReferenceTensorKernels();
      k.reserve(P, mx, my, mz, false); r.reserve(P, mx, my, mz, false);
      fill32(k, r, P, mx, my, mz, seed);
      k.out32.fill(-1); r.out32.fill(-1);
      k.contract32(P, mx, my, mz); r.contract32(P, mx, my, mz);
      for (let c = 0; c < 3; c++) {
        expect(Array.from(k.out32.subarray(c * k.stride, c * k.stride + P))).toEqual(Array.from(r.out32.subarray(c * r.stride, c * r.stride + P)));
      }
      // the same sums in f64 (the f32 inputs are exact in f64)
      const S = r.stride, out = new Float64Array(3 * S);
      contractReference(P, mx, my, mz, S, Float64Array.from(r.wx32), Float64Array.from(r.wy32), Float64Array.from(r.wz32), Float64Array.from(r.block32), out);
      let bound = 0;
      for (let i = 0; i < mx * my * mz * 3; i++) bound = Math.max(bound, Math.abs(r.block32[i]));
      for (let c = 0; c < 3; c++) for (let p = 0; p < P; p++) {
        let wsum = 0; // Σ |wx·wy·wz|: the scale of the rounding errors
        for (let a = 0; a < mx; a++) for (let b = 0; b < my; b++) for (let cc = 0; cc < mz; cc++) {
          wsum += Math.abs(r.wx32[a * S + p] * r.wy32[b * S + p] * r.wz32[cc * S + p]);
        }
        expect(Math.abs(r.out32[c * S + p] - out[c * S + p])).toBeLessThanOrEqual(2 * (mx + my + mz + 3) * 2 ** -24 * wsum * bound);
      }
    }), { numRuns: 200 });
  });

  it('contractWithDerivatives32 agrees with the twin bit for bit, and with the f64 kernel to float32 accuracy, over more than one chunk too', () => {
    const k = TensorKernels.create()!;
    fc.assert(fc.property(fc.oneof(points, fc.integer({ min: 4000, max: 9000 })), size, size, size, fc.nat(), (P, mx, my, mz, seed) => {
      const r = new ReferenceTensorKernels();
      k.reserve(P, mx, my, mz, true); r.reserve(P, mx, my, mz, true);
      fill32(k, r, P, mx, my, mz, seed);
      const rnd = filler(seed + 7);
      for (const [a, b, m] of [[k.dx32, r.dx32, mx], [k.dy32, r.dy32, my], [k.dz32, r.dz32, mz]] as [Float32Array, Float32Array, number][]) {
        for (let i = 0; i < m; i++) for (let p = 0; p < P; p++) { const v = 3 * rnd(); a[i * k.stride + p] = v; b[i * r.stride + p] = v; }
      }
      k.contractWithDerivatives32(P, mx, my, mz); r.contractWithDerivatives32(P, mx, my, mz);
      let differ = 0;
      for (let c = 0; c < 12; c++) for (let p = 0; p < P; p++) if (!Object.is(k.out32[c * k.stride + p], r.out32[c * r.stride + p])) differ++;
      expect(differ).toBe(0);
      // the f64 kernel on the same (exactly representable) inputs
      const S = r.stride;
      for (const [src, dst] of [[r.wx32, r.wx], [r.wy32, r.wy], [r.wz32, r.wz], [r.dx32, r.dx], [r.dy32, r.dy], [r.dz32, r.dz], [r.block32, r.block]] as [Float32Array, Float64Array][]) dst.set(src);
      r.contractWithDerivatives(P, mx, my, mz);
      let scale = 1, err = 0;
      for (let c = 0; c < 12; c++) for (let p = 0; p < P; p++) { scale = Math.max(scale, Math.abs(r.out[c * S + p])); err = Math.max(err, Math.abs(r.out[c * S + p] - r.out32[c * S + p])); }
      expect(err / scale).toBeLessThan(1e-4);
    }), { numRuns: 60 });
  });

  it('contract32 over more than one wasm chunk, and the twin function on its own (hand case)', () => {
    const k = TensorKernels.create()!, r = new ReferenceTensorKernels();
    const P = 9001;
    k.reserve(P, 3, 2, 4, false); r.reserve(P, 3, 2, 4, false);
    fill32(k, r, P, 3, 2, 4, 11);
    k.contract32(P, 3, 2, 4); r.contract32(P, 3, 2, 4);
    expect(Array.from(k.out32.subarray(0, 3 * k.stride)).filter((_, i) => i % k.stride < P))
      .toEqual(Array.from(r.out32.subarray(0, 3 * r.stride)).filter((_, i) => i % r.stride < P));
    const S = 8, out = new Float32Array(3 * S);
    const row = (...v: number[]) => { const a = new Float32Array(v.length * S); v.forEach((x, i) => { a[i * S] = x; }); return a; };
    contract32Reference(1, 2, 1, 2, S, row(0.25, 0.75), row(2), row(0.5, 0.5), Float32Array.from([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]), out);
    expect([out[0], out[S], out[2 * S]]).toEqual([14, 16, 18]);
    for (const K of [TensorKernels.create()!, new ReferenceTensorKernels()] as TensorContractor[]) {
      K.reserve(1, 2, 1, 2, false);
      const s = K.stride;
      K.wx32[0] = 0.25; K.wx32[s] = 0.75; K.wy32[0] = 2; K.wz32[0] = 0.5; K.wz32[s] = 0.5;
      K.block32.set([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
      K.contract32(1, 2, 1, 2);
      expect([K.out32[0], K.out32[s], K.out32[2 * s]]).toEqual([14, 16, 18]);
    }
  });

  it('float32 weights: weightsTo32 rounds exactly; cubic and Bernstein weights equal AxisBasis rounded to float32 (Bernstein bit for bit)', () => {
    const wasm = TensorKernels.create()!;
    fc.assert(fc.property(fc.constantFrom(-1, 0, 1, 2), fc.integer({ min: 2, max: 16 }), fc.integer({ min: 1, max: 300 }), fc.nat(), (kind, n0, P, seed) => {
      const n = kind === 0 ? 4 : n0, kindName = (['bernstein', 'bernstein', 'bspline', 'catmull-rom'] as const)[kind + 1];
      const basis = new AxisBasis(kindName, n);
      const rows = kind === -1 ? n : 4;
      const twin = new ReferenceTensorKernels();
      const from = seed % 50;
      const rnd = filler(seed);
      for (const k of [wasm, twin] as TensorContractor[]) {
        k.reserve(P, 16, 16, 16, false);
        k.reservePoints(from + P, from + P);
      }
      for (let r = 0; r < from + P; r++) for (let c = 0; c < 3; c++) {
        const v = 0.5 + 0.8 * rnd(); // some outside [0, 1]
        wasm.pointCoords[c * wasm.pointStride + r] = v; twin.pointCoords[c * twin.pointStride + r] = v;
      }
      for (let axis = 0; axis < 3; axis++) {
        for (const k of [wasm, twin] as TensorContractor[]) {
          if (kind === -1) k.bernsteinWeightsFrom32(axis, from, P, n);
          else k.cubicWeightsFrom32(axis, kind as 0 | 1 | 2, from, P, n - 1);
        }
        const a = [wasm.wx32, wasm.wy32, wasm.wz32][axis], b = [twin.wx32, twin.wy32, twin.wz32][axis];
        const w = new Float64Array(basis.m * 8);
        let bad = 0; // counted, not expected one by one (fast)
        for (let p = 0; p < P; p++) {
          basis.evalStrided(twin.pointCoords[axis * twin.pointStride + from + p], w, null, 0, 8);
          for (let e = 0; e < rows; e++) {
            // Bernstein rows flush weights under 2^-36 to 0 (no denormal products in contract32)
            const want = kind === -1 && !(w[e * 8] >= 2 ** -36) ? 0 : Math.fround(w[e * 8]), x = a[e * wasm.stride + p];
            if (b[e * twin.stride + p] !== want) bad++;
            // the wasm cubic forms multiply by 1/6 where AxisBasis divides: within an f64 ulp, so
            // at most one float32 ulp apart after rounding; Bernstein is the same f64 arithmetic
            if (kind === -1 ? x !== want : !(Math.abs(x - want) <= 2 ** -23 * Math.max(Math.abs(want), 2 ** -126))) bad++;
          }
        }
        expect(bad).toBe(0);
        // weightsTo32 from f64 rows written by hand
        for (const k of [wasm, twin] as TensorContractor[]) {
          const f64 = [k.wx, k.wy, k.wz][axis];
          for (let e = 0; e < rows; e++) for (let p = 0; p < P; p++) f64[e * k.stride + p] = Math.PI * (e + 1) + p * 1e-3 * rnd();
          k.weightsTo32(axis, rows, P);
          const f32 = [k.wx32, k.wy32, k.wz32][axis];
          let wrong = 0;
          for (let e = 0; e < rows; e++) for (let p = 0; p < P; p++) if (f32[e * k.stride + p] !== Math.fround(f64[e * k.stride + p])) wrong++;
          expect(wrong).toBe(0);
        }
      }
    }), { numRuns: 60 });
  });

  it('finish32 and finishRows32 agree with the twin and add the rest position in f64 before rounding', () => {
    const wasm = TensorKernels.create()!;
    fc.assert(fc.property(fc.integer({ min: 1, max: 600 }), fc.integer({ min: 0, max: 40 }), fc.nat(), (rows, extra, seed) => {
      const targets = rows + extra, rnd = filler(seed);
      const twin = new ReferenceTensorKernels();
      const perm = Int32Array.from({ length: targets }, (_, i) => i);
      for (let i = targets - 1; i > 0; i--) { const j = Math.floor(((rnd() + 1) / 2) * (i + 1)) % (i + 1); [perm[i], perm[j]] = [perm[j], perm[i]]; }
      for (const k of [wasm, twin] as TensorContractor[]) { k.reserve(256, 4, 4, 4, false); k.reservePoints(rows, targets); }
      for (let r = 0; r < rows; r++) {
        for (let c = 0; c < 3; c++) { const v = 1e3 * rnd(); wasm.pointRest[c * wasm.pointStride + r] = v; twin.pointRest[c * twin.pointStride + r] = v; }
        wasm.pointIndex[r] = perm[r]; twin.pointIndex[r] = perm[r];
      }
      const from = seed % rows, P = Math.min(rows - from, 1 + (seed % 256));
      for (let c = 0; c < 3; c++) for (let p = 0; p < P; p++) { const v = rnd() * 1e-3; wasm.out32[c * wasm.stride + p] = v; twin.out32[c * twin.stride + p] = v; }
      for (const k of [wasm, twin] as TensorContractor[]) { k.positions32.fill(-7); k.finish32(from, P); k.rows32.fill(0); k.finishRows32(from, P); }
      expect(Array.from(wasm.positions32.subarray(0, 3 * targets))).toEqual(Array.from(twin.positions32.subarray(0, 3 * targets)));
      expect(Array.from(wasm.rows32.subarray(0, 3 * (targets + 1)))).toEqual(Array.from(twin.rows32.subarray(0, 3 * (targets + 1))));
      for (let e = 0; e < P; e++) {
        const r = from + e, i = twin.pointIndex[r];
        for (let c = 0; c < 3; c++) {
          const want = Math.fround(twin.pointRest[c * twin.pointStride + r] + twin.out32[c * twin.stride + e]);
          expect(twin.positions32[3 * i + c]).toBe(want);
          expect(twin.rows32[3 * r + c]).toBe(want);
        }
      }
    }), { numRuns: 60 });
  });

  it('bad ranges throw instead of writing', () => {
    for (const K of [TensorKernels.create()!, new ReferenceTensorKernels()] as TensorContractor[]) {
      K.reserve(8, 4, 4, 4, false);
      K.reservePoints(4, 4);
      K.pointIndex.set([0, 1, 2, 4]); // 4 is out of range
      expect(() => K.finish32(0, 4)).toThrow();
      expect(() => K.finishRows32(K.pointStride, 4)).toThrow(RangeError);
      expect(() => K.bernsteinWeightsFrom32(0, K.pointStride, 4, 4)).toThrow(RangeError);
      expect(() => K.cubicWeightsFrom32(0, 1, K.pointStride - 2, 4, 3)).toThrow(RangeError);
    }
    const k = TensorKernels.create()!.reserve(8, 4, 4, 4, false);
    k.reservePoints(4, 4);
    expect(() => k.contract32(k.stride + 1, 4, 4, 4)).toThrow(RangeError);
    expect(() => k.weightsTo32(0, 5, 4)).toThrow(RangeError);
    expect(() => k.bernsteinWeightsFrom32(0, 0, 4, 5)).toThrow(RangeError);
  });
});

describe('dispose', () => {
  it('empties every view and makes further use throw, for the wasm kernels and the twin', () => {
    for (const k of [TensorKernels.create()!, new ReferenceTensorKernels()] as TensorContractor[]) {
      k.reserve(100, 4, 4, 4, true).reservePoints(100, 100);
      expect(k.wx.length).toBeGreaterThan(0);
      k.dispose();
      for (const view of [k.wx, k.dz, k.block, k.out, k.wx32, k.out32, k.pointCoords, k.pointIndex, k.positions32, k.rows32, k.pointMap]) {
        expect(view.length).toBe(0);
      }
      expect(() => k.reserve(10, 4, 4, 4, false)).toThrow(RangeError);
      expect(() => k.reservePoints(10, 10)).toThrow(RangeError);
      expect(() => k.dispose()).not.toThrow();
    }
  });
});
