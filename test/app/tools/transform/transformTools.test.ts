import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { Lattice } from '../../../../src/core/index.js';
import { latticeQuaternion } from '../../../../src/app/tools/transform/transformTools.js';

describe('latticeQuaternion (the local gizmo orientation)', () => {
  it('turns the world axes onto the lattice frame axes; identity for an axis-aligned frame', () => {
    const aligned = new Lattice({ counts: [2, 2, 2], frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 3, 0], [0, 0, 4]] } });
    expect(latticeQuaternion(aligned).angleTo(new THREE.Quaternion())).toBeCloseTo(0, 12);
    const c = Math.SQRT1_2;
    const turned = new Lattice({ counts: [2, 2, 2], frame: { origin: [0, 0, 0], axes: [[2 * c, 2 * c, 0], [-3 * c, 3 * c, 0], [0, 0, 1]] } });
    const q = latticeQuaternion(turned);
    const x = new THREE.Vector3(1, 0, 0).applyQuaternion(q);
    const y = new THREE.Vector3(0, 1, 0).applyQuaternion(q);
    [c, c, 0].forEach((v, k) => expect(x.getComponent(k)).toBeCloseTo(v, 12));
    [-c, c, 0].forEach((v, k) => expect(y.getComponent(k)).toBeCloseTo(v, 12));
  });
});
