// dragWithPointDuals: the drag kernel with each point's own ∂(s,t,u)/∂X (cylinders and spheres), wasm
// against its twin, against dragWithNormals where every point has the same M, and by hand.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DragKernels } from '../../../src/core/wasm/DragKernels.js';
import { setPointDual, type DragKernel } from '../../../src/core/wasm/dragLayout.js';
import { ReferenceDragKernels, dragWithPointDualsReference } from '../../../src/core/wasm/dragReference.js';
import { filler, fillState, relError, soa, points, nodes, type M9, id } from './dragFixtures.js';
describe('dragWithPointDuals (each point its own M: cylinders and spheres)', () => {
  const steps = (N: number, nx: number, ny: number, nz: number, rnd: () => number) => {
    const node = (n: number) => Math.min(n - 1, Math.floor(0.5 * (rnd() + 1) * n));
    return [0, 1, 2].map((s) => [node(nx), node(ny), node(nz), 0.1 * rnd(), 0.1 * rnd(), 0.1 * rnd(), s] as const);
  };

  it('the wasm kernel agrees with the twin on random states, duals and drag sequences', () => {
    const k = DragKernels.create()!;
    fc.assert(fc.property(points, nodes, nodes, nodes, fc.nat(), (N, nx, ny, nz, seed) => {
      const r = new ReferenceDragKernels();
      k.reserve(N, nx, ny, nz, true, true); r.reserve(N, nx, ny, nz, true, true);
      const rnd = filler(seed);
      fillState(k, r, N, nx, ny, nz, rnd);
      for (const [i, j, kk, ex, ey, ez, s] of steps(N, nx, ny, nz, rnd)) {
        for (const t of [k, r]) {
          if (s === 0) t.dragPositions(N, i, j, kk, ex, ey, ez);
          else t.dragWithPointDuals(N, i, j, kk, ex, ey, ez, s === 2 ? 1 : 0);
        }
      }
      const S = k.stride, T = r.stride;
      expect(relError(3 * N, k.positions, id, r.positions, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(9 * N, k.J, soa(N, S), r.J, soa(N, T))).toBeLessThanOrEqual(1e-6);
      expect(relError(N, k.detJ, id, r.detJ, id)).toBeLessThanOrEqual(1e-6);
      expect(relError(3 * N, k.normals, id, r.normals, id, true)).toBeLessThanOrEqual(1e-5);
    }), { numRuns: 150 });
  });

  it('with every point given the same M it is dragWithNormals to the bit (wasm, and twin)', () => {
    fc.assert(fc.property(points, fc.nat(), (N, seed) => {
      const rnd = filler(seed);
      const M = Array.from({ length: 9 }, (_, e) => Math.fround((e % 4 === 0 ? 1 : 0) + 0.3 * rnd())) as M9;
      for (const make of [() => DragKernels.create()!, () => new ReferenceDragKernels()] as (() => DragKernel)[]) {
        const one = make().reserve(N, 3, 4, 2, true), each = make().reserve(N, 3, 4, 2, true, true);
        fillState(one, each, N, 3, 4, 2, filler(seed + 1));
        for (let p = 0; p < each.stride; p++) setPointDual(each.duals, p, M);
        for (const [i, j, kk, ex, ey, ez, s] of steps(N, 3, 4, 2, filler(seed + 2))) {
          one.dragWithNormals(N, i, j, kk, ex, ey, ez, ...M, s === 2 ? 1 : 0);
          each.dragWithPointDuals(N, i, j, kk, ex, ey, ez, s === 2 ? 1 : 0);
        }
        const S = one.stride;
        expect(Array.from(each.positions.subarray(0, 3 * N))).toEqual(Array.from(one.positions.subarray(0, 3 * N)));
        for (let row = 0; row < 9; row++) {
          expect(Array.from(each.J.subarray(row * S, row * S + N))).toEqual(Array.from(one.J.subarray(row * S, row * S + N)));
        }
        expect(Array.from(each.normals.subarray(0, 3 * N))).toEqual(Array.from(one.normals.subarray(0, 3 * N)));
        expect(Array.from(each.detJ.subarray(0, N))).toEqual(Array.from(one.detJ.subarray(0, N)));
      }
    }), { numRuns: 40 });
  });

  it('a hand case: two points, two different duals (wasm and twin, and the reference function)', () => {
    // point 0 has the tiny case's M = [1 0 .5; 0 8 0; 0 0 1] → h = (2, 1, 1), det 2 (as above);
    // point 1 has M = 2I → h = (4, .25, 0): a = (3,0,0), b = (.125,1,0), c = (0,0,1), det 3
    const M0: M9 = [1, 0, 0.5, 0, 8, 0, 0, 0, 1], M1: M9 = [2, 0, 0, 0, 2, 0, 0, 0, 2];
    const check = (J: Float32Array, S: number, det: Float32Array) => {
      expect(Array.from({ length: 9 }, (_, r) => J[r * S])).toEqual([2, 0, 0, 0.5, 1, 0, 0.5, 0, 1]);
      expect(Array.from({ length: 9 }, (_, r) => J[r * S + 1])).toEqual([3, 0, 0, 0.125, 1, 0, 0, 0, 1]);
      expect(Array.from(det.subarray(0, 2))).toEqual([2, 3]);
    };
    for (const k of [DragKernels.create()!, new ReferenceDragKernels()] as DragKernel[]) {
      k.reserve(2, 1, 1, 1, true, true);
      const S = k.stride;
      for (let p = 0; p < 2; p++) {
        k.wx[p] = 0.5; k.wy[p] = 2; k.wz[p] = 0.25; k.dx[p] = 4; k.dy[p] = 1; k.dz[p] = 0;
        for (let r = 0; r < 9; r++) k.J[r * S + p] = r % 4 === 0 ? 1 : 0;
      }
      setPointDual(k.duals, 0, M0); setPointDual(k.duals, 1, M1);
      k.restNormals.fill(0); k.restNormals[0] = k.restNormals[1] = 1;
      k.dragWithPointDuals(2, 0, 0, 0, 0.5, 0, 0, 1);
      check(k.J, S, k.detJ);
      expect(Array.from(k.positions.subarray(0, 6))).toEqual([0.125, 0, 0, 0.125, 0, 0]);
      expect(k.normals[4] / k.normals[3]).toBeCloseTo(-0.125, 6); // b×c = (1, −.125, 0)
    }
    const S = 4, row = (v: number) => Float32Array.from([v, v, 0, 0]);
    const J = new Float32Array(9 * S), duals = new Float32Array(9 * S), det = new Float32Array(S);
    for (let r = 0; r < 9; r++) J[r * S] = J[r * S + 1] = r % 4 === 0 ? 1 : 0;
    setPointDual(duals, 0, M0); setPointDual(duals, 1, M1);
    dragWithPointDualsReference(2, S, 0, 0, 0, 0.5, 0, 0, duals, 1, row(0.5), row(2), row(0.25), row(4), row(1), row(0),
      new Float32Array(3 * S), J, new Float32Array(3 * S), new Float32Array(0), det);
    check(J, S, det);
  });

  it('writes nothing outside its outputs, nor past the last group of 4 points; needs the duals reserved', () => {
    for (const N of [1, 3, 4, 5, 250, 257]) {
      const k = DragKernels.create()!;
      k.reserve(N, 3, 2, 4, true);
      expect(() => k.dragWithPointDuals(N, 0, 0, 0, 1, 1, 1, 1)).toThrow(RangeError);
      const tables = k.wx;
      tables[0] = 0.625;
      k.reserve(N, 3, 2, 4, true, true);
      expect(k.wx[0]).toBe(0.625); // the tables stay where they were
      expect(k.duals.length).toBe(9 * k.stride);
      fillState(k, new ReferenceDragKernels().reserve(N, 3, 2, 4, true, true), N, 3, 2, 4, filler(N));
      const memory = new Uint8Array(k.wx.buffer), before = memory.slice();
      k.dragWithPointDuals(N, 1, 0, 2, 0.1, 0.2, 0.3, 0);
      k.dragWithPointDuals(N, 0, 1, 1, 0.1, 0.2, 0.3, 1);
      const n4 = (N + 3) & ~3, S = k.stride, writable = new Uint8Array(memory.length);
      const mark = (v: Float32Array, from: number, to: number) => writable.fill(1, v.byteOffset + 4 * from, v.byteOffset + 4 * to);
      mark(k.positions, 0, 3 * n4); mark(k.normals, 0, 3 * n4); mark(k.detJ, 0, n4);
      for (let r = 0; r < 9; r++) mark(k.J, r * S, r * S + n4);
      let changedOutside = 0;
      for (let b = 0; b < memory.length; b++) if (!writable[b] && memory[b] !== before[b]) changedOutside++;
      expect(changedOutside, `N=${N}`).toBe(0);
    }
  });

  it('setPointDual keeps a dual finite past float32\'s range (a zero gradient still adds zero)', () => {
    const duals = new Float32Array(36);
    setPointDual(duals, 2, [1e39, -1e39, 1, 0, 0, 0, 0, 0, 3e38]);
    expect([duals[2], duals[6], duals[10], duals[34]]).toEqual([3.4028234663852886e38, -3.4028234663852886e38, 1, Math.fround(3e38)]);
    expect(0 * duals[2]).toBe(0);
  });
});
