import { describe, expect, it } from 'vitest';
import { FfdBinding, type Lattice, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { determinant } from '../../../src/core/mat3.js';
import { maxAbsDiff, rng } from '../helpers.js';
import { CYLINDERS, cylinderPoints, describeSpec, randomShaped, SPHERES, spherePoints, type ShapedSpec } from './shapeHelpers.js';

/** ∂X'/∂X by central differences of the single-point evaluation, row-major. */
function finiteJacobian(l: Lattice, X: Vec3, h = 1e-6): number[] {
  const J = new Array<number>(9).fill(0);
  for (let k = 0; k < 3; k++) {
    const up: Vec3 = [...X], down: Vec3 = [...X];
    up[k] += h; down[k] -= h;
    const a = l.evaluate(up), b = l.evaluate(down);
    for (let r = 0; r < 3; r++) J[3 * r + k] = (a[r] - b[r]) / (2 * h);
  }
  return J;
}

/** cof(J)·n normalised: the plain form (J⁻ᵀ·n up to det J's sign, by the adjugate). */
function cofactorNormal(J: number[], n: Vec3): Vec3 {
  const a = [J[0], J[3], J[6]], b = [J[1], J[4], J[7]], c = [J[2], J[5], J[8]];
  const cross = (x: number[], y: number[]): number[] => [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
  const bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
  const v = [0, 1, 2].map((d) => n[0] * bc[d] + n[1] * ca[d] + n[2] * ab[d]);
  const len = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / len, v[1] / len, v[2] / len];
}

function pointsOf(l: Lattice, spec: ShapedSpec, random: () => number, n: number, outside: boolean): Float64Array {
  const kind = typeof spec.shape === 'string' ? spec.shape : spec.shape.kind;
  const inner = typeof spec.shape === 'string' ? 0 : spec.shape.inner ?? 0;
  const span = typeof spec.shape === 'string' ? 2 * Math.PI : spec.shape.span ?? 2 * Math.PI;
  // away from the axis and centre, where only the limit of one side is defined
  const rho: [number, number] = outside ? [Math.max(0.05, inner - 0.15), 1.4] : [inner + 0.05, 0.97];
  if (kind === 'sphere') return spherePoints(l, random, n, rho);
  return outside ? cylinderPoints(l, random, n, rho, [-0.4, 1.4], [-0.3, span + 0.3]) : cylinderPoints(l, random, n, rho, [0.02, 0.98], [0.02, span - 0.02]);
}

describe('exact normals and det J of cylindrical and spherical lattices', () => {
  const cases: Array<[ShapedSpec, OutsideMode]> = [
    ...[...CYLINDERS, ...SPHERES].map((s): [ShapedSpec, OutsideMode] => [s, 'keep']),
    ...[CYLINDERS[0], CYLINDERS[1], CYLINDERS[4], SPHERES[0], SPHERES[1]].map((s): [ShapedSpec, OutsideMode] => [s, 'extend']),
    ...[CYLINDERS[0], CYLINDERS[4], SPHERES[1]].map((s): [ShapedSpec, OutsideMode] => [s, 'falloff']),
  ];
  for (const [spec, outside] of cases) {
    it(`${describeSpec(spec)}, outside ${outside}: binding normals and det J, and lattice.jacobian, match finite differences`, () => {
      const random = rng(71);
      const l = randomShaped(random, { ...spec, outside, ...(outside === 'falloff' ? { falloff: { distance: 0.6 } } : {}) }, 0.15);
      const n = 120;
      const pts = pointsOf(l, spec, random, n, outside !== 'keep');
      const restNormals = new Float64Array(3 * n).map(() => random() * 2 - 1);
      const target = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n), detJ: new Float64Array(n) };
      FfdBinding.bind(l, pts, restNormals).evaluate(l, target);
      for (let p = 0; p < n; p++) {
        const X: Vec3 = [pts[3 * p], pts[3 * p + 1], pts[3 * p + 2]];
        const fd = finiteJacobian(l, X);
        expect(maxAbsDiff(l.jacobian(X), fd)).toBeLessThan(2e-6);
        expect(Math.abs(target.detJ[p] - determinant(fd))).toBeLessThan(2e-5);
        const nn = cofactorNormal(fd, [restNormals[3 * p], restNormals[3 * p + 1], restNormals[3 * p + 2]]);
        expect(maxAbsDiff(target.normals.subarray(3 * p, 3 * p + 3), nn)).toBeLessThan(1e-5);
      }
    });
  }
});
