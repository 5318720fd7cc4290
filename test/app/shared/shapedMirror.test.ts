import { describe, expect, it } from 'vitest';
import { Lattice, type LatticeShapeInput, type Vec3 } from '../../../src/core/index.js';
import { applyMirror, moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { selfMirrored, shapedMirrorIndex, shapedMirrorPoint } from '../../../src/app/shared/shapedMirror.js';

// a skewed frame (not orthogonal): the mirror is the frame's affine reflection, as a box's is
const frame = { origin: [0.3, -0.2, 0.5] as Vec3, axes: [[1.2, 0.1, 0], [-0.2, 1.1, 0.15], [0.05, 0, 2]] as [Vec3, Vec3, Vec3] };
const SHAPES: [LatticeShapeInput, Vec3][] = [
  ['cylinder', [4, 8, 4]], [{ kind: 'cylinder', inner: 0.3 }, [3, 7, 3]], [{ kind: 'cylinder', span: 2 }, [3, 5, 4]], ['sphere', [4, 6, 5]],
];

/** World point at cylinder/sphere frame units ρ, θ, c. */
function at(l: Lattice, a: number, b: number, c: number): Vec3 {
  const [S, T, U] = l.frame.axes, o = l.frame.origin;
  return [0, 1, 2].map((d) => o[d]! + a * S[d]! + b * T[d]! + c * U[d]!) as Vec3;
}

describe('mirror editing on cylinders and spheres (θ ↦ −θ, same ring and layer)', () => {
  for (const [shape, counts] of SHAPES) {
    const name = typeof shape === 'string' ? shape : JSON.stringify(shape);
    it(`${name}: the counterpart of every rest point is the rest point at the mirrored angle; the pairing is an involution`, () => {
      const l = new Lattice({ frame, counts, shape });
      for (let q = 0; q < l.count; q++) {
        const m = shapedMirrorIndex(l, q);
        expect(shapedMirrorIndex(l, m)).toBe(q);
        const [i, , k] = l.ijk(q), [mi, , mk] = l.ijk(m);
        expect([mi, mk]).toEqual([i, k]);
        const mirrored = shapedMirrorPoint(l, l.restPoint(q)), rest = l.restPoint(m);
        for (let d = 0; d < 3; d++) expect(mirrored[d]).toBeCloseTo(rest[d]!, 12);
      }
    });

    it(`${name}: edits mirrored onto the counterparts give a mirror-symmetric deformation`, () => {
      const l = new Lattice({ frame, counts, shape });
      // every point off the mirror plane moved at random (a repeatable pattern), each edit mirrored (a
      // point in the plane, or on the axis or a pole, is left as edited, so an edit off the plane there
      // would be no symmetric one)
      const inPlane = selfMirrored(l);
      for (let q = 0; q < l.count; q++) {
        if (inPlane.has(q) || shapedMirrorIndex(l, q) === q) continue;
        const d: Vec3 = [0.1 * Math.sin(3 * q + 1), 0.1 * Math.cos(5 * q), 0.08 * Math.sin(7 * q + 2)];
        moveControlPoints(l, [q], d, 1);
      }
      for (let n = 0; n < 40; n++) {
        const r = 0.9 * ((n * 0.37) % 1), th = (n * 0.61) % 1 * (l.shape.kind === 'cylinder' ? l.shape.span : 2 * Math.PI), c = (n * 0.83) % 1;
        const x = l.shape.kind === 'sphere' ? at(l, r * Math.sin(Math.PI * c) * Math.cos(th), r * Math.sin(Math.PI * c) * Math.sin(th), r * Math.cos(Math.PI * c))
          : at(l, r * Math.cos(th), r * Math.sin(th), c);
        const a = shapedMirrorPoint(l, l.evaluate(x)), b = l.evaluate(shapedMirrorPoint(l, x));
        for (let d = 0; d < 3; d++) expect(a[d]).toBeCloseTo(b[d]!, 10);
      }
    });
  }

  it('points on the axis are their own counterpart (left as edited); the θ = 0 and θ = π spokes of an even ring too', () => {
    const l = new Lattice({ frame, counts: [3, 8, 3], shape: 'cylinder' });
    expect(applyMirror(l, [l.index(0, 3, 1)], 1)).toEqual([]);
    expect(applyMirror(l, [l.index(2, 0, 1), l.index(2, 4, 1)], 1)).toEqual([]);
    expect(applyMirror(l, [l.index(2, 1, 1)], 1)).toEqual([l.index(2, 7, 1)]);
  });
});
