import { describe, expect, it } from 'vitest';
import { FfdError, fitLattice, frameVolume, worldToLocal } from '../../src/core/index.js';
import { rng } from './helpers.js';

function box(random: () => number, n: number, size: [number, number, number]): Float64Array {
  const out = new Float64Array(3 * n);
  for (let p = 0; p < n; p++) for (let d = 0; d < 3; d++) out[3 * p + d] = (random() - 0.5) * size[d];
  return out;
}

describe('fitting a rest lattice', () => {
  it('axis-aligned: every point is inside, with the padding on every side', () => {
    const pts = box(rng(1), 1000, [2, 1, 0.5]);
    const l = fitLattice(pts, { counts: [5, 4, 3], padding: 0.1 });
    expect(l.counts).toEqual([5, 4, 3]);
    expect(l.isRest()).toBe(true);
    for (let p = 0; p < 1000; p++) {
      const stu = worldToLocal(l.frame, [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]]);
      for (const v of stu) { expect(v).toBeGreaterThan(0); expect(v).toBeLessThan(1); }
    }
    const diag = Math.hypot(2, 1, 0.5);
    expect(l.frame.axes[0][0]).toBeGreaterThan(2 + 0.19 * diag);
    expect(l.frame.axes[0][0]).toBeLessThan(2 + 0.21 * diag);
  });

  it('a flat model gets a non-zero thickness', () => {
    const pts = Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    const l = fitLattice(pts, { padding: 0 });
    expect(Math.abs(frameVolume(l.frame))).toBeGreaterThan(0);
    expect(l.frame.axes[2][2]).toBeGreaterThan(0);
  });

  it('oriented: a rotated slab gets a box aligned with it, far smaller than the axis-aligned one', () => {
    const random = rng(2);
    const raw = box(random, 2000, [3, 1, 0.2]);
    const a = 0.6, b = 0.4;
    const pts = new Float64Array(raw.length);
    for (let p = 0; p < 2000; p++) {
      const [x, y, z] = [raw[3 * p], raw[3 * p + 1], raw[3 * p + 2]];
      const x1 = x * Math.cos(a) - y * Math.sin(a), y1 = x * Math.sin(a) + y * Math.cos(a);
      pts.set([x1, y1 * Math.cos(b) - z * Math.sin(b), y1 * Math.sin(b) + z * Math.cos(b)], 3 * p);
    }
    const oriented = fitLattice(pts, { oriented: true, padding: 0 });
    const aligned = fitLattice(pts, { padding: 0 });
    expect(frameVolume(oriented.frame)).toBeGreaterThan(0); // right-handed
    expect(frameVolume(oriented.frame)).toBeLessThan(0.3 * frameVolume(aligned.frame));
    expect(frameVolume(oriented.frame)).toBeGreaterThan(0.5); // 3 × 1 × 0.2 = 0.6, less sampling
    for (let p = 0; p < 2000; p += 7) {
      const stu = worldToLocal(oriented.frame, [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]]);
      for (const v of stu) { expect(v).toBeGreaterThanOrEqual(-1e-9); expect(v).toBeLessThanOrEqual(1 + 1e-9); }
    }
  });

  it('refuses an empty model, NaN coordinates and a model whose vertices all coincide', () => {
    expect(() => fitLattice(new Float64Array(0))).toThrow(/no vertices/);
    expect(() => fitLattice(Float64Array.from([0, 0, 0, 1, NaN, 0]))).toThrow(/vertex 1 .*non-finite/);
    expect(() => fitLattice(Float64Array.from([1, 2, 3, 1, 2, 3]))).toThrow(FfdError);
    expect(() => fitLattice(Float64Array.from([0, 0, 0, 1, 1, 1]), { padding: -1 })).toThrow(/padding/);
  });
});
