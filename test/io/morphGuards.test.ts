// Morph bake against animations that would make an invalid or unbounded file: key times float32
// cannot tell apart, more keys than one file may ask for, a hand-made animation without keys. And
// the weights channel, keys × keys numbers dense, written sparsely (it is one-hot per keyframe).
import { describe, expect, it } from 'vitest';
import { createAnimation, keyWeights, type Interpolation, type LatticeAnimation } from '../../src/core/index.js';
import { bakeMorphAnimation, readGltfPositions } from '../../src/io/index.js';
import { MAX_MORPH_KEYS } from '../../src/io/morphAnimation.js';
import { randomMotion, roundTrip, sampleWeights, sphereDocument, validateGlb } from './morphFixtures.js';
import { ffdErrorMessage as messageOf } from '../core/ffdErrorMessage.js';


/** `motion` with its key times replaced. */
function retimed(motion: LatticeAnimation, times: number[]): LatticeAnimation {
  return createAnimation({ lattice: motion.shape, interpolation: motion.interpolation, fps: motion.fps, keys: motion.keys.map((k, i) => ({ ...k, time: times[i] })) });
}

function gltfJson(bytes: Uint8Array): { accessors: { count: number; sparse?: { count: number } }[]; animations: { samplers: { output: number }[] }[] } {
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
}

describe('morph bake guards', () => {
  it.each([
    [[0, 1e-50, 1], 'keys[0].time 0 and keys[1].time 1e-50 are the same glTF time (float32 0)'],
    [[0, 1, 1.0000000001], 'keys[1].time 1 and keys[2].time 1.0000000001 are the same glTF time (float32 1)'],
  ])('refuses key times that collide in float32 (%j), naming both keys; the document is left alone', (times, message) => {
    const doc = sphereDocument(4, 6);
    const animation = retimed(randomMotion(readGltfPositions(doc), 3, 'linear'), times);
    expect(messageOf(() => bakeMorphAnimation(doc, animation))).toBe(`${message}: move them further apart`);
    expect(doc.getRoot().listMeshes()[0].listPrimitives()[0].listTargets()).toHaveLength(0);
    expect(doc.getRoot().listAnimations()).toHaveLength(0);
  });

  it(`refuses more than ${MAX_MORPH_KEYS} keys up front, naming the limit`, () => {
    const doc = sphereDocument(4, 6);
    const motion = randomMotion(readGltfPositions(doc), 1, 'linear');
    const many = createAnimation({ lattice: motion.shape, keys: Array.from({ length: MAX_MORPH_KEYS + 1 }, (_, i) => ({ time: i, points: motion.keys[0].points })) });
    expect(messageOf(() => bakeMorphAnimation(doc, many))).toBe(
      `keys: ${MAX_MORPH_KEYS + 1} keys; a morph-target bake takes at most ${MAX_MORPH_KEYS} (one morph target per key); use fewer keys, or ffd bake --frames`,
    );
    expect(doc.getRoot().listAccessors()).toHaveLength(3);
  });

  it('a hand-made animation without keys is an FfdError, and nothing is added', () => {
    const doc = sphereDocument(4, 6);
    const animation: LatticeAnimation = { ...randomMotion(readGltfPositions(doc), 2, 'linear'), keys: [] };
    expect(messageOf(() => bakeMorphAnimation(doc, animation))).toBe('keys: expected at least one key');
    expect(doc.getRoot().listAccessors()).toHaveLength(3);
  });

  it.each<Interpolation>(['linear', 'step', 'smooth'])('%s: the weights channel is a sparse accessor, valid, replaying keyWeights', async (interpolation) => {
    const doc = sphereDocument(4, 6);
    const n = 24;
    const motion = randomMotion(readGltfPositions(doc), n, interpolation, 5);
    bakeMorphAnimation(doc, motion);
    const { bytes, doc: back } = await roundTrip(doc);
    const issues = await validateGlb(bytes);
    expect(issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    const json = gltfJson(bytes);
    const output = json.accessors[json.animations[0].samplers[0].output];
    const perKey = interpolation === 'smooth' ? 3 : 1;
    expect(output.count).toBe(perKey * n * n);
    // one-hot values (and at most two nonzero tangent coefficients each): a few numbers per keyframe
    expect(output.sparse!.count).toBeLessThanOrEqual((interpolation === 'smooth' ? 5 : 1) * n);
    const sampler = back.getRoot().listAnimations()[0].listSamplers()[0];
    const input = sampler.getInput()!.getArray() as Float32Array, values = sampler.getOutput()!.getArray() as Float32Array;
    const last = motion.keys[n - 1].time;
    for (let s = 0; s <= 40; s++) {
      const t = (s / 40) * last;
      const expected = keyWeights(new Float64Array(n), motion, t);
      const got = sampleWeights(input, values, sampler.getInterpolation(), t);
      for (let i = 0; i < n; i++) expect(Math.abs(got[i] - expected[i])).toBeLessThan(1e-5);
    }
  });
});
