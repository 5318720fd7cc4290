import type { Vec3 } from '../../core/index.js';

type Counts = readonly [number, number, number];

/** Selected control point indices, with change notification. */
export class Selection {
  private readonly items = new Set<number>();
  private readonly listeners = new Set<() => void>();

  get size(): number {
    return this.items.size;
  }

  has(i: number): boolean {
    return this.items.has(i);
  }

  /** Sorted indices. */
  toArray(): number[] {
    return [...this.items].sort((a, b) => a - b);
  }

  set(indices: Iterable<number>): void {
    this.items.clear();
    for (const i of indices) this.items.add(i);
    this.emit();
  }

  add(indices: Iterable<number>): void {
    for (const i of indices) this.items.add(i);
    this.emit();
  }

  toggle(i: number): void {
    if (this.items.has(i)) this.items.delete(i);
    else this.items.add(i);
    this.emit();
  }

  clear(): void {
    if (this.items.size === 0) return;
    this.items.clear();
    this.emit();
  }

  /** Drops indices >= count (after a resolution change). */
  clamp(count: number): void {
    let changed = false;
    for (const i of this.items) if (i >= count) { this.items.delete(i); changed = true; }
    if (changed) this.emit();
  }

  onChange(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private emit(): void {
    for (const fn of this.listeners) fn();
  }
}

export function flatIndex(counts: Counts, i: number, j: number, k: number): number {
  return (i * counts[1] + j) * counts[2] + k;
}

export function ijkOf(counts: Counts, index: number): Vec3 {
  const k = index % counts[2];
  const j = Math.floor(index / counts[2]) % counts[1];
  const i = Math.floor(index / (counts[1] * counts[2]));
  return [i, j, k];
}

/** All points with the same lattice coordinate on `axis` as `index` (the plane i = const, j = const or k = const). */
export function planeIndices(counts: Counts, index: number, axis: 0 | 1 | 2): number[] {
  const fixed = ijkOf(counts, index)[axis];
  const out: number[] = [];
  const n = counts[0] * counts[1] * counts[2];
  for (let p = 0; p < n; p++) if (ijkOf(counts, p)[axis] === fixed) out.push(p);
  return out;
}

/** All points on the lattice line through `index` running along `axis` (the other two coordinates fixed). */
export function rowIndices(counts: Counts, index: number, axis: 0 | 1 | 2): number[] {
  const ijk = ijkOf(counts, index);
  const out: number[] = [];
  for (let t = 0; t < counts[axis]; t++) {
    const c: Vec3 = [...ijk];
    c[axis] = t;
    out.push(flatIndex(counts, c[0], c[1], c[2]));
  }
  return out;
}

/** The counterpart of `index` mirrored across the lattice's middle plane on `axis` (i <-> n-1-i). */
export function mirrorIndex(counts: Counts, index: number, axis: 0 | 1 | 2): number {
  const c = ijkOf(counts, index);
  c[axis] = counts[axis] - 1 - c[axis];
  return flatIndex(counts, c[0], c[1], c[2]);
}

export interface ScreenRect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * Indices whose projected screen position lies inside the rectangle (any corner order).
 * `screen` holds 3 numbers per point: x, y (CSS px) and a visibility flag (1 = in front of the camera).
 */
export function pointsInRect(screen: ArrayLike<number>, rect: ScreenRect): number[] {
  const xa = Math.min(rect.x0, rect.x1);
  const xb = Math.max(rect.x0, rect.x1);
  const ya = Math.min(rect.y0, rect.y1);
  const yb = Math.max(rect.y0, rect.y1);
  const out: number[] = [];
  const n = Math.floor(screen.length / 3);
  for (let i = 0; i < n; i++) {
    const x = screen[3 * i]!;
    const y = screen[3 * i + 1]!;
    if (screen[3 * i + 2]! > 0 && x >= xa && x <= xb && y >= ya && y <= yb) out.push(i);
  }
  return out;
}

/** The nearest visible point to (x, y) within `tolerance` px, or -1. Ties go to the lower index. */
export function nearestPoint(screen: ArrayLike<number>, x: number, y: number, tolerance: number): number {
  let best = -1;
  let bestD = tolerance * tolerance;
  const n = Math.floor(screen.length / 3);
  for (let i = 0; i < n; i++) {
    if (!(screen[3 * i + 2]! > 0)) continue;
    const dx = screen[3 * i]! - x;
    const dy = screen[3 * i + 1]! - y;
    const d = dx * dx + dy * dy;
    if (d <= bestD && (best < 0 || d < bestD)) {
      best = i;
      bestD = d;
    }
  }
  return best;
}

/** Every point on the rows (along `axis`) or planes (fixed `axis` coordinate) through the given points. */
export function rowsOrPlanesThrough(counts: Counts, indices: readonly number[], kind: 'row' | 'plane', axis: 0 | 1 | 2): number[] {
  const out = new Set<number>();
  const through = kind === 'row' ? rowIndices : planeIndices;
  for (const i of indices) for (const j of through(counts, i, axis)) out.add(j);
  return [...out];
}
