import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BASIS_KINDS, Lattice, localCoordinates, type BasisKind } from '../../../src/core/index.js';
import { InfluenceOverlay, pointWeights } from '../../../src/app/overlays/influence.js';

const FRAME = { origin: [-1, 0, 0.5] as [number, number, number], axes: [[2, 0, 0], [0, 1.5, 0.2], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };

/** Slow reference: displace only point `index` by e_x; how far a position moves is its weight. */
function referenceWeight(lattice: Lattice, index: number, p: [number, number, number]): number {
  const moved = lattice.clone();
  const q = moved.getPoint(index);
  moved.setPoint(index, [q[0] + 1, q[1], q[2]]);
  return moved.evaluate(p)[0] - lattice.evaluate(p)[0];
}

const point = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }));

describe('pointWeights', () => {
  it('matches the displacement of a one-point edit (any basis), and the weights sum to 1', () => {
    fc.assert(fc.property(fc.constantFrom(...BASIS_KINDS), fc.constantFrom<[number, number, number]>([4, 4, 4], [2, 3, 5], [6, 4, 3]), point, (basis: BasisKind, counts, [s, t, u]) => {
      const lattice = new Lattice({ frame: FRAME, counts, basis });
      const world: [number, number, number] = [
        FRAME.origin[0] + s * 2, FRAME.origin[1] + t * 1.5, FRAME.origin[2] + t * 0.2 + u,
      ];
      const local = localCoordinates(new Float64Array(3), lattice.frame, world);
      let sum = 0;
      for (let i = 0; i < lattice.count; i++) {
        const w = pointWeights(new Float32Array(1), lattice, i, local)[0]!;
        expect(w).toBeCloseTo(referenceWeight(lattice, i, world), 5);
        sum += w;
      }
      expect(sum).toBeCloseTo(1, 5);
    }), { numRuns: 25 });
  });

  it('B-spline is local: a corner point of a 6x6x6 B-spline lattice does not reach the far corner; Bernstein does', () => {
    const far = localCoordinates(new Float64Array(3), FRAME, [FRAME.origin[0] + 1.9, FRAME.origin[1] + 1.4, FRAME.origin[2] + 1.1]);
    const b = new Lattice({ frame: FRAME, counts: [6, 6, 6], basis: 'bspline' });
    const z = new Lattice({ frame: FRAME, counts: [4, 4, 4], basis: 'bernstein' });
    expect(pointWeights(new Float32Array(1), b, 0, far)[0]).toBe(0);
    expect(pointWeights(new Float32Array(1), z, 0, far)[0]).toBeGreaterThan(0);
  });
});

describe('InfluenceOverlay', () => {
  it('draws a dot per influenced vertex at its deformed position, hides for -1', () => {
    const rest = new Float32Array([-0.9, 0.1, 0.6, 0.9, 1.4, 1.6, 0, 0.75, 1]);
    const deformed = rest.map((v) => v + 0.01);
    const overlay = new InfluenceOverlay({ rest: () => rest, deformed: () => deformed });
    const lattice = new Lattice({ frame: FRAME, counts: [4, 4, 4] });
    expect(overlay.show(lattice, 0)).toBeGreaterThan(0);
    expect(overlay.visible).toBe(true);
    const pos = overlay.geometry.getAttribute('position');
    expect(pos.getX(0)).toBeCloseTo(deformed[0]!, 6);
    expect(overlay.show(lattice, -1)).toBe(0);
    expect(overlay.visible).toBe(false);
    overlay.dispose();
  });
});
