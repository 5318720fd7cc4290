import { Lattice, type BasisKind, type Frame, type OutsideMode, type Vec3 } from '../../src/core/index.js';
import type { PlainLattice } from './reference.js';

/** Deterministic PRNG so failures reproduce. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A skewed, rotated parallelepiped (not axis-aligned) so tests cover the general frame. */
export function skewedFrame(random: () => number): Frame {
  const r = () => random() * 2 - 1;
  const S: Vec3 = [1.5 + random(), 0.3 * r(), 0.3 * r()];
  const T: Vec3 = [0.3 * r(), 1.2 + random(), 0.3 * r()];
  const U: Vec3 = [0.3 * r(), 0.3 * r(), 0.8 + random()];
  return { origin: [r(), r(), r()], axes: [S, T, U] };
}

export function randomLattice(random: () => number, counts: Vec3, basis: [BasisKind, BasisKind, BasisKind], outside: OutsideMode, amount = 0.2): Lattice {
  const l = new Lattice({ frame: skewedFrame(random), counts, basis, outside });
  for (let q = 0; q < l.count; q++) {
    const p = l.getPoint(q);
    l.setPoint(q, [p[0] + amount * (random() * 2 - 1), p[1] + amount * (random() * 2 - 1), p[2] + amount * (random() * 2 - 1)]);
  }
  return l;
}

export function plain(l: Lattice): PlainLattice {
  return { origin: l.frame.origin, axes: l.frame.axes, counts: l.counts, basis: l.basis, outside: l.outside, points: l.points };
}

/** Points spread over the box and up to `margin` (local units) outside it. */
export function pointsAround(l: Lattice, random: () => number, n: number, margin = 0.5): Float64Array {
  const out = new Float64Array(3 * n);
  const [S, T, U] = l.frame.axes;
  const o = l.frame.origin;
  for (let p = 0; p < n; p++) {
    const s = -margin + random() * (1 + 2 * margin), t = -margin + random() * (1 + 2 * margin), u = -margin + random() * (1 + 2 * margin);
    for (let d = 0; d < 3; d++) out[3 * p + d] = o[d] + s * S[d] + t * T[d] + u * U[d];
  }
  return out;
}

export const ALL_BASES: BasisKind[] = ['bernstein', 'bspline', 'linear', 'catmull-rom'];

export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}
