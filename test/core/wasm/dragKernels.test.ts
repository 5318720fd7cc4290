import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DragKernels } from '../../../src/core/wasm/DragKernels.js';
import type { DragKernel } from '../../../src/core/wasm/dragLayout.js';
import { DRAG_KERNELS_WASM } from '../../../src/core/wasm/dragKernelsBinary.js';
import {
  ReferenceDragKernels, dragPositionsReference, dragWithNormalsReference,
} from '../../../src/core/wasm/dragReference.js';
import { createDragKernel } from '../../../src/core/wasm/kernels.js';
import { dragStrideFor, filler, fillState, id, nodes, points, relError, soa, type M9 } from './dragFixtures.js';


describe('DragKernels (wasm SIMD) vs the plain-JS twin', () => {
  const kernels = DragKernels.create();

  it('is available on Node 20+', () => {
    expect(kernels).not.toBeNull();
    expect(createDragKernel()).toBeInstanceOf(DragKernels);
  });

  it('agrees on random states and drag sequences (one instance reused: it grows between cases)', () => {
    const k = kernels!;
    fc.assert(fc.property(points, nodes, nodes, nodes, fc.nat(), (N, nx, ny, nz, seed) => {
      const r = new ReferenceDragKernels();
      k.reserve(N, nx, ny, nz, true); r.reserve(N, nx, ny, nz, true);
      const rnd = filler(seed);
      fillState(k, r, N, nx, ny, nz, rnd);
      const node = (n: number) => Math.min(n - 1, Math.floor(0.5 * (rnd() + 1) * n));
      const M = Array.from({ length: 9 }, (_, e) => (e % 4 === 0 ? 1 : 0) + 0.3 * rnd()) as M9;
      // a step of three moved nodes: positions only, then J, then J + outputs
      const steps: [number, number, number, number, number, number, number][] = [];
      for (let s = 0; s < 3; s++) steps.push([node(nx), node(ny), node(nz), 0.1 * rnd(), 0.1 * rnd(), 0.1 * rnd(), s]);
      for (const [i, j, kk, ex, ey, ez, s] of steps) {
        for (const t of [k, r]) {
          if (s === 0) t.dragPositions(N, i, j, kk, ex, ey, ez);
          else t.dragWithNormals(N, i, j, kk, ex, ey, ez, ...M, s === 2 ? 1 : 0);
        }
      }
      const S = k.stride, T = r.stride;
      expect(relError(3 * N, k.positions, id, r.positions, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(9 * N, k.J, soa(N, S), r.J, soa(N, T))).toBeLessThanOrEqual(1e-6);
      expect(relError(N, k.detJ, id, r.detJ, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(3 * N, k.normals, id, r.normals, id, true)).toBeLessThanOrEqual(1e-5);
    }), { numRuns: 200 });
  });

  it('agrees at larger N on a fresh instance per case', () => {
    fc.assert(fc.property(fc.integer({ min: 4000, max: 20000 }), fc.nat(), (N, seed) => {
      const k = DragKernels.create()!, r = new ReferenceDragKernels();
      k.reserve(N, 4, 4, 4, true); r.reserve(N, 4, 4, 4, true);
      const rnd = filler(seed);
      fillState(k, r, N, 4, 4, 4, rnd);
      const M: M9 = [0.5, 0.1, 0, -0.1, 0.5, 0.05, 0, 0.02, 0.5];
      for (const t of [k, r]) {
        t.dragPositions(N, 3, 0, 2, 0.2, -0.1, 0.05);
        t.dragWithNormals(N, 1, 2, 3, -0.05, 0.1, 0.02, ...M, 1);
      }
      expect(relError(3 * N, k.positions, id, r.positions, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(9 * N, k.J, soa(N, k.stride), r.J, soa(N, r.stride))).toBeLessThanOrEqual(1e-6);
      expect(relError(N, k.detJ, id, r.detJ, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(3 * N, k.normals, id, r.normals, id, true)).toBeLessThanOrEqual(1e-5);
    }), { numRuns: 5 });
  });

  it('writes nothing outside its outputs, nor past the last group of 4 points', () => {
    for (const N of [1, 3, 4, 5, 250, 256, 257]) {
      const k = DragKernels.create()!;
      k.reserve(N, 3, 2, 4, true);
      const rnd = filler(N);
      fillState(k, new ReferenceDragKernels().reserve(N, 3, 2, 4, true), N, 3, 2, 4, rnd);
      const memory = new Uint8Array(k.wx.buffer);
      // garbage everywhere past the point groups the kernels may touch
      const n4 = (N + 3) & ~3, S = k.stride;
      for (let p = n4; p < S; p++) {
        for (let c = 0; c < 3; c++) { k.positions[3 * p + c] = 1.5; k.normals[3 * p + c] = 2.5; }
        for (let r = 0; r < 9; r++) k.J[r * S + p] = 3.5;
        k.detJ[p] = 4.5;
      }
      const before = memory.slice();
      k.dragPositions(N, 2, 1, 3, 0.1, 0.2, 0.3);
      k.dragWithNormals(N, 1, 0, 2, 0.1, 0.2, 0.3, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0);
      k.dragWithNormals(N, 0, 1, 1, 0.1, 0.2, 0.3, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1);
      // bytes the kernels may write: positions, J, normals, detJ of lanes 0..n4-1
      const writable = new Uint8Array(memory.length);
      const mark = (v: Float32Array, from: number, to: number) =>
        writable.fill(1, v.byteOffset + 4 * from, v.byteOffset + 4 * to);
      mark(k.positions, 0, 3 * n4); mark(k.normals, 0, 3 * n4); mark(k.detJ, 0, n4);
      for (let r = 0; r < 9; r++) mark(k.J, r * S, r * S + n4);
      let changedOutside = 0;
      for (let b = 0; b < memory.length; b++) if (!writable[b] && memory[b] !== before[b]) changedOutside++;
      expect(changedOutside, `N=${N}`).toBe(0);
    }
  });

  it('computes a tiny case by hand (wasm and twin)', () => {
    // one point: w = 0.5·2·0.25 = 0.25; gs = 4·2·0.25 = 2, gt = 0.5·1·0.25 = 0.125, gu = 0
    // M = [1 0 .5; 0 8 0; 0 0 1] → h = (2·1 + .125·0, 2·0 + .125·8, 2·.5 + 0) = (2, 1, 1)
    // Δ = (.5, 0, 0) from J = I: a = (2,0,0), b = (.5,1,0), c = (.5,0,1); b×c = (1,-.5,-.5), det 2
    // rest normal (1,0,0) → n' = b×c → (1,-.5,-.5)/√1.5; point 1 has rest normal 0 → normal 0
    const M: M9 = [1, 0, 0.5, 0, 8, 0, 0, 0, 1];
    const inv = 1 / Math.sqrt(1.5);
    for (const k of [kernels!, new ReferenceDragKernels(), DragKernels.create()!] as DragKernel[]) {
      k.reserve(2, 1, 1, 1, true);
      const S = k.stride;
      for (let p = 0; p < 2; p++) {
        k.wx[p] = 0.5; k.wy[p] = 2; k.wz[p] = 0.25; k.dx[p] = 4; k.dy[p] = 1; k.dz[p] = 0;
        k.positions.set([1, 1, 1], 3 * p);
        for (let r = 0; r < 9; r++) k.J[r * S + p] = r % 4 === 0 ? 1 : 0;
      }
      k.restNormals.fill(0); k.restNormals[0] = 1;
      k.normals.fill(7); k.detJ.fill(7);
      k.dragWithNormals(2, 0, 0, 0, 0.5, 0, 0, ...M, 0); // no outputs: normals, detJ untouched
      expect([k.normals[0], k.detJ[0]]).toEqual([7, 7]);
      expect(Array.from(k.positions.subarray(0, 6))).toEqual([1.125, 1, 1, 1.125, 1, 1]);
      expect(Array.from({ length: 9 }, (_, r) => k.J[r * S + 1])).toEqual([2, 0, 0, 0.5, 1, 0, 0.5, 0, 1]);
      for (let r = 0; r < 9; r++) k.J[r * S] = k.J[r * S + 1] = r % 4 === 0 ? 1 : 0;
      k.positions.set([1, 1, 1, 1, 1, 1]);
      k.dragWithNormals(2, 0, 0, 0, 0.5, 0, 0, ...M, 1);
      expect(Array.from(k.positions.subarray(0, 6))).toEqual([1.125, 1, 1, 1.125, 1, 1]);
      expect(Array.from({ length: 9 }, (_, r) => k.J[r * S])).toEqual([2, 0, 0, 0.5, 1, 0, 0.5, 0, 1]);
      expect(Array.from(k.detJ.subarray(0, 2))).toEqual([2, 2]);
      const nrm = Array.from(k.normals.subarray(0, 6));
      [inv, -0.5 * inv, -0.5 * inv, 0, 0, 0].forEach((v, c) => expect(nrm[c]).toBeCloseTo(v, 6));
      expect(nrm.slice(3)).toEqual([0, 0, 0]);
      k.dragPositions(2, 0, 0, 0, -4, 4, 8); // w = 0.25
      expect(Array.from(k.positions.subarray(0, 6))).toEqual([0.125, 2, 3, 0.125, 2, 3]);
    }
  });

  it('the reference functions match the hand case too', () => {
    const S = 4, row = (v: number) => Float32Array.from([v, 0, 0, 0]);
    const pos = new Float32Array(3 * S).fill(1);
    const J = new Float32Array(9 * S);
    for (let r = 0; r < 9; r++) J[r * S] = r % 4 === 0 ? 1 : 0;
    const rn = new Float32Array(3 * S); rn[0] = 1;
    const nrm = new Float32Array(3 * S), det = new Float32Array(S);
    dragWithNormalsReference(1, S, 0, 0, 0, 0.5, 0, 0, [1, 0, 0.5, 0, 8, 0, 0, 0, 1], 1,
      row(0.5), row(2), row(0.25), row(4), row(1), row(0), pos, J, rn, nrm, det);
    expect(det[0]).toBe(2);
    expect(Array.from({ length: 9 }, (_, r) => J[r * S])).toEqual([2, 0, 0, 0.5, 1, 0, 0.5, 0, 1]);
    expect(nrm[1] / nrm[0]).toBeCloseTo(-0.5, 6);
    dragPositionsReference(1, S, 0, 0, 0, -4, 4, 8, row(0.5), row(2), row(0.25), pos);
    expect(Array.from(pos.subarray(0, 3))).toEqual([0.125, 2, 3]);
  });

  it('reserve keeps views when it fits, replaces them when it grows, keeps tables when only normals are added', () => {
    const k = DragKernels.create()!;
    k.reserve(10, 4, 3, 2, false);
    expect(k.stride).toBe(dragStrideFor(10));
    expect(k.dx.length).toBe(0); expect(k.J.length).toBe(0); expect(k.normals.length).toBe(0);
    expect(k.positions.length).toBe(3 * k.stride);
    expect(() => k.dragWithNormals(10, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1)).toThrow(RangeError);
    const wx = k.wx;
    expect(k.reserve(9, 3, 3, 2, false)).toBe(k);
    expect(k.wx).toBe(wx);
    k.wx[5] = 0.75; k.positions[7] = 1.25;
    k.reserve(10, 4, 3, 2, true); // only the normals part is added: grows, keeps the tables
    expect(k.wx === wx).toBe(false);
    expect(k.wx[5]).toBe(0.75); expect(k.positions[7]).toBe(1.25);
    expect(k.J.length).toBe(9 * k.stride); expect(k.restNormals.length).toBe(3 * k.stride);
    expect(k.normals.length).toBe(3 * k.stride); expect(k.detJ.length).toBe(k.stride);
    expect(k.dz.length).toBe(2 * k.stride);
    const wy = k.wy;
    k.reserve(100_000, 4, 4, 4, true);
    expect(wy.length).toBe(0); // the old view's buffer was detached by memory.grow
    expect(k.stride).toBe(dragStrideFor(100_000));
    expect(k.wy.length).toBe(4 * k.stride);
    expect(() => k.dragPositions(k.stride + 1, 0, 0, 0, 1, 1, 1)).toThrow(RangeError);
    expect(() => k.dragPositions(4, 4, 0, 0, 1, 1, 1)).toThrow(RangeError);
    expect(() => k.dragPositions(4, 0, -1, 0, 1, 1, 1)).toThrow(RangeError);
    expect(() => k.reserve(4, 0, 1, 1, false)).toThrow(RangeError);
    k.dragPositions(0, 0, 0, 0, 1, 1, 1); // no-op
    // the twin behaves the same way
    const r = new ReferenceDragKernels().reserve(10, 4, 3, 2, false);
    r.wx[5] = 0.75;
    r.reserve(10, 4, 3, 2, true);
    expect(r.wx[5]).toBe(0.75);
    expect(() => r.dragPositions(4, 4, 0, 0, 1, 1, 1)).toThrow(RangeError);
  });

  it('the point stride: multiples of 4, ≥ N, never a multiple of 256 (the same in the wasm kernels and the twin)', () => {
    for (let N = 0; N < 3000; N++) {
      const s = dragStrideFor(N);
      if (N % 97 === 0) expect(DragKernels.create()!.reserve(N, 1, 1, 1, false).stride).toBe(s);
      expect(s % 4).toBe(0);
      expect(s).toBeGreaterThanOrEqual(Math.max(N, 4));
      expect(s % 256).not.toBe(0);
    }
  });
});

describe('generated drag binary', () => {
  it('is up to date with dragKernels.wat (rebuilt in memory with wabt)', async () => {
    const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
    const build = (await import(script)) as {
      compileDragKernels(): Promise<Uint8Array<ArrayBuffer>>;
      dragBinaryModuleSource(bytes: Uint8Array): string;
      DRAG_BINARY_TS_PATH: string;
    };
    const bytes = await build.compileDragKernels();
    const committed = Uint8Array.from(atob(DRAG_KERNELS_WASM), (ch) => ch.charCodeAt(0));
    expect(Buffer.from(committed).equals(Buffer.from(bytes)),
      'src/core/wasm/dragKernelsBinary.ts is stale: run `npm run build:wasm`').toBe(true);
    expect(await readFile(build.DRAG_BINARY_TS_PATH, 'utf8')).toBe(build.dragBinaryModuleSource(bytes));
    expect(WebAssembly.validate(bytes)).toBe(true);
  });
});

describe('dispose', () => {
  it('empties every view and makes further use throw, for the wasm kernels and the twin', () => {
    for (const k of [DragKernels.create()!, new ReferenceDragKernels()] as DragKernel[]) {
      k.reserve(100, 4, 4, 4, true, true);
      expect(k.J.length).toBeGreaterThan(0);
      expect(k.duals.length).toBeGreaterThan(0);
      k.dispose();
      for (const view of [k.wx, k.dz, k.positions, k.J, k.restNormals, k.normals, k.detJ, k.duals]) expect(view.length).toBe(0);
      expect(k.stride).toBe(0);
      expect(() => k.reserve(10, 4, 4, 4, false)).toThrow(RangeError);
      expect(() => k.dragPositions(4, 0, 0, 0, 1, 0, 0)).toThrow(RangeError);
      expect(() => k.dispose()).not.toThrow();
    }
  });
});
