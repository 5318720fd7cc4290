// fitLattice and the frame's degeneracy test are relative: a model is as fittable at 1e-150 or
// 1e300 as at 1, and a flat or coincident one is refused at every scale.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fitLattice, Lattice } from '../../src/core/index.js';

const TETRAHEDRON = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];

describe('fit at any finite scale', () => {
  for (const scale of [1e-300, 1e-150, 1e-20, 1, 1e20, 1e150, 1e300]) {
    for (const oriented of [false, true]) {
      it(`fits a tetrahedron at ${scale}${oriented ? ' (oriented)' : ''}, and the rest lattice maps its points to themselves`, () => {
        const points = TETRAHEDRON.map((x) => x * scale);
        const lattice = fitLattice(points, { oriented });
        const inside: [number, number, number] = [0.2 * scale, 0.3 * scale, 0.1 * scale];
        const moved = lattice.evaluate(inside);
        for (let c = 0; c < 3; c++) expect(moved[c] / scale).toBeCloseTo(inside[c] / scale, 9);
        for (const axis of lattice.frame.axes) expect(Math.hypot(...axis) / scale).toBeGreaterThan(0.5);
      });
    }
  }

  it('the same shape is accepted or refused the same way at every scale (property)', () => {
    fc.assert(fc.property(fc.integer({ min: -290, max: 290 }), fc.boolean(), (exponent, flat) => {
      const scale = 10 ** exponent;
      const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[scale, 0, 0], [0, scale, 0], [0, flat ? 0 : scale, flat ? 0 : scale]] as [[number, number, number], [number, number, number], [number, number, number]] };
      const build = (): Lattice => new Lattice({ frame, counts: [2, 2, 2] });
      if (flat) expect(build).toThrow(/degenerate|zero length/);
      else expect(build().count).toBe(8);
    }));
  });

  it('still refuses a model whose vertices all coincide, and frames with parallel axes', () => {
    expect(() => fitLattice([1e-300, 1e-300, 1e-300, 1e-300, 1e-300, 1e-300])).toThrow('all vertices coincide');
    expect(() => new Lattice({ frame: { origin: [0, 0, 0], axes: [[1e150, 0, 0], [2e150, 0, 0], [0, 0, 1e150]] }, counts: [2, 2, 2] })).toThrow('degenerate');
  });

  it('refuses, with a message, a model whose padded box float64 cannot hold', () => {
    expect(() => fitLattice([-1.7e308, 0, 0, 1.7e308, 1, 1])).toThrow('more than float64 can hold');
  });
});
