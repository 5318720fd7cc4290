// Shared by the drag kernel tests: a random state written into the wasm kernel and its twin alike,
// and the comparisons between their outputs.
import fc from 'fast-check';
import { setPointDual, type DragKernel } from '../../../src/core/wasm/dragLayout.js';
import { ReferenceDragKernels } from '../../../src/core/wasm/dragReference.js';

/** Deterministic values in [-1, 1) (Park–Miller), so a fast-check seed reproduces a case. */
export function filler(seed: number): () => number {
  let s = (seed % 2147483646) + 1;
  return () => (s = (s * 48271) % 2147483647) / 1073741823.5 - 1;
}

export type M9 = [number, number, number, number, number, number, number, number, number];

/**
 * Writes the same random state into both: weights in [0, 1), derivatives in [-1, 1), J near the
 * identity, unit rest normals. Padding lanes of the wasm side get garbage (NaN, huge values).
 */
export function fillState(k: DragKernel, r: DragKernel, N: number, nx: number, ny: number, nz: number,
  rnd: () => number): void {
  const S = k.stride, T = r.stride;
  const rows = (a: Float32Array, b: Float32Array, m: number, value: (row: number) => number) => {
    for (let i = 0; i < m; i++) {
      for (let p = 0; p < N; p++) { const v = value(i); a[i * S + p] = v; b[i * T + p] = v; }
      for (let p = N; p < S; p++) a[i * S + p] = p % 2 ? NaN : 3e38;
    }
  };
  const weight = () => 0.5 * (rnd() + 1);
  rows(k.wx, r.wx, nx, weight); rows(k.wy, r.wy, ny, weight); rows(k.wz, r.wz, nz, weight);
  rows(k.dx, r.dx, nx, rnd); rows(k.dy, r.dy, ny, rnd); rows(k.dz, r.dz, nz, rnd);
  rows(k.J, r.J, 9, (row) => (row % 4 === 0 ? 1 : 0) + 0.1 * rnd());
  for (let p = 0; p < N; p++) {
    let x = rnd(), y = rnd(), z = rnd();
    const len = Math.hypot(x, y, z) || 1;
    x /= len; y /= len; z /= len;
    k.restNormals[p] = r.restNormals[p] = x;
    k.restNormals[S + p] = r.restNormals[T + p] = y;
    k.restNormals[2 * S + p] = r.restNormals[2 * T + p] = z;
    for (let c = 0; c < 3; c++) { const v = 10 * rnd(); k.positions[3 * p + c] = v; r.positions[3 * p + c] = v; }
  }
  for (let p = N; p < S; p++) for (let c = 0; c < 3; c++) {
    k.restNormals[c * S + p] = NaN; k.positions[3 * p + c] = NaN;
  }
  // per-point duals (where reserved): near the identity, a different one at every point
  if (k.duals.length === 0) return;
  const M = new Float64Array(9);
  for (let p = 0; p < S; p++) {
    for (let e = 0; e < 9; e++) M[e] = p < N ? (e % 4 === 0 ? 1 : 0) + 0.3 * rnd() : p % 2 ? NaN : 3e38;
    setPointDual(k.duals, p, M);
    if (p < N) setPointDual(r.duals, p, M);
  }
}

/** max |a − b| over count values (a[at(i)], b[bt(i)]), relative to max(1, max |b|). */
export function relError(count: number, a: Float32Array, at: (i: number) => number,
  b: Float32Array, bt: (i: number) => number, absolute = false): number {
  let err = 0, scale = 1;
  for (let i = 0; i < count; i++) {
    const x = a[at(i)], y = b[bt(i)];
    if (!Number.isFinite(x)) return Infinity;
    err = Math.max(err, Math.abs(x - y));
    scale = Math.max(scale, Math.abs(y));
  }
  return absolute ? err : err / scale;
}

/** The stride the layout gives N points (dragLayout.ts), as a fresh twin reserves it. */
export const dragStrideFor = (N: number) => new ReferenceDragKernels().reserve(N, 1, 1, 1, false).stride;

export const id = (i: number) => i;
export const soa = (N: number, S: number) => (i: number) => Math.floor(i / N) * S + (i % N);

export const points = fc.oneof(fc.constantFrom(1, 2, 3, 4, 5, 7, 8, 255, 256, 257, 999, 1000),
  fc.integer({ min: 1, max: 1000 }));
export const nodes = fc.integer({ min: 1, max: 6 });
