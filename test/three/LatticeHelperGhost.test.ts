import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { Lattice, type Frame } from '../../src/core/index.js';
import { LatticeHelper } from '../../src/three/LatticeHelper.js';

const ghostOf = (h: LatticeHelper) => Array.from((h.ghost.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array);
const pointsOf = (h: LatticeHelper) => Array.from((h.points.geometry.getAttribute('position') as THREE.BufferAttribute).array as Float32Array);
const restOf = (l: Lattice) => Array.from({ length: l.count }, (_, i) => l.restPoint(i)).flat().map(Math.fround);

describe('LatticeHelper ghost (the rest lattice)', () => {
  it('follows the frame across updates of the same counts, and stays put while points move', () => {
    const helper = new LatticeHelper();
    const a: Frame = { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };
    const b: Frame = { origin: [0.5, -1, 2], axes: [[2, 0, 0], [0, 1, 1], [0, -1, 1]] };
    const first = new Lattice({ counts: [3, 2, 2], frame: a });
    helper.update(first);
    expect(ghostOf(helper)).toEqual(restOf(first));

    // a drag step: points move, the ghost keeps the rest grid, the points follow
    first.setPoint(5, [9, 8, 7]);
    helper.update(first);
    expect(ghostOf(helper)).toEqual(restOf(first));
    expect(pointsOf(helper).slice(15, 18)).toEqual([9, 8, 7]);

    // a new lattice of the same counts on another frame (a rest-lattice edit, a re-fit): the ghost moves
    const second = new Lattice({ counts: [3, 2, 2], frame: b });
    helper.update(second);
    expect(ghostOf(helper)).toEqual(restOf(second));
    expect(ghostOf(helper)).not.toEqual(restOf(first));

    // back to the first frame; then new counts rebuild the buffers and rewrite the ghost
    helper.update(first);
    expect(ghostOf(helper)).toEqual(restOf(first));
    const third = new Lattice({ counts: [2, 2, 2], frame: a });
    helper.update(third);
    expect(ghostOf(helper)).toEqual(restOf(third));
    helper.dispose();
  });
});
