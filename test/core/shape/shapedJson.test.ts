import { describe, expect, it } from 'vitest';
import { Lattice, parseLattice, parseLatticeFile, stringifyLattice, stringifyLatticeFile } from '../../../src/core/index.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';
import { rng } from '../helpers.js';
import { CYLINDERS, describeSpec, randomShaped, SPHERES } from './shapeHelpers.js';

describe('lattice JSON with a shape', () => {
  for (const spec of [...CYLINDERS, ...SPHERES]) {
    it(`${describeSpec(spec)}: stringify then parse gives back the same lattice (shape, points, bits)`, () => {
      const l = randomShaped(rng(91), { ...spec, outside: 'extend' });
      const back = parseLattice(stringifyLattice(l), 'shaped.json');
      expect(back.shape).toEqual(l.shape);
      expect(back.basis).toEqual(l.basis);
      expect([...back.points]).toEqual([...l.points]);
      expect(stringifyLattice(back)).toBe(stringifyLattice(l));
      const X: [number, number, number] = [l.frame.origin[0] + 0.3, l.frame.origin[1] + 0.2, l.frame.origin[2] + 0.4];
      expect(back.evaluate(X)).toEqual(l.evaluate(X));
    });
  }

  it('a full turn is written without a span; a partial span in radians; a box has no shape field', () => {
    const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };
    expect(JSON.parse(stringifyLattice(new Lattice({ frame, counts: [3, 4, 3], shape: 'cylinder' }))).shape).toEqual({ kind: 'cylinder', inner: 0 });
    expect(JSON.parse(stringifyLattice(new Lattice({ frame, counts: [3, 4, 3], shape: { kind: 'cylinder', inner: 0.25, span: 2 } }))).shape).toEqual({ kind: 'cylinder', inner: 0.25, span: 2 });
    expect(JSON.parse(stringifyLattice(new Lattice({ frame, counts: [3, 4, 3], shape: 'sphere' }))).shape).toEqual({ kind: 'sphere', inner: 0 });
    const box = stringifyLattice(new Lattice({ frame, counts: [3, 3, 3] }));
    expect(box).not.toContain('shape');
    // an old file (no shape field) and a box written as one read as the same box
    expect(parseLattice(box).shape).toEqual({ kind: 'box' });
    expect(stringifyLattice(parseLattice(box.replace('"outside": "keep",', '"outside": "keep",\n  "shape": { "kind": "box" },')))).toBe(box);
  });

  it('refuses an unknown shape or a bad inner radius, naming the file and field', () => {
    const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };
    const text = stringifyLattice(new Lattice({ frame, counts: [3, 4, 3], shape: 'cylinder' }));
    expect(ffdErrorMessage(() => parseLattice(text.replace('"kind": "cylinder"', '"kind": "torus"'), 'a.json'))).toBe('a.json: shape: unknown shape "torus" (expected "box", "cylinder", "sphere")');
    expect(ffdErrorMessage(() => parseLattice(text.replace('"inner": 0', '"inner": -1'), 'a.json'))).toMatch(/^a\.json: shape\.inner: expected .*got -1$/);
    expect(ffdErrorMessage(() => parseLattice(text.replace(/"shape": \{[^}]*\}/, '"shape": 3'), 'a.json'))).toMatch(/^a\.json: shape: expected/);
  });

  it('a .prm refuses a cylinder or sphere, naming the shape it would lose', () => {
    const l = randomShaped(rng(92), { shape: 'cylinder', counts: [4, 8, 4], basis: ['bernstein', 'bspline', 'bernstein'] });
    expect(ffdErrorMessage(() => stringifyLatticeFile('out.prm', l))).toMatch(/^a PyGeM \.prm cannot hold this lattice: it would lose its cylinder shape \(its control points sit on rings; a PyGeM lattice is a box\), its basis \(bspline on y/);
    expect(parseLatticeFile('x.json', stringifyLatticeFile('x.json', l)).shape).toEqual(l.shape);
  });
});
