// The animation file (JSON): the lattice file's fields with `keys` in place of `points`.
// Validation reuses the lattice file's reader: each key is checked as a lattice file of the shared
// header and its own points, and the field in any error is renamed to where it sits here.
import { FfdError } from '../errors.js';
import { latticeFromJson, latticeToJson, LATTICE_FORMAT, shown, type LatticeJson } from '../latticeJson.js';
import type { Vec3 } from '../types.js';
import { createAnimation, INTERPOLATIONS, type Interpolation, type LatticeAnimation } from './animation.js';

export const ANIMATION_FORMAT = 'latticework/animation';
export const ANIMATION_VERSION = 1;

export interface AnimationKeyJson {
  time: number;
  name?: string;
  points: Vec3[];
}

export interface AnimationJson extends Omit<LatticeJson, 'format' | 'points'> {
  format: typeof ANIMATION_FORMAT;
  interpolation: Interpolation;
  fps: number;
  keys: AnimationKeyJson[];
}

function fail(source: string | undefined, message: string): never {
  throw new FfdError(source ? `${source}: ${message}` : message);
}

export function animationToJson(animation: LatticeAnimation): AnimationJson {
  const { format: _format, points: _points, ...head } = latticeToJson(animation.shape);
  const keys = animation.keys.map((key) => {
    const points: Vec3[] = [];
    for (let q = 0; q < key.points.length; q += 3) points.push([key.points[q], key.points[q + 1], key.points[q + 2]]);
    return key.name === undefined ? { time: key.time, points } : { time: key.time, name: key.name, points };
  });
  return { format: ANIMATION_FORMAT, ...head, interpolation: animation.interpolation, fps: animation.fps, keys };
}

/** Pretty JSON with one control point per line (like the lattice file), so diffs stay readable. */
export function stringifyAnimation(animation: LatticeAnimation): string {
  const { keys, ...head } = animationToJson(animation);
  const headText = JSON.stringify(head, null, 2).replace(/\n}$/, '');
  const keyTexts = keys.map(({ points, ...keyHead }) => {
    const fields = Object.entries(keyHead).map(([k, v]) => `      ${JSON.stringify(k)}: ${JSON.stringify(v)},`).join('\n');
    const lines = points.map((p) => `        ${JSON.stringify(p)}`).join(',\n');
    return `    {\n${fields}\n      "points": [\n${lines}\n      ]\n    }`;
  });
  return `${headText},\n  "keys": [\n${keyTexts.join(',\n')}\n  ]\n}\n`;
}

/** Validates a parsed animation file and builds the animation; the error names the first wrong field. */
export function animationFromJson(value: unknown, source?: string): LatticeAnimation {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) fail(source, 'expected a JSON object');
  const v = value as Record<string, unknown>;
  if (v.format !== ANIMATION_FORMAT) fail(source, `format: expected "${ANIMATION_FORMAT}", got ${JSON.stringify(v.format)}`);
  if (v.version !== ANIMATION_VERSION) fail(source, `version: this reader knows version ${ANIMATION_VERSION}, got ${shown(v.version)}`);
  if ('points' in v) fail(source, 'points: an animation file has "keys" (each with its own points), not "points"');
  if (!Array.isArray(v.keys) || v.keys.length === 0) fail(source, 'keys: expected an array of at least one { "time", "points" }');
  const { keys: _keys, interpolation: _i, fps: _f, ...header } = v;
  const asLattice = (points: unknown, field: string) => {
    try {
      return latticeFromJson({ ...header, format: LATTICE_FORMAT, points });
    } catch (e) {
      if (!(e instanceof FfdError)) throw e;
      fail(source, e.message.startsWith('points') ? `${field}${e.message.slice('points'.length)}` : e.message);
    }
  };
  // the header first, so a bad header is reported as such and not once per key
  const shapeJson = v.keys[0] as Record<string, unknown> | null;
  const first = asLattice(typeof shapeJson === 'object' && shapeJson !== null ? shapeJson.points : undefined, 'keys[0].points');
  if (!INTERPOLATIONS.includes(v.interpolation as Interpolation)) {
    fail(source, `interpolation: expected ${INTERPOLATIONS.map((i) => `"${i}"`).join(', ')}, got ${JSON.stringify(v.interpolation)}`);
  }
  if (typeof v.fps !== 'number' || !Number.isFinite(v.fps) || v.fps <= 0) fail(source, `fps: expected a positive number, got ${shown(v.fps)}`);
  const keys = v.keys.map((key: unknown, i: number) => {
    const field = `keys[${i}]`;
    if (typeof key !== 'object' || key === null || Array.isArray(key)) fail(source, `${field}: expected an object { "time", "points" }`);
    const k = key as Record<string, unknown>;
    if (typeof k.time !== 'number' || !Number.isFinite(k.time) || k.time < 0) fail(source, `${field}.time: expected a finite number of seconds ≥ 0, got ${shown(k.time)}`);
    if (i > 0 && !(k.time > (v.keys as { time: number }[])[i - 1].time)) {
      fail(source, `${field}.time: keys must be in strictly increasing time (${k.time} follows ${(v.keys as { time: number }[])[i - 1].time})`);
    }
    if (k.name !== undefined && typeof k.name !== 'string') fail(source, `${field}.name: expected a string, got ${shown(k.name)}`);
    const points = (i === 0 ? first : asLattice(k.points, `${field}.points`)).points;
    return k.name === undefined ? { time: k.time, points } : { time: k.time, points, name: k.name as string };
  });
  try {
    return createAnimation({ lattice: first, interpolation: v.interpolation as Interpolation, fps: v.fps, keys });
  } catch (e) {
    if (e instanceof FfdError) fail(source, e.message);
    throw e;
  }
}

export function parseAnimation(text: string, source?: string): LatticeAnimation {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    fail(source, `not valid JSON (${(e as Error).message})`);
  }
  return animationFromJson(value, source);
}
