import { describe, expect, it } from 'vitest';
import { fitLattice } from '../../src/core/index.js';
import { LatticeHelper, latticeEdges } from '../../src/three/LatticeHelper.js';

/** Plain reference: every unordered pair of points one step apart on one index axis, j taken mod ny when it wraps. */
function referenceEdges(counts: [number, number, number], wrap: boolean): Set<string> {
  const [nx, ny, nz] = counts;
  const out = new Set<string>();
  const at = (i: number, j: number, k: number) => (i * ny + j) * nz + k;
  const add = (a: number, b: number) => out.add(a < b ? `${a}-${b}` : `${b}-${a}`);
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    if (i + 1 < nx) add(at(i, j, k), at(i + 1, j, k));
    if (j + 1 < ny) add(at(i, j, k), at(i, j + 1, k));
    else if (wrap) add(at(i, j, k), at(i, 0, k));
    if (k + 1 < nz) add(at(i, j, k), at(i, j, k + 1));
  }
  return out;
}

function edgeSet(e: ArrayLike<number>): string[] {
  const out: string[] = [];
  for (let n = 0; n < e.length; n += 2) out.push(e[n]! < e[n + 1]! ? `${e[n]}-${e[n + 1]}` : `${e[n + 1]}-${e[n]}`);
  return out;
}

const points = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 2, 0.5, 0.3, 2]);

describe('LatticeHelper on a shaped lattice', () => {
  it('a full turn draws rings: the last point around joins the first, each edge once', () => {
    const edges = edgeSet(latticeEdges([3, 6, 4], true));
    expect(new Set(edges).size).toBe(edges.length);
    expect(new Set(edges)).toEqual(referenceEdges([3, 6, 4], true));
  });

  it('a cylinder and a sphere draw wrapped rings through the helper; a box at the same counts does not', () => {
    for (const shape of ['cylinder', 'sphere'] as const) {
      const lattice = fitLattice(points, { shape, counts: [3, 8, 4] });
      const h = new LatticeHelper();
      h.update(fitLattice(points, { counts: [3, 8, 4] })); // a box first: the same counts must still rebuild
      expect(new Set(edgeSet(h.lines.geometry.getIndex()!.array))).toEqual(referenceEdges([3, 8, 4], false));
      h.update(lattice);
      expect(new Set(edgeSet(h.lines.geometry.getIndex()!.array))).toEqual(referenceEdges([3, 8, 4], true));
      // the ghost (rest grid) follows the new shape's rest points, the handles sit on the lattice points
      const ghost = h.ghost.geometry.getAttribute('position');
      const pos = h.points.geometry.getAttribute('position');
      for (const q of [0, 5, 37, lattice.count - 1]) {
        const r = lattice.restPoint(q), p = lattice.getPoint(q);
        for (let c = 0; c < 3; c++) {
          expect(ghost.getComponent(q, c)).toBeCloseTo(r[c]!, 5);
          expect(pos.getComponent(q, c)).toBeCloseTo(p[c]!, 5);
        }
      }
      h.dispose();
    }
  });
});
