import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { FfdError, Lattice } from '../../../src/core/index.js';
import { DisplacementTexture } from '../../../src/three/backends/gpu/DisplacementTexture.js';

function lattice(): Lattice {
  return new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 2, 0], [0, 0, 3]] }, counts: [3, 4, 5], basis: 'bspline' });
}

/** What three.js does after it uploaded the texture. */
function uploaded(t: DisplacementTexture): void {
  t.texture.onUpdate!(t.texture);
  t.texture.clearUpdateRanges();
}

describe('DisplacementTexture', () => {
  it('is RGBA32F (ny·nz) × nx with texel q = control point q holding P − P⁰', () => {
    const l = lattice();
    l.setPoint(l.index(2, 1, 3), [1.5, 1, 2.25]);
    const t = new DisplacementTexture(l.frame, l.counts);
    t.setAll(l);
    expect(t.size).toEqual([20, 3]);
    expect(t.texture.image.width).toBe(20);
    expect(t.texture.type).toBe(THREE.FloatType);
    expect(t.texture.format).toBe(THREE.RGBAFormat);
    const d = l.displacements();
    for (let q = 0; q < l.count; q++) for (let c = 0; c < 3; c++) expect(t.texels[4 * q + c]).toBe(Math.fround(d[3 * q + c]!));
    expect(Array.from(t.max)).toEqual([0, 0, 0].map((_, c) => Math.max(0, d[3 * l.index(2, 1, 3) + c]!)));
    expect(Array.from(t.min)).toEqual([0, 0, 0].map((_, c) => Math.min(0, d[3 * l.index(2, 1, 3) + c]!)));
  });

  it('sends only the changed texels on a drag step, once the texture exists on the GPU', () => {
    const l = lattice();
    const t = new DisplacementTexture(l.frame, l.counts);
    t.setAll(l);
    const v0 = t.texture.version;
    expect(t.texture.updateRanges).toEqual([]); // the first upload is whole
    uploaded(t);
    expect(t.sync(l)).toBe(0);
    expect(t.texture.version).toBe(v0);
    const a = l.index(1, 2, 3), b = l.index(0, 0, 4);
    l.setPoint(a, [0.7, 1.4, 2.5]);
    l.setPoint(b, [0.1, 0.2, 3.1]);
    expect(t.sync(l)).toBe(2);
    expect(t.texture.version).toBe(v0 + 1);
    expect(t.texture.updateRanges.map((r) => r.start).sort((x, y) => x - y)).toEqual([4 * b, 4 * a]);
    expect(t.texture.updateRanges.every((r) => r.count === 4)).toBe(true);
    expect(t.texels[4 * a + 2]).toBeCloseTo(2.5 - 2.25, 6);
    uploaded(t);
    t.update(l, [a]);
    expect(t.texture.updateRanges).toEqual([{ start: 4 * a, count: 4 }]);
  });

  it('sends the whole texture when many points changed, or before its first upload', () => {
    const l = lattice();
    const t = new DisplacementTexture(l.frame, l.counts);
    t.setAll(l);
    l.setPoint(0, [0.1, 0, 0]);
    expect(t.sync(l)).toBe(1);
    expect(t.texture.updateRanges).toEqual([]); // not uploaded yet: a whole upload
    uploaded(t);
    const moved = l.points.map((v) => v + 0.01);
    l.setPoints(moved);
    expect(t.sync(l)).toBe(l.count);
    expect(t.texture.updateRanges).toEqual([]);
  });

  it('holds lattice.displacements() after any mix of sync and update; update\'s bounds still hold every point', () => {
    const l = lattice();
    const t = new DisplacementTexture(l.frame, l.counts);
    t.setAll(l);
    uploaded(t);
    const expectMatches = () => {
      const d = l.displacements();
      for (let q = 0; q < l.count; q++) for (let c = 0; c < 3; c++) expect(t.texels[4 * q + c]).toBe(Math.fround(d[3 * q + c]!));
      for (let q = 0; q < l.count; q++) for (let c = 0; c < 3; c++) {
        expect(d[3 * q + c]).toBeGreaterThanOrEqual(t.min[c]!);
        expect(d[3 * q + c]).toBeLessThanOrEqual(t.max[c]!);
      }
    };
    l.setPoint(7, [0.3, 0.9, 1.6]);
    t.update(l, [7]);
    expectMatches();
    l.setPoint(7, [0.5, 0.7, 1.5]);
    l.setPoint(9, [-0.5, 0.2, 2]);
    t.sync(l);
    expectMatches();
    expect(t.min[0]).toBe(Math.min(...l.displacements().filter((_, i) => i % 3 === 0)));
  });

  it('refuses a lattice of other counts', () => {
    const t = new DisplacementTexture(lattice().frame, [3, 4, 5]);
    expect(() => t.setAll(new Lattice({ frame: lattice().frame, counts: [3, 3, 3] }))).toThrow(FfdError);
  });
});
