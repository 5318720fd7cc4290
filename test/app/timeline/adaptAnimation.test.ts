import { describe, expect, it } from 'vitest';
import { createAnimation, Lattice, poseAt, resampleLattice, type Vec3 } from '../../../src/core/index.js';
import { adaptAnimation } from '../../../src/app/timeline/adaptAnimation.js';

const frame = { origin: [0, 0, 0] as Vec3, axes: [[2, 0, 0], [0, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };

function bent(lattice: Lattice, amount: number): Lattice {
  const l = lattice.clone();
  for (let i = 0; i < l.count; i++) {
    const [x, y, z] = l.getPoint(i);
    l.setPoint(i, [x, y + amount * x * x, z]);
  }
  return l;
}

describe('adaptAnimation', () => {
  const rest = new Lattice({ frame, counts: [3, 3, 3], basis: 'bernstein' });
  const a = createAnimation({ lattice: rest, keys: [{ time: 0, points: rest.points }, { time: 1, points: bent(rest, 0.3).points }] });

  it('is the animation itself for the same shape', () => {
    expect(adaptAnimation(a, bent(rest, 0.1))).toBe(a);
  });

  it('resamples every key with the lattice resampling on a count change (exact for Bernstein elevation)', () => {
    const target = resampleLattice(rest, [4, 3, 5]);
    const out = adaptAnimation(a, target);
    expect(out.shape.counts).toEqual([4, 3, 5]);
    expect(out.keys.map((k) => k.time)).toEqual([0, 1]);
    const expected = resampleLattice(poseAt(a, 1), [4, 3, 5]).points;
    out.keys[1]!.points.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 12));
    // the deformation is the same map: a point in the box lands in the same place
    const p: Vec3 = [1.2, 0.4, 0.7];
    const before = poseAt(a, 1).evaluate(p), after = poseAt(out, 1).evaluate(p);
    after.forEach((v, c) => expect(v).toBeCloseTo(before[c]!, 9));
  });

  it('keeps the displacement of every key when the rest frame moves', () => {
    const moved = new Lattice({ frame: { origin: [1, 2, 3], axes: frame.axes }, counts: [3, 3, 3], basis: 'bernstein' });
    const out = adaptAnimation(a, moved);
    expect(out.shape.frame.origin).toEqual([1, 2, 3]);
    for (let e = 0; e < out.keys[1]!.points.length; e++) {
      expect(out.keys[1]!.points[e]! - out.shape.points[e]!).toBeCloseTo(a.keys[1]!.points[e]! - a.shape.points[e]!, 12);
    }
  });
});
