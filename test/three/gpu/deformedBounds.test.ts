import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { AxisBasis, FfdBinding, type BasisKind, type OutsideMode } from '../../../src/core/index.js';
import { axisOvershoot, deformedBox, pointsBox } from '../../../src/three/backends/gpu/deformedBounds.js';
import { ALL_BASES, pointsAround, randomLattice, rng } from '../../core/helpers.js';

describe('deformed bounds', () => {
  it('Σ|w| of an axis never exceeds its overshoot factor (1, or 5/4 for Catmull–Rom, which reaches it)', () => {
    for (const kind of ALL_BASES) {
      const basis = new AxisBasis(kind, 6);
      const idx = new Int32Array(basis.m), w = new Float64Array(basis.m);
      let worst = 0;
      for (let e = 0; e <= 2000; e++) {
        basis.eval(-0.5 + (2 * e) / 2000, idx, w, null);
        worst = Math.max(worst, w.reduce((a, v) => a + Math.abs(v), 0));
      }
      expect(worst).toBeLessThanOrEqual(axisOvershoot(kind) + 1e-12);
      if (kind === 'catmull-rom') expect(worst).toBeGreaterThan(1.249);
    }
  });

  it('hold every deformed point, for every basis and both outside modes, with big random displacements', () => {
    const random = rng(11);
    for (const kind of ALL_BASES) {
      for (const outside of ['keep', 'extend'] as OutsideMode[]) {
        const lattice = randomLattice(random, [4, 5, 3], [kind, kind, kind] as [BasisKind, BasisKind, BasisKind], outside, 0.8);
        const rest = new Float32Array(pointsAround(lattice, random, 3000, 0.6));
        const out = new Float64Array(rest.length);
        FfdBinding.bind(lattice, rest).evaluate(lattice, { positions: out });
        const d = lattice.displacements();
        const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
        for (let q = 0; q < d.length; q += 3) for (let c = 0; c < 3; c++) { min[c] = Math.min(min[c]!, d[q + c]!); max[c] = Math.max(max[c]!, d[q + c]!); }
        const box = deformedBox(new THREE.Box3(), pointsBox(new THREE.Box3(), rest), min, max, lattice.basis);
        const slack = box.clone().expandByScalar(1e-9);
        const v = new THREE.Vector3();
        for (let p = 0; p < out.length; p += 3) expect(slack.containsPoint(v.fromArray(out, p)), `${kind} ${outside} point ${p / 3}`).toBe(true);
      }
    }
  });

  it('is the rest box when nothing moved', () => {
    const rest = new THREE.Box3(new THREE.Vector3(-1, -2, -3), new THREE.Vector3(1, 2, 3));
    const box = deformedBox(new THREE.Box3(), rest, [0, 0, 0], [0, 0, 0], ['catmull-rom', 'bernstein', 'bspline']);
    expect(box.equals(rest)).toBe(true);
  });
});
