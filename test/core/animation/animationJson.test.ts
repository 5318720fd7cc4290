import { describe, expect, it } from 'vitest';
import { animationToJson, FfdError, parseAnimation, stringifyAnimation } from '../../../src/core/index.js';
import { randomAnimation } from './fixtures.js';

const good = () => JSON.parse(stringifyAnimation(randomAnimation(5, 3, 'smooth'))) as Record<string, any>;

function errorOf(value: unknown): string {
  try {
    parseAnimation(JSON.stringify(value), 'A.json');
  } catch (e) {
    expect(e).toBeInstanceOf(FfdError);
    return (e as Error).message;
  }
  throw new Error('expected the file to be refused');
}

describe('animation file', () => {
  it('round-trips exactly (times, names, points, interpolation, fps, shape)', () => {
    const a = randomAnimation(5, 3, 'step');
    const named = { ...a, keys: a.keys.map((k, i) => (i === 1 ? { ...k, name: 'squash' } : k)) };
    const back = parseAnimation(stringifyAnimation(named));
    expect(animationToJson(back)).toEqual(animationToJson(named));
    expect(back.keys[1].name).toBe('squash');
    expect(back.interpolation).toBe('step');
  });

  it('has the lattice file fields with keys in place of points, one control point per line', () => {
    const text = stringifyAnimation(randomAnimation(5, 2, 'linear'));
    const json = JSON.parse(text);
    expect(Object.keys(json)).toEqual(['format', 'version', 'origin', 'axes', 'counts', 'basis', 'outside', 'interpolation', 'fps', 'keys']);
    expect(json.format).toBe('latticework/animation');
    expect(text).toMatch(/\n {8}\[-?[\d.e-]+,-?[\d.e-]+,-?[\d.e-]+\],\n/);
  });

  it.each([
    ['format', (j: any) => { j.format = 'latticework/lattice'; }, /^A\.json: format: expected "latticework\/animation"/],
    ['version', (j: any) => { j.version = 2; }, /^A\.json: version: /],
    ['origin', (j: any) => { j.origin = [0, 'x', 0]; }, /^A\.json: origin\[1\]: expected a finite number/],
    ['axes', (j: any) => { j.axes[2] = [0, 0]; }, /^A\.json: axes\[2\]: /],
    ['counts', (j: any) => { j.counts[0] = 1; }, /^A\.json: counts\[0\]: /],
    ['basis', (j: any) => { j.basis = 'nurbs'; }, /^A\.json: basis: unknown basis "nurbs"/],
    ['outside', (j: any) => { j.outside = 'wrap'; }, /^A\.json: outside: /],
    ['interpolation', (j: any) => { j.interpolation = 'cubic'; }, /^A\.json: interpolation: expected "linear", "smooth", "step", got "cubic"/],
    ['fps', (j: any) => { j.fps = 0; }, /^A\.json: fps: expected a positive number/],
    ['keys missing', (j: any) => { delete j.keys; }, /^A\.json: keys: expected an array of at least one/],
    ['keys empty', (j: any) => { j.keys = []; }, /^A\.json: keys: expected an array of at least one/],
    ['points instead of keys', (j: any) => { j.points = j.keys[0].points; }, /^A\.json: points: an animation file has "keys"/],
    ['key not an object', (j: any) => { j.keys[1] = 3; }, /^A\.json: keys\[1\]: expected an object/],
    ['key time', (j: any) => { j.keys[1].time = 'soon'; }, /^A\.json: keys\[1\]\.time: expected a finite number/],
    ['negative key time', (j: any) => { j.keys[0].time = -1; }, /^A\.json: keys\[0\]\.time: expected a finite number of seconds ≥ 0, got -1/],
    ['key order', (j: any) => { j.keys[2].time = j.keys[1].time; }, /^A\.json: keys\[2\]\.time: keys must be in strictly increasing time/],
    ['key name', (j: any) => { j.keys[0].name = 7; }, /^A\.json: keys\[0\]\.name: expected a string/],
    ['key point count', (j: any) => { j.keys[1].points.pop(); }, /^A\.json: keys\[1\]\.points: counts 3×3×2 need 18 control points, got 17/],
    ['key point value', (j: any) => { j.keys[2].points[4] = [0, null, 0]; }, /^A\.json: keys\[2\]\.points\[4\]\[1\]: expected a finite number, got null/],
    ['key points missing', (j: any) => { delete j.keys[0].points; }, /^A\.json: keys\[0\]\.points: expected an array/],
  ])('names the field: %s', (_, change, message) => {
    const json = good();
    change(json);
    expect(errorOf(json)).toMatch(message);
  });

  it('refuses text that is not JSON, naming the file', () => {
    expect(() => parseAnimation('{', 'A.json')).toThrow(/^A\.json: not valid JSON/);
  });
});
