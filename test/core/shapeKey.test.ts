import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, shapeKey, type Frame } from '../../src/core/index.js';
import { latticeStructureKey } from '../../src/three/index.js';

const frame: Frame = { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 2, 0], [0, 0, 3]] };

describe('shapeKey', () => {
  it('ignores the control points and changes with frame, counts, bases and outside mode', () => {
    const l = new Lattice({ frame, counts: [3, 4, 5] });
    const key = shapeKey(l);
    const moved = l.clone();
    moved.setPoint(7, [9, 9, 9]);
    expect(shapeKey(moved)).toBe(key);
    expect(shapeKey(l.with({ counts: [3, 4, 6] }))).not.toBe(key);
    expect(shapeKey(l.with({ basis: ['bernstein', 'bspline', 'bernstein'] }))).not.toBe(key);
    expect(shapeKey(l.with({ outside: 'extend' }))).not.toBe(key);
    expect(shapeKey(l.with({ frame: { origin: [0, 0, 1e-9], axes: frame.axes } }))).not.toBe(key);
  });

  it('is what FfdBinding.fits compares and what latticework/three calls latticeStructureKey', () => {
    const l = new Lattice({ frame, counts: [3, 3, 3] });
    const b = FfdBinding.bind(l, [0.5, 0.5, 0.5]);
    expect(b.fits(l.clone())).toBe(true);
    expect(b.fits(l.with({ outside: 'extend' }))).toBe(false);
    expect(latticeStructureKey(l)).toBe(shapeKey(l));
  });
});
