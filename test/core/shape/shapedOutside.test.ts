import { describe, expect, it } from 'vitest';
import { FfdBinding, type Lattice, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { rng } from '../helpers.js';
import { atFrame, randomShaped, type ShapedSpec } from './shapeHelpers.js';

const HOLLOW: ShapedSpec = { shape: { kind: 'cylinder', inner: 0.3 }, counts: [4, 8, 4], basis: ['bernstein', 'bspline', 'catmull-rom'] };
const SECTOR: ShapedSpec = { shape: { kind: 'cylinder', span: Math.PI }, counts: [4, 5, 4], basis: ['linear', 'bspline', 'bernstein'] };
const SHELL: ShapedSpec = { shape: { kind: 'sphere', inner: 0.5 }, counts: [4, 8, 4] };

function shaped(spec: ShapedSpec, outside: OutsideMode): Lattice {
  return randomShaped(rng(81), { ...spec, outside, ...(outside === 'falloff' ? { falloff: { distance: 0.5 } } : {}) }, 0.2);
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Frame-unit points just outside each face of the spec's shape, with their mirror just inside. */
function faces(spec: ShapedSpec, e: number): Array<[[number, number, number], [number, number, number]]> {
  const cyl = (r: number, th: number, c: number): [number, number, number] => [r * Math.cos(th), r * Math.sin(th), c];
  if (spec === HOLLOW) return [[cyl(1 + e, 1, 0.5), cyl(1 - e, 1, 0.5)], [cyl(0.3 - e, 2, 0.4), cyl(0.3 + e, 2, 0.4)], [cyl(0.6, 3, -e), cyl(0.6, 3, e)], [cyl(0.6, 4, 1 + e), cyl(0.6, 4, 1 - e)]];
  if (spec === SECTOR) return [[cyl(0.5, -e, 0.5), cyl(0.5, e, 0.5)], [cyl(0.5, Math.PI + e, 0.5), cyl(0.5, Math.PI - e, 0.5)], [cyl(1 + e, 1, 0.5), cyl(1 - e, 1, 0.5)]];
  const sph = (r: number, th: number, ph: number): [number, number, number] => [r * Math.sin(ph) * Math.cos(th), r * Math.sin(ph) * Math.sin(th), r * Math.cos(ph)];
  return [[sph(1 + e, 1, 1), sph(1 - e, 1, 1)], [sph(0.5 - e, 2, 2), sph(0.5 + e, 2, 2)]];
}

describe('outside modes of cylindrical and spherical lattices', () => {
  for (const spec of [HOLLOW, SECTOR, SHELL]) {
    const name = typeof spec.shape === 'string' ? spec.shape : `${spec.shape.kind} inner ${spec.shape.inner ?? 0} span ${spec.shape.span ?? 'full'}`;

    it(`${name}, keep: points outside every face stay exactly where they are; points inside move`, () => {
      const l = shaped(spec, 'keep');
      for (const [out, inside] of faces(spec, 1e-3)) {
        const X = atFrame(l, ...out);
        expect(l.evaluate(X)).toEqual(X);
        expect(distance(l.evaluate(atFrame(l, ...inside)), atFrame(l, ...inside))).toBeGreaterThan(1e-4);
      }
      const pts = Float64Array.from(faces(spec, 1e-3).flatMap(([o]) => atFrame(l, ...o)));
      const target = new Float64Array(pts.length);
      FfdBinding.bind(l, pts).evaluate(l, { positions: target });
      expect([...target]).toEqual([...pts]);
    });

    for (const outside of ['extend', 'falloff'] as const) {
      it(`${name}, ${outside}: the field is continuous across every face (±1e-9), and moves points outside`, () => {
        const l = shaped(spec, outside);
        for (const [out, inside] of faces(spec, 1e-9)) {
          expect(distance(l.evaluate(atFrame(l, ...out)), l.evaluate(atFrame(l, ...inside)))).toBeLessThan(1e-7);
        }
        for (const [out] of faces(spec, 0.05)) {
          const X = atFrame(l, ...out);
          expect(distance(l.evaluate(X), X)).toBeGreaterThan(1e-6);
        }
      });
    }

    it(`${name}, falloff: nothing moves at or beyond the falloff distance`, () => {
      const l = shaped(spec, 'falloff');
      // R = 1.3 world units: 0.5 world units is 0.5/1.3 frame units beyond a radial or end face
      const e = 0.5 / 1.3 + 1e-3;
      const cyl = (r: number, th: number, c: number): [number, number, number] => [r * Math.cos(th), r * Math.sin(th), c];
      const beyond: Array<[number, number, number]> = spec === SHELL ? [[0, 0, 1 + e], [(1 + e) * 0.6, 0, (1 + e) * 0.8]]
        : spec === HOLLOW ? [cyl(1 + e, 1, 0.5), cyl(0.6, 3, -e), cyl(0.6, 4, 1 + e)]
          // past a sector's end face the distance is the arc at the point's radius: angle e/ρ
          : [cyl(0.5, -(e / 0.5), 0.5), cyl(0.5, Math.PI + e / 0.5, 0.5), cyl(1 + e, 1, 0.5)];
      for (const out of beyond) {
        const X = atFrame(l, ...out);
        expect(l.evaluate(X)).toEqual(X);
      }
    });
  }
});
