import { describe, expect, it } from 'vitest';
import { createAnimation, parseAnimation, poseAt, reshapeAnimation, stringifyAnimation, Lattice } from '../../../src/core/index.js';
import { maxAbsDiff, rng } from '../helpers.js';
import { randomShaped, roundFrame } from './shapeHelpers.js';

describe('animations of shaped lattices', () => {
  it('keep the shape: poses, the file, and a reshape onto a moved rest cylinder', () => {
    const random = rng(131);
    const a = randomShaped(random, { shape: { kind: 'cylinder', inner: 0.2 }, counts: [3, 6, 3] });
    const b = randomShaped(random, { shape: { kind: 'cylinder', inner: 0.2 }, counts: [3, 6, 3] });
    const anim = createAnimation({ lattice: a, keys: [{ time: 0, points: a.points }, { time: 1, points: b.points }] });
    expect(anim.shape.shape).toEqual(a.shape);
    const mid = poseAt(anim, 0.5);
    expect(mid.shape).toEqual(a.shape);
    expect(parseAnimation(stringifyAnimation(anim)).shape.shape).toEqual(a.shape);
    const moved = new Lattice({ frame: roundFrame(random, 2, 1), counts: [3, 6, 3], shape: a.shape });
    const re = reshapeAnimation(anim, moved);
    expect(re.shape.shape).toEqual(a.shape);
    expect(maxAbsDiff(poseAt(re, 0).displacements(), a.displacements())).toBeLessThan(1e-12);
  });
});
