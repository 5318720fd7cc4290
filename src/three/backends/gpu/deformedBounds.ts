import * as THREE from 'three';
import type { AxisBases } from '../../../core/index.js';

/**
 * max Σ|w| of one axis: 1 where the weights are ≥ 0 and sum to 1 (Bernstein, the clamped uniform B-spline,
 * linear); Catmull–Rom's two outer weights go negative and Σ|w| = 1 + f(1−f) ≤ 5/4 (at f = ½).
 */
export function axisOvershoot(kind: AxisBases[number]): number {
  return kind === 'catmull-rom' ? 1.25 : 1;
}

/**
 * Bounds of the deformed points X' = X + D with X in the rest box and D = Σ w d. Because Σ w = 1, D − c =
 * Σ w (d − c) for the centre c of the displacements' box (half-size h), so each component of D lies in
 * c ± K·h with K = Π Σ|w| over the axes (1, or up to 1.25³ with Catmull–Rom). Points the lattice leaves
 * alone (keep mode) have D = 0, which is always included. This holds for every basis, inside and outside
 * the lattice, unlike the control-point hull: with clamped end nodes the B-spline does not reproduce the
 * rest grid near a face, so X' = X − Σ w P⁰ + Σ w P is not a convex combination of the P.
 * A scaled displacement c·D with 0 ≤ c ≤ `reach` (weights × strength, the falloff's φ ≤ 1; points with
 * c ≤ 0 stay at rest) lies between 0 and reach·D, so the range scales by `reach`.
 * Writes the box in root (lattice) space into `out`.
 */
export function deformedBox(out: THREE.Box3, restBox: THREE.Box3, dMin: ArrayLike<number>, dMax: ArrayLike<number>, basis: AxisBases,
  reach = 1): THREE.Box3 {
  const K = axisOvershoot(basis[0]) * axisOvershoot(basis[1]) * axisOvershoot(basis[2]);
  const lo = [0, 0, 0], hi = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    const centre = (dMin[c]! + dMax[c]!) / 2, half = (dMax[c]! - dMin[c]!) / 2;
    lo[c] = reach * Math.min(0, centre - K * half);
    hi[c] = reach * Math.max(0, centre + K * half);
  }
  out.min.set(restBox.min.x + lo[0]!, restBox.min.y + lo[1]!, restBox.min.z + lo[2]!);
  out.max.set(restBox.max.x + hi[0]!, restBox.max.y + hi[1]!, restBox.max.z + hi[2]!);
  return out;
}

/** The rest box of xyz points (root space). */
export function pointsBox(out: THREE.Box3, positions: ArrayLike<number>): THREE.Box3 {
  out.makeEmpty();
  const v = new THREE.Vector3();
  for (let i = 0; i < positions.length; i += 3) out.expandByPoint(v.set(positions[i]!, positions[i + 1]!, positions[i + 2]!));
  return out;
}
