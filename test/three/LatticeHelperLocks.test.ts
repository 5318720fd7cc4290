import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { Lattice } from '../../src/core/index.js';
import { LatticeHelper } from '../../src/three/LatticeHelper.js';

describe('LatticeHelper locks', () => {
  it('draws points with a locked axis in the locked colour, selected locked points in a mix, others unchanged', () => {
    const helper = new LatticeHelper({ point: 0xffffff, selected: 0xff0000, locked: 0x0000ff, hover: 0x00ff00 });
    helper.update(new Lattice({ counts: [2, 2, 2], frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] } }));
    const locks = new Uint8Array(8);
    locks[1] = 1;
    locks[2] = 4;
    helper.setHighlight([2]);
    helper.setLocks(locks);
    const col = helper.points.geometry.getAttribute('color') as THREE.BufferAttribute;
    const rgb = (i: number) => [col.getX(i), col.getY(i), col.getZ(i)];
    expect(rgb(0)).toEqual([1, 1, 1]);
    expect(rgb(1)).toEqual([0, 0, 1]);
    const mixed = rgb(2);
    expect(mixed[0]).toBeGreaterThan(0);
    expect(mixed[2]).toBeGreaterThan(0); // neither plain selected nor plain locked
    helper.setLocks(null);
    expect(rgb(1)).toEqual([1, 1, 1]);
    helper.dispose();
  });
});
