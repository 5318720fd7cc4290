import type { Vec3 } from '../../core/index.js';

/** Blender's numpad views, in three.js's Y-up world: front looks along -Z, right along -X, top down -Y. */
export const VIEW_NAMES = ['front', 'back', 'right', 'left', 'top', 'bottom'] as const;
export type ViewName = (typeof VIEW_NAMES)[number];

/** Unit offset from the orbit target to the camera for each view. */
export const VIEW_OFFSETS: Readonly<Record<ViewName, Vec3>> = {
  front: [0, 0, 1], back: [0, 0, -1], right: [1, 0, 0], left: [-1, 0, 0], top: [0, 1, 0], bottom: [0, -1, 0],
};

/** Keeps the orbit controls' up (world Y) well defined when looking straight down or up. */
const POLE_NUDGE = 1e-4;

/**
 * Camera position for `view` at `distance` from `target`. Top and bottom are nudged a hair towards +Z
 * so the screen's up is -Z (top) / +Z (bottom), as in Blender, and orbiting stays well defined.
 */
export function viewPosition(view: ViewName, target: Vec3, distance: number): Vec3 {
  const o = VIEW_OFFSETS[view];
  const nudge = view === 'top' ? POLE_NUDGE : view === 'bottom' ? POLE_NUDGE : 0;
  const z = o[2] + nudge;
  const l = Math.hypot(o[0], o[1], z);
  return [target[0] + (o[0] / l) * distance, target[1] + (o[1] / l) * distance, target[2] + (z / l) * distance];
}

/**
 * The orthographic frustum half-height that shows at the target what a perspective camera of `fovDeg`
 * shows at `distance` (the ortho toggle keeps the picture's scale).
 */
export function orthoHalfHeight(fovDeg: number, distance: number): number {
  return distance * Math.tan((fovDeg * Math.PI) / 360);
}
