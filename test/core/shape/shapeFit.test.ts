import { describe, expect, it } from 'vitest';
import { FfdBinding, fitLattice, type Vec3 } from '../../../src/core/index.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';
import { rng } from '../helpers.js';
import { roundFrame } from './shapeHelpers.js';

/** n points filling a cylinder of radius r and height h, in a rotated, moved frame; and that frame's axis. */
function filledCylinder(random: () => number, n: number, r: number, h: number): { pts: Float64Array; axis: Vec3 } {
  const f = roundFrame(random, 1, 1);
  const pts = new Float64Array(3 * n);
  for (let p = 0; p < n; p++) {
    const rho = r * Math.sqrt(random()), a = 2 * Math.PI * random(), c = h * random();
    for (let d = 0; d < 3; d++) pts[3 * p + d] = f.origin[d] + rho * Math.cos(a) * f.axes[0][d] + rho * Math.sin(a) * f.axes[1][d] + c * f.axes[2][d];
  }
  return { pts, axis: f.axes[2] };
}

function unit(v: readonly number[]): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

describe('fitting cylinders and spheres', () => {
  for (const [name, r, h] of [['a bottle (long axis)', 0.5, 3], ['a disc (short axis)', 2, 0.2]] as const) {
    it(`${name}: the axis follows the roundest cross-section, every point inside, radius and height padded`, () => {
      const random = rng(111);
      const { pts, axis } = filledCylinder(random, 3000, r, h);
      const l = fitLattice(pts, { shape: 'cylinder', padding: 0.05 });
      expect(l.shape).toEqual({ kind: 'cylinder', inner: 0, span: 2 * Math.PI });
      expect(l.counts).toEqual([4, 8, 4]);
      const u = unit(l.frame.axes[2]), a = unit(axis);
      expect(Math.abs(u[0] * a[0] + u[1] * a[1] + u[2] * a[2])).toBeGreaterThan(0.999);
      const diag = Math.hypot(2 * r, 2 * r, h);
      const R = Math.hypot(...l.frame.axes[0]), H = Math.hypot(...l.frame.axes[2]);
      expect(R).toBeGreaterThan(r + 0.04 * diag); expect(R).toBeLessThan(r + 0.06 * diag + 0.05 * r);
      expect(H).toBeGreaterThan(h + 0.09 * diag); expect(H).toBeLessThan(h + 0.11 * diag + 0.02 * h);
      const local = FfdBinding.bind(l, pts).localCoordinates;
      for (let p = 0; p < 3000; p++) {
        expect(local[3 * p]).toBeLessThan(1);
        expect(local[3 * p + 2]).toBeGreaterThan(0); expect(local[3 * p + 2]).toBeLessThan(1);
      }
      expect(l.isRest()).toBe(true);
    });
  }

  it('a ball: a sphere around it with every point inside, its radius padded', () => {
    const random = rng(112), n = 2000, pts = new Float64Array(3 * n);
    for (let p = 0; p < n; p++) {
      const z = 2 * random() - 1, a = 2 * Math.PI * random(), s = Math.sqrt(1 - z * z), r = 0.8 * Math.cbrt(random());
      pts.set([3 + r * s * Math.cos(a), -1 + r * s * Math.sin(a), 2 + r * z], 3 * p);
    }
    const l = fitLattice(pts, { shape: 'sphere', counts: [3, 6, 5], padding: 0.05 });
    expect(l.shape).toEqual({ kind: 'sphere', inner: 0 });
    const R = Math.hypot(...l.frame.axes[0]);
    expect(R).toBeGreaterThan(0.8); expect(R).toBeLessThan(0.8 + 0.06 * 1.6 * Math.sqrt(3));
    const local = FfdBinding.bind(l, pts).localCoordinates;
    for (let p = 0; p < n; p++) expect(local[3 * p]).toBeLessThan(1);
  });

  it('refuses an unknown shape', () => {
    expect(ffdErrorMessage(() => fitLattice(new Float64Array([0, 0, 0, 1, 1, 1]), { shape: 'cone' as never }))).toBe('shape: expected "box", "cylinder" or "sphere", got "cone"');
  });
});
