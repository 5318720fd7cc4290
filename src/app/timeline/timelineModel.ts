// Pure timeline maths (no DOM, no three.js): frame snapping, the play range and looping, what an edit
// does to the animation, and the strip's time <-> x mapping.
import { keyIndexAt, type LatticeAnimation } from '../../core/index.js';

/** The default frame rate of a new animation (Blender's film default). */
export const DEFAULT_FPS = 24;

/** `t` on the nearest frame of `fps` (never before 0). */
export function snapToFrame(t: number, fps: number): number {
  return Math.max(0, Math.round(t * fps) / fps);
}

/** One frame before or after `t` (from the nearest frame), never before 0. */
export function stepFrame(t: number, fps: number, direction: -1 | 1): number {
  return Math.max(0, (Math.round(t * fps) + direction) / fps);
}

/** The looped range: first to last key, or null when the keys span no time (nothing to play). */
export function playRange(animation: LatticeAnimation | null): [number, number] | null {
  if (!animation || animation.keys.length < 2) return null;
  return [animation.keys[0]!.time, animation.keys[animation.keys.length - 1]!.time];
}

/** The looped range over several animations (the scene's lattices): earliest first key to latest last key. */
export function playRangeOf(animations: readonly LatticeAnimation[]): [number, number] | null {
  let range: [number, number] | null = null;
  for (const a of animations) {
    const r = playRange(a);
    if (r) range = range ? [Math.min(range[0], r[0]), Math.max(range[1], r[1])] : r;
  }
  return range;
}

/** `t` advanced by `dt` seconds, wrapped into [start, end) (play with loop). */
export function advance(t: number, dt: number, range: readonly [number, number]): number {
  const [start, end] = range;
  const span = end - start;
  if (!(span > 0)) return start;
  const next = t + dt;
  if (next >= start && next < end) return next;
  return start + ((((next - start) % span) + span) % span);
}

/**
 * What an edit of the live lattice does at time `t` (Blender's rule):
 * - `none`: no animation yet, the edit is just the lattice;
 * - `key`: the playhead is on a key: the edit is that key's pose;
 * - `autokey`: between keys with auto-key on: a key is inserted (or updated) at the playhead;
 * - `unkeyed`: between keys with auto-key off: shown, not keyed; the next scrub or play replaces it.
 */
export type EditDisposition = 'none' | 'key' | 'autokey' | 'unkeyed';

export function editDisposition(animation: LatticeAnimation | null, t: number, autoKey: boolean): EditDisposition {
  if (!animation) return 'none';
  if (keyIndexAt(animation, t) >= 0) return 'key';
  return autoKey ? 'autokey' : 'unkeyed';
}

/** The strip's visible end time: at least 2 s, a second past the last key and the playhead. */
export function trackEnd(animation: LatticeAnimation | null, t: number): number {
  const last = animation ? animation.keys[animation.keys.length - 1]!.time : 0;
  return Math.max(2, Math.ceil(Math.max(last, t) + 1));
}

/** Time at x (px from the track's left edge) on a track `width` px wide showing [0, end]. */
export function xToTime(x: number, width: number, end: number): number {
  return Math.max(0, Math.min(end, (x / Math.max(1, width)) * end));
}

export function timeToX(t: number, width: number, end: number): number {
  return (t / end) * width;
}
