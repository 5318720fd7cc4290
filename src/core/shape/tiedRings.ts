import type { Vec3 } from '../types.js';
import type { LatticeShape } from './latticeShape.js';

/**
 * The groups of control points that sit on one point at rest: a solid cylinder's s = 0 ring at each
 * height (on the axis), a sphere's pole rings (u = 0 and u = 1) at each radius and, for a solid one,
 * its whole s = 0 shell (the centre). Flat indices (i·ny + j)·nz + k.
 */
export function collapsedGroups(shape: LatticeShape, counts: Vec3): number[][] {
  const [nx, ny, nz] = counts, groups: number[][] = [];
  const at = (i: number, j: number, k: number): number => (i * ny + j) * nz + k;
  if (shape.kind === 'cylinder' && shape.inner === 0) {
    for (let k = 0; k < nz; k++) { const g: number[] = []; for (let j = 0; j < ny; j++) g.push(at(0, j, k)); groups.push(g); }
  }
  if (shape.kind === 'sphere') {
    const solid = shape.inner === 0;
    if (solid) { const g: number[] = []; for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) g.push(at(0, j, k)); groups.push(g); }
    for (let i = solid ? 1 : 0; i < nx; i++) for (const k of [0, nz - 1]) {
      const g: number[] = []; for (let j = 0; j < ny; j++) g.push(at(i, j, k)); groups.push(g);
    }
  }
  return groups;
}

/**
 * Ties each collapsed group: every member's displacement becomes the group's mean, so the field on
 * the axis, the centre or a pole is one value whatever the angle of approach (the radial and polar
 * bases interpolate there, latticeShape.ts). The mean is d₀ + Σ(d − d₀)/n, exact when all agree.
 */
export function tieCollapsedRings(groups: readonly number[][], d: Float64Array): void {
  for (const g of groups) {
    const q0 = 3 * g[0];
    for (let c = 0; c < 3; c++) {
      const base = d[q0 + c];
      let sum = 0;
      for (const q of g) sum += d[3 * q + c] - base;
      const mean = base + sum / g.length;
      for (const q of g) d[3 * q + c] = mean;
    }
  }
}
