// Held-out PyGeM cases: boxes rotated about every axis (y near and at ±90°, angles past 180°), a
// mirrored box (negative length), non-cubic grids, sparse weights; and points inside and outside each box.
import type { Vec3 } from '../../../src/core/index.js';
import { rng as random } from '../helpers.js';
import { pygemRotation, type PrmRow, type PygemParams } from './pygemReference.js';


/** About a third of the control points get a weight per axis, rounded to 6 decimals as people type them. */
function sparseMu(n: Vec3, seed: number): [PrmRow[], PrmRow[], PrmRow[]] {
  const rnd = random(seed);
  return [0, 1, 2].map(() => {
    const rows: PrmRow[] = [];
    for (let i = 0; i < n[0]; i++) for (let j = 0; j < n[1]; j++) for (let k = 0; k < n[2]; k++) {
      if (rnd() < 0.35) rows.push([i, j, k, Math.round((rnd() - 0.5) * 0.6e6) / 1e6]);
    }
    return rows;
  }) as [PrmRow[], PrmRow[], PrmRow[]];
}

export const PYGEM_CASES: { name: string; params: PygemParams }[] = [
  { name: 'iges-dataset', params: { n: [2, 2, 2], length: [2200, 2200, 5100], origin: [-1100, -1100, 5000], angles: [0, 0, 0],
    mu: [[[1, 1, 1, 0.3]], [[1, 1, 1, 0.4]], [[0, 0, 1, 0.5], [0, 1, 1, 0.5], [1, 0, 1, 0.2], [1, 1, 1, 0.2]]] } },
  { name: 'rotated-xyz', params: { n: [3, 4, 2], length: [2, 1.5, 3], origin: [0.5, -1, 2], angles: [30, -20, 45], mu: sparseMu([3, 4, 2], 1) } },
  { name: 'near-gimbal', params: { n: [4, 4, 4], length: [1, 1, 1], origin: [0, 0, 0], angles: [10, 89.9999, -35], mu: sparseMu([4, 4, 4], 2) } },
  { name: 'gimbal-minus-90', params: { n: [2, 3, 2], length: [0.3, 0.2, 0.5], origin: [10, 20, -5], angles: [25, -90, 60], mu: sparseMu([2, 3, 2], 3) } },
  { name: 'past-180', params: { n: [5, 2, 3], length: [4, 0.5, 1], origin: [-3, 1, 0], angles: [200, 135, -170], mu: sparseMu([5, 2, 3], 4) } },
  { name: 'mirrored', params: { n: [3, 3, 3], length: [-1.5, 2, 0.8], origin: [1, 1, 1], angles: [0, 0, 90], mu: sparseMu([3, 3, 3], 5) } },
];

/** World points at local coordinates well inside the box and well outside it (away from PyGeM's closed faces). */
export function casePoints(params: PygemParams, seed: number): { inside: Vec3[]; outside: Vec3[] } {
  const rnd = random(seed);
  const r = pygemRotation(params.angles);
  const world = (s: number[]): Vec3 => [0, 1, 2].map((c) => params.origin[c] + r[c][0] * params.length[0] * s[0] + r[c][1] * params.length[1] * s[1] + r[c][2] * params.length[2] * s[2]) as Vec3;
  const inside = Array.from({ length: 40 }, () => world([0, 1, 2].map(() => 0.001 + 0.998 * rnd())));
  const outside = Array.from({ length: 10 }, (_, q) => world([0, 1, 2].map((a) => (a === q % 3 ? (rnd() < 0.5 ? -0.01 - rnd() : 1.01 + rnd()) : rnd()))));
  return { inside, outside };
}
