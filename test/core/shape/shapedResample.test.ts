import { describe, expect, it } from 'vitest';
import { resampleLattice, type Vec3 } from '../../../src/core/index.js';
import { rng } from '../helpers.js';
import { cylinderPoints, randomShaped, spherePoints } from './shapeHelpers.js';

function maxDistance(a: (X: Vec3) => Vec3, b: (X: Vec3) => Vec3, pts: Float64Array): number {
  let m = 0;
  for (let p = 0; p < pts.length / 3; p++) {
    const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
    const u = a(X), v = b(X);
    m = Math.max(m, Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]));
  }
  return m;
}

describe('resampling cylindrical and spherical lattices', () => {
  it('refining keeps the deformation exactly (Bernstein elevation on s and u, a doubled periodic ring on t)', () => {
    const random = rng(101);
    for (const [spec, pts] of [
      [{ shape: 'cylinder' as const, counts: [4, 8, 4] as Vec3 }, (l: Parameters<typeof cylinderPoints>[0]) => cylinderPoints(l, random, 200, [0, 1], [0, 1])],
      [{ shape: { kind: 'sphere' as const, inner: 0.3 }, counts: [3, 5, 4] as Vec3 }, (l: Parameters<typeof cylinderPoints>[0]) => spherePoints(l, random, 200, [0.3, 1])],
    ] as const) {
      const l = randomShaped(random, spec);
      const finer = resampleLattice(l, [spec.counts[0] + 2, 2 * spec.counts[1], spec.counts[2] + 1]);
      expect(finer.shape).toEqual(l.shape);
      expect(finer.basis).toEqual(l.basis);
      expect(maxDistance((X) => l.evaluate(X), (X) => finer.evaluate(X), pts(l))).toBeLessThan(1e-12);
    }
  });

  it('a ring count that does not nest is a least-squares fit: close, not exact; the shape and the periodic axis stay', () => {
    const random = rng(102);
    const l = randomShaped(random, { shape: 'cylinder', counts: [4, 8, 4] }, 0.05);
    const other = resampleLattice(l, [4, 11, 4], 'linear');
    expect(other.shape).toEqual(l.shape);
    expect(other.basis).toEqual(['linear', 'bspline', 'linear']);
    const pts = cylinderPoints(l, random, 200, [0, 1], [0, 1]);
    expect(maxDistance((X) => l.evaluate(X), (X) => other.evaluate(X), pts)).toBeLessThan(0.05);
  });
});
