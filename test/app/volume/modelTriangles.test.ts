import * as THREE from 'three';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { meshVolume } from '../../../src/core/index.js';
import { snapToGrid } from '../../../src/app/volume/modelTriangles.js';

describe('snapToGrid (welding three.js seams for the volume code)', () => {
  it('makes three.js UV spheres closed (their seam misses by rounding) and keeps the volume', () => {
    const g = new THREE.SphereGeometry(1, 48, 24);
    const raw = g.getAttribute('position').array as Float32Array;
    const index = g.index!.array;
    expect(meshVolume(raw, index).closed).toBe(false);
    const welded = meshVolume(snapToGrid(raw), index);
    expect(welded.closed).toBe(true);
    expect(Math.abs(welded.volume - meshVolume(raw, index).volume) / welded.volume).toBeLessThan(1e-5);
  });

  it('moves no coordinate by more than half a grid step (2^-21 of the size, plus float32 rounding)', () => {
    fc.assert(fc.property(fc.array(fc.float({ min: -100, max: 100, noNaN: true }), { minLength: 6, maxLength: 60 }), (values) => {
      const n = values.length - (values.length % 3);
      const p = Float32Array.from(values.slice(0, n));
      const out = snapToGrid(p);
      let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < n; i += 3) for (let a = 0; a < 3; a++) { lo[a] = Math.min(lo[a]!, p[i + a]!); hi[a] = Math.max(hi[a]!, p[i + a]!); }
      const size = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
      for (let i = 0; i < n; i++) expect(Math.abs(out[i]! - p[i]!)).toBeLessThanOrEqual(size * 2 ** -21 + Math.abs(p[i]!) * 2 ** -23 + 1e-30);
    }));
  });
});
