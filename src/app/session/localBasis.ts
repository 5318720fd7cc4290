import type { Vec3 } from '../../core/index.js';
import type { StructureEdits } from './structureEdits.js';

/** Points per axis "Use B-spline (local)" raises a lattice to. */
const LOCAL_MIN_COUNT = 6;

/** Local control a user can see: B-spline on every axis and at least 6 points per axis (4 B-spline points reach almost everywhere). */
export function useLocalBasis(structure: Pick<StructureEdits, 'setBasis' | 'setCounts'>, counts: () => Vec3): void {
  structure.setBasis('all', 'bspline');
  const c = counts();
  if (c.some((n) => n < LOCAL_MIN_COUNT)) structure.setCounts(c.map((n) => Math.max(n, LOCAL_MIN_COUNT)) as Vec3);
}
