// The animation document: poses of one lattice shape on a timeline, one interpolation for all.
import { FfdError } from '../errors.js';
import { Lattice } from '../lattice.js';
import { shown } from '../latticeJson.js';

/**
 * How poses blend between keys. Each maps one-to-one onto a glTF animation sampler:
 * `linear` → LINEAR, `step` → STEP, `smooth` → CUBICSPLINE (see keyWeights.ts for the curve).
 */
export type Interpolation = 'linear' | 'smooth' | 'step';
export const INTERPOLATIONS: readonly Interpolation[] = ['linear', 'smooth', 'step'];

/** One key: a time (seconds, ≥ 0) and a full set of control points (3·N, flat index order) of the shape. */
export interface AnimationKey {
  readonly time: number;
  readonly points: Float64Array;
  /** Optional label; exported morph targets are named after it (default `key<i>`). */
  readonly name?: string;
}

/**
 * An animation of a lattice. `shape` carries the frame, counts, bases and outside mode every key
 * shares (its points are the rest grid). Keys are in strictly increasing time, at least one.
 * Treat it as immutable: the edit functions (keyEdits.ts) return new animations.
 */
export interface LatticeAnimation {
  readonly shape: Lattice;
  readonly interpolation: Interpolation;
  /** Frames per second for playback and frame sequences. */
  readonly fps: number;
  readonly keys: readonly AnimationKey[];
}

export interface AnimationOptions {
  /** Any lattice of the shape; only its frame, counts, bases and outside mode are used. */
  lattice: Lattice;
  interpolation?: Interpolation;
  fps?: number;
  keys: readonly { time: number; points: ArrayLike<number>; name?: string }[];
}

/** The rest lattice of `lattice`'s shape (same frame, counts, bases, outside mode). */
export function restShape(lattice: Lattice): Lattice {
  return new Lattice({ frame: lattice.frame, counts: lattice.counts, basis: lattice.basis, outside: lattice.outside, falloff: lattice.falloff, shape: lattice.shape });
}

/** The checks on one key that need no pass over its points: time, order, name, point count. */
function checkKey(key: { time: number; points: ArrayLike<number>; name?: string }, i: number, previous: { time: number } | undefined, shape: Lattice): void {
  if (typeof key !== 'object' || key === null) throw new FfdError(`keys[${i}]: expected an object { time, points }`);
  // glTF animation time starts at 0, and a key before it could not be exported
  if (typeof key.time !== 'number' || !Number.isFinite(key.time) || key.time < 0) {
    throw new FfdError(`keys[${i}].time: expected a finite number of seconds ≥ 0, got ${shown(key.time)}`);
  }
  if (previous && !(key.time > previous.time)) {
    throw new FfdError(`keys[${i}].time: keys must be in strictly increasing time (${key.time} follows ${previous.time})`);
  }
  if (key.name !== undefined && typeof key.name !== 'string') throw new FfdError(`keys[${i}].name: expected a string`);
  if (!key.points || key.points.length !== shape.points.length) {
    throw new FfdError(`keys[${i}].points: counts ${shape.counts.join('×')} need ${shape.count} control points, got ${key.points ? key.points.length / 3 : 0}`);
  }
}

function checkKeyList(keys: unknown): void {
  if (!Array.isArray(keys) || keys.length === 0) throw new FfdError('keys: expected at least one key');
}

/**
 * The checks evaluation needs, without a pass over the points (so playback can afford them every
 * frame): a shape, at least one key, times finite, ≥ 0 and increasing, each key of the shape's size.
 * The exported type allows a hand-made object that breaks these; this turns that into an FfdError.
 */
export function checkAnimation(animation: LatticeAnimation): void {
  if (typeof animation !== 'object' || animation === null || !(animation.shape instanceof Lattice)) {
    throw new FfdError('animation: expected a LatticeAnimation (createAnimation / parseAnimation) with a shape lattice');
  }
  const keys = animation.keys;
  checkKeyList(keys);
  for (let i = 0; i < keys.length; i++) checkKey(keys[i], i, keys[i - 1], animation.shape);
}

function checkInterpolation(interpolation: Interpolation): void {
  if (!INTERPOLATIONS.includes(interpolation)) {
    throw new FfdError(`interpolation: expected ${INTERPOLATIONS.map((i) => `"${i}"`).join(', ')}, got ${JSON.stringify(interpolation)}`);
  }
}

function checkFps(fps: number): void {
  if (typeof fps !== 'number' || !Number.isFinite(fps) || fps <= 0) throw new FfdError(`fps: expected a positive number, got ${shown(fps)}`);
}

function checkFinitePoints(points: ArrayLike<number>, i: number): void {
  for (let c = 0; c < points.length; c++) {
    if (!Number.isFinite(points[c])) throw new FfdError(`keys[${i}].points[${Math.floor(c / 3)}]: control point has a non-finite coordinate`);
  }
}

/** Builds and validates an animation (copies the key points). Errors name the field. */
export function createAnimation(options: AnimationOptions): LatticeAnimation {
  const shape = restShape(options.lattice);
  const interpolation = options.interpolation ?? 'linear';
  checkInterpolation(interpolation);
  const fps = options.fps ?? 24;
  checkFps(fps);
  checkKeyList(options.keys);
  const keys = options.keys.map((key, i) => {
    checkKey(key, i, options.keys[i - 1], shape);
    const points = Float64Array.from(key.points);
    checkFinitePoints(points, i);
    return key.name === undefined ? { time: key.time, points } : { time: key.time, points, name: key.name };
  });
  return { shape, interpolation, fps, keys };
}

/**
 * Every rule createAnimation checks, on an animation that may be hand-made, without copying it
 * (the exporters' boundary: a file is written once, so one pass over the points is cheap there).
 */
export function validateAnimation(animation: LatticeAnimation): void {
  checkAnimation(animation);
  checkInterpolation(animation.interpolation);
  checkFps(animation.fps);
  animation.keys.forEach((key, i) => checkFinitePoints(key.points, i));
}

/** Key `index` as a lattice (a new one; edit it and put it back with setKey). */
export function keyLattice(animation: LatticeAnimation, index: number): Lattice {
  const key = animation.keys[index];
  if (!key) throw new FfdError(`key index ${index} is out of range 0..${animation.keys.length - 1}`);
  return animation.shape.with({ points: key.points });
}

/** The name an exported morph target gets for key `index`. */
export function keyName(animation: LatticeAnimation, index: number): string {
  return animation.keys[index].name ?? `key${index}`;
}

/** First and last key time. */
export function animationRange(animation: LatticeAnimation): [number, number] {
  return [animation.keys[0].time, animation.keys[animation.keys.length - 1].time];
}
