// Pure edits of an animation's keys for the editor's timeline: each returns a new animation and
// leaves the old one alone (so undo can keep it), and every result is valid (createAnimation's rules).
import { FfdError } from '../errors.js';
import type { Lattice } from '../lattice.js';
import { createAnimation, INTERPOLATIONS, type AnimationKey, type Interpolation, type LatticeAnimation } from './animation.js';

/** Two key times closer than this are the same key (a float rounding apart, not a frame). */
export const KEY_TIME_EPSILON = 1e-9;

function rebuild(animation: LatticeAnimation, keys: readonly AnimationKey[], changes: { interpolation?: Interpolation; fps?: number } = {}): LatticeAnimation {
  return createAnimation({
    lattice: animation.shape,
    interpolation: changes.interpolation ?? animation.interpolation,
    fps: changes.fps ?? animation.fps,
    keys,
  });
}

function checkShape(animation: LatticeAnimation, pose: Lattice): void {
  const a = animation.shape;
  const same = pose.counts.every((n, i) => n === a.counts[i]) && pose.basis.every((b, i) => b === a.basis[i]) && pose.outside === a.outside
    && JSON.stringify(pose.frame) === JSON.stringify(a.frame) && JSON.stringify(pose.shape) === JSON.stringify(a.shape);
  if (!same) throw new FfdError('pose: the lattice has another frame, counts, basis, outside mode or shape than the animation (resample the animation first)');
}

/** Index of the key at `time` (within KEY_TIME_EPSILON), or −1. */
export function keyIndexAt(animation: LatticeAnimation, time: number): number {
  return animation.keys.findIndex((k) => Math.abs(k.time - time) <= KEY_TIME_EPSILON);
}

/** Sets the key at `time` to `pose` (replacing a key there, keeping its name) or inserts a new key in order. */
export function setKey(animation: LatticeAnimation, time: number, pose: Lattice, name?: string): LatticeAnimation {
  checkShape(animation, pose);
  if (!(time >= 0) || !Number.isFinite(time)) throw new FfdError(`time: expected a finite number of seconds ≥ 0, got ${time}`);
  const at = keyIndexAt(animation, time);
  const keys = [...animation.keys];
  if (at >= 0) {
    const old = keys[at];
    const label = name ?? old.name;
    keys[at] = label === undefined ? { time: old.time, points: pose.points } : { time: old.time, points: pose.points, name: label };
  } else {
    const key: AnimationKey = name === undefined ? { time, points: pose.points } : { time, points: pose.points, name };
    const insertAt = keys.findIndex((k) => k.time > time);
    keys.splice(insertAt < 0 ? keys.length : insertAt, 0, key);
  }
  return rebuild(animation, keys);
}

/** Moves key `index` to `time`; the keys are re-sorted. Landing on another key's time is refused. */
export function moveKey(animation: LatticeAnimation, index: number, time: number): LatticeAnimation {
  const key = keyAt(animation, index);
  if (!(time >= 0) || !Number.isFinite(time)) throw new FfdError(`time: expected a finite number of seconds ≥ 0, got ${time}`);
  const other = keyIndexAt(animation, time);
  if (other >= 0 && other !== index) throw new FfdError(`time: key ${other} is already at ${animation.keys[other].time} s`);
  const keys = animation.keys.filter((_, i) => i !== index);
  const moved = { ...key, time };
  const insertAt = keys.findIndex((k) => k.time > time);
  keys.splice(insertAt < 0 ? keys.length : insertAt, 0, moved);
  return rebuild(animation, keys);
}

/** Removes key `index`; the last key cannot be removed (an animation has at least one). */
export function deleteKey(animation: LatticeAnimation, index: number): LatticeAnimation {
  keyAt(animation, index);
  if (animation.keys.length === 1) throw new FfdError('keys: cannot delete the only key (an animation needs at least one)');
  return rebuild(animation, animation.keys.filter((_, i) => i !== index));
}

/** Renames key `index` (undefined clears the name). */
export function renameKey(animation: LatticeAnimation, index: number, name: string | undefined): LatticeAnimation {
  const key = keyAt(animation, index);
  const keys = [...animation.keys];
  keys[index] = name === undefined ? { time: key.time, points: key.points } : { ...key, name };
  return rebuild(animation, keys);
}

export function withInterpolation(animation: LatticeAnimation, interpolation: Interpolation): LatticeAnimation {
  if (!INTERPOLATIONS.includes(interpolation)) throw new FfdError(`interpolation: expected one of ${INTERPOLATIONS.join(', ')}, got ${JSON.stringify(interpolation)}`);
  return rebuild(animation, animation.keys, { interpolation });
}

export function withFps(animation: LatticeAnimation, fps: number): LatticeAnimation {
  return rebuild(animation, animation.keys, { fps });
}

function keyAt(animation: LatticeAnimation, index: number): AnimationKey {
  const key = Number.isInteger(index) ? animation.keys[index] : undefined;
  if (!key) throw new FfdError(`key index ${index} is out of range 0..${animation.keys.length - 1}`);
  return key;
}
