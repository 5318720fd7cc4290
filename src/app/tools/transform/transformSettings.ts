import type { Frame, Lattice, Vec3 } from '../../../core/index.js';
import { centroid } from '../../shared/latticeEdits.js';
import type { FalloffShape } from '../../pointEdit/falloff.js';

/** Where rotate and scale pivot (Blender's pivot point menu, less "active element" and "bounding box"). */
export const PIVOT_MODES = ['median', 'individual', 'cursor'] as const;
export type PivotMode = (typeof PIVOT_MODES)[number];
export type Orientation = 'world' | 'local';

/** How transforms behave: not part of the document nor undo steps (Blender's tool settings); autosaved (toolSettings.ts). */
export interface TransformSettings {
  /** Proportional editing (soft selection), Blender's O. */
  proportional: boolean;
  falloff: FalloffShape;
  /** Falloff radius in world units (rest space); 0 means "not set yet": a third of the lattice's size. */
  radius: number;
  pivot: PivotMode;
  /** Gizmo orientation (the modal constraints pick world or local with X vs X X). */
  orientation: Orientation;
}

export const DEFAULT_TRANSFORM: TransformSettings = {
  proportional: false, falloff: 'smooth', radius: 0, pivot: 'median', orientation: 'world',
};

/** The lattice's size: its longest frame axis. */
export function latticeSize(frame: Frame): number {
  return Math.max(...frame.axes.map((a) => Math.hypot(a[0], a[1], a[2])));
}

/** The radius to use: the set one, or a third of the lattice's size when unset. */
export function effectiveRadius(settings: TransformSettings, frame: Frame): number {
  return settings.radius > 0 ? settings.radius : latticeSize(frame) / 3;
}

/**
 * The pivot for a transform of `selection`: the median (centroid), the 3D cursor, or (individual) the
 * median with each point then transformed about itself. Null for an empty selection.
 */
export function pivotFor(mode: PivotMode, lattice: Lattice, selection: readonly number[], cursor: Vec3): { point: Vec3; individual: boolean } | null {
  const c = centroid(lattice, selection);
  if (!c) return null;
  if (mode === 'cursor') return { point: [...cursor], individual: false };
  return { point: c, individual: mode === 'individual' };
}

/** Unit lattice-local axes (world). A degenerate axis falls back to the world axis. */
export function unitAxes(frame: Frame): [Vec3, Vec3, Vec3] {
  return frame.axes.map((a, k) => {
    const l = Math.hypot(a[0], a[1], a[2]);
    if (!(l > 0)) return [k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0];
    return [a[0] / l, a[1] / l, a[2] / l];
  }) as [Vec3, Vec3, Vec3];
}
