import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, shapeKey } from '../../../src/core/index.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';

const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 2]] as [[number, number, number], [number, number, number], [number, number, number]] };

describe('lattice shape options', () => {
  it('a box stays the default: shape, key and rest grid as before', () => {
    const a = new Lattice({ frame, counts: [3, 3, 3] });
    const b = new Lattice({ frame, counts: [3, 3, 3], shape: 'box' });
    expect(a.shape).toEqual({ kind: 'box' });
    expect(shapeKey(a)).toBe(JSON.stringify([frame.origin, frame.axes, [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep']));
    expect([...b.points]).toEqual([...a.points]);
  });

  it('a full turn makes the angular axis the periodic B-spline when the basis is omitted or one name', () => {
    expect(new Lattice({ frame, counts: [4, 8, 4], shape: 'cylinder' }).basis).toEqual(['bernstein', 'bspline', 'bernstein']);
    expect(new Lattice({ frame, counts: [4, 8, 4], shape: 'sphere', basis: 'linear' }).basis).toEqual(['linear', 'bspline', 'linear']);
    expect(new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'cylinder', span: 1 }, basis: 'linear' }).basis).toEqual(['linear', 'linear', 'linear']);
  });

  it('refuses what it cannot evaluate continuously, naming the field', () => {
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: 'cone' as never }))).toBe('shape: unknown shape "cone" (expected "box", "cylinder", "sphere")');
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'cylinder', inner: 1 } }))).toMatch(/^shape\.inner: expected .* \[0, 1\), got 1$/);
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'cylinder', span: 7 } }))).toMatch(/^shape\.span: expected an angle in radians in \(0, 2π\], got 7$/);
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'sphere', span: 1 } }))).toMatch(/^shape\.span: a sphere/);
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 2, 4], shape: 'cylinder' }))).toBe('counts: a full turn needs at least 3 points around, got 2');
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: 'cylinder', basis: ['bernstein', 'linear', 'bernstein'] }))).toMatch(/^basis\[1\]: a full turn's angular axis is the periodic B-spline/);
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: 'cylinder', basis: 'bspline' }))).toMatch(/^basis\[0\]: a solid cylinder's radial axis must pass through its axis ring/);
    expect(ffdErrorMessage(() => new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'sphere', inner: 0.5 }, basis: 'bspline' }))).toMatch(/^basis\[2\]: a sphere's polar axis/);
    // a hollow cylinder's radial axis may be the B-spline: no ring collapses
    expect(new Lattice({ frame, counts: [4, 8, 4], shape: { kind: 'cylinder', inner: 0.5 }, basis: 'bspline' }).basis).toEqual(['bspline', 'bspline', 'bspline']);
  });

  it('the shape is part of the binding key: a binding to a box does not fit a cylinder of the same frame', () => {
    const box = new Lattice({ frame, counts: [4, 8, 4], basis: ['bernstein', 'bspline', 'bernstein'] });
    const cyl = new Lattice({ frame, counts: [4, 8, 4], shape: 'cylinder' });
    const binding = FfdBinding.bind(box, new Float64Array([0.1, 0.2, 0.3]));
    expect(binding.fits(cyl)).toBe(false);
    expect(binding.fits(box.clone())).toBe(true);
    expect(cyl.clone().shape).toEqual(cyl.shape);
    expect(cyl.with({ outside: 'extend' }).shape).toEqual(cyl.shape);
  });

  it('isRest reads the points themselves, not the tied means', () => {
    const cyl = new Lattice({ frame, counts: [3, 4, 3], shape: 'cylinder' });
    const a = cyl.index(0, 0, 1), b = cyl.index(0, 2, 1);
    const pa = cyl.getPoint(a), pb = cyl.getPoint(b);
    cyl.setPoint(a, [pa[0] + 1, pa[1], pa[2]]);
    cyl.setPoint(b, [pb[0] - 1, pb[1], pb[2]]);
    expect(cyl.isRest()).toBe(false);
    expect(cyl.displacements().every((d) => d === 0)).toBe(true);
  });
});
