import type { Lattice } from '../lattice.js';
import { collapsedGroups } from '../shape/tiedRings.js';
import type { FreeSet } from './freeSet.js';

/**
 * Merges a cylinder's or sphere's tied groups (tiedRings.ts: the points that sit on one point at rest,
 * whose displacements the lattice replaces by their mean) into one unknown each, in the place of the
 * group's first free member. Why one unknown, not one per point: the group is one point of the rest
 * lattice, so the minimum-norm solve counts its move once (per-point unknowns would count it n_θ times,
 * making the axis or pole n_θ times stiffer than its neighbours and the answer depend on n_θ), and
 * every member gets the same change, so points tied before the solve stay tied. Its column of B is the
 * sum of its members' (moving them all by δ moves a surface point by Σ_q B_q·δ). A group is free when
 * any member is (the editor draws them as one point), with the largest weight among its free members.
 * A box, or a shape without tied groups, comes back unchanged.
 */
export function tieFreeSet(lattice: Lattice, set: FreeSet): FreeSet {
  if (lattice.shape.kind === 'box') return set;
  const groups = collapsedGroups(lattice.shape, lattice.counts);
  if (groups.length === 0) return set;
  const groupOf = new Int32Array(lattice.count).fill(-1);
  groups.forEach((g, id) => { for (const q of g) groupOf[q] = id; });
  const slot = new Int32Array(groups.length).fill(-1);
  const indices: number[] = [], weights: number[] = [], members: Int32Array[] = [];
  for (let f = 0; f < set.indices.length; f++) {
    const q = set.indices[f], g = groupOf[q], w = set.sqrtWeight[f];
    if (g < 0) { indices.push(q); weights.push(w); members.push(Int32Array.of(q)); continue; }
    if (slot[g] >= 0) { weights[slot[g]] = Math.max(weights[slot[g]], w); continue; }
    slot[g] = indices.length;
    indices.push(groups[g][0]); weights.push(w); members.push(Int32Array.from(groups[g]));
  }
  return { indices: Int32Array.from(indices), sqrtWeight: Float64Array.from(weights), box: null, members };
}

/** g (3 per control point) → each tied unknown's slot (its first member) holds the sum over its members: ∂/∂δ of the group's common move. */
export function sumOverMembers(free: FreeSet, g: Float64Array): void {
  const members = free.members;
  if (!members) return;
  for (let f = 0; f < members.length; f++) {
    const list = members[f], q0 = 3 * list[0];
    for (let e = 1; e < list.length; e++) { const q = 3 * list[e]; g[q0] += g[q]; g[q0 + 1] += g[q + 1]; g[q0 + 2] += g[q + 2]; }
  }
}

/** D (3 per control point, set at each unknown's first member) → the same change on every member. */
export function copyToMembers(free: FreeSet, D: Float64Array): void {
  const members = free.members;
  if (!members) return;
  for (let f = 0; f < members.length; f++) {
    const list = members[f], q0 = 3 * list[0];
    for (let e = 1; e < list.length; e++) { const q = 3 * list[e]; D[q] = D[q0]; D[q + 1] = D[q0 + 1]; D[q + 2] = D[q0 + 2]; }
  }
}
