// The timeline as a glTF animation of morph-target weights: one keyframe per key with the one-hot
// weight vector eₖ, so the sampler's own interpolation gives keyWeights(t) (see core keyWeights.ts):
// linear → LINEAR, step → STEP, smooth → CUBICSPLINE with the Catmull–Rom tangents of keyTangent()
// as in- and out-tangents. A single key is a one-keyframe STEP (a constant).
//
// The output accessor is keys × keys numbers (× 3 for CUBICSPLINE) but nearly all zeros: one 1 per
// keyframe, and at most two nonzero coefficients per tangent. It is written as a sparse accessor
// (glTF allows sparse animation outputs; three.js's GLTFLoader and the Khronos validator read it),
// so the file holds a few numbers per key. Memory while baking and in the player is still the dense
// size, which MAX_MORPH_KEYS bounds.
import type { Animation, Document } from '@gltf-transform/core';
import { FfdError } from '../core/errors.js';
import { keyTangent } from '../core/animation/keyWeights.js';
import { validateAnimation, type LatticeAnimation } from '../core/animation/animation.js';

export interface MorphAnimationOptions {
  name?: string;
}

/**
 * glTF times are float32. Rounding down (not to nearest) keeps what a player shows at a key's own
 * time: t ≥ the stored time, so a STEP animation shows that key there, as poseAt does.
 */
export function float32AtOrBelow(t: number): number {
  const f = Math.fround(t);
  if (f <= t) return f;
  const bits = new Float32Array([f]);
  const int = new Int32Array(bits.buffer);
  int[0] += f > 0 ? -1 : 1; // the next float32 toward −∞ (times are ≥ 0, so f > 0 here)
  return bits[0];
}

/**
 * The most keys a morph-target bake takes: each key is a morph target on every primitive (GPUs
 * hold targets as texture layers, 256 to 2048 of them), and the dense weights are 3·keys² float32
 * (12.6 MB at this bound).
 */
export const MAX_MORPH_KEYS = 1024;

/**
 * The keyframe times as glTF stores them (float32, rounded down). Keys that float32 cannot tell
 * apart (0 and 1e-50; 1 and 1.0000000001) would give a non-increasing sampler input, which glTF
 * forbids: refused, naming both keys.
 */
export function gltfKeyTimes(animation: LatticeAnimation): Float32Array {
  const keys = animation.keys;
  const times = Float32Array.from(keys, (k) => float32AtOrBelow(k.time));
  for (let i = 1; i < times.length; i++) {
    if (!(times[i] > times[i - 1])) {
      throw new FfdError(`keys[${i - 1}].time ${keys[i - 1].time} and keys[${i}].time ${keys[i].time} are the same glTF time (float32 ${times[i]}): move them further apart`);
    }
  }
  return times;
}

/**
 * What a morph bake needs of an animation, checked before anything is added to the document: a
 * valid animation (it may be hand-made), at most MAX_MORPH_KEYS keys, times float32 keeps apart.
 */
export function checkMorphAnimation(animation: LatticeAnimation): void {
  validateAnimation(animation);
  const n = animation.keys.length;
  if (n > MAX_MORPH_KEYS) {
    throw new FfdError(`keys: ${n} keys; a morph-target bake takes at most ${MAX_MORPH_KEYS} (one morph target per key); use fewer keys, or ffd bake --frames`);
  }
  gltfKeyTimes(animation);
}

const SAMPLER = { linear: 'LINEAR', step: 'STEP', smooth: 'CUBICSPLINE' } as const;

/** Adds an animation driving the weights of every node whose mesh has the animation's targets. */
export function addMorphAnimation(document: Document, animation: LatticeAnimation, options: MorphAnimationOptions = {}): Animation {
  checkMorphAnimation(animation);
  const root = document.getRoot();
  const buffer = root.listBuffers()[0] ?? document.createBuffer();
  const n = animation.keys.length;
  const interpolation = n === 1 ? 'STEP' : SAMPLER[animation.interpolation];
  const times = gltfKeyTimes(animation);
  const cubic = interpolation === 'CUBICSPLINE';
  const values = new Float32Array((cubic ? 3 : 1) * n * n);
  const tangent = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    if (cubic) {
      // keyframe k: in-tangent (n), value (n), out-tangent (n)
      keyTangent(tangent, animation, k);
      const o = 3 * n * k;
      for (let i = 0; i < n; i++) { values[o + i] = tangent[i]; values[o + 2 * n + i] = tangent[i]; }
      values[o + n + k] = 1;
    } else {
      values[n * k + k] = 1;
    }
  }
  const input = document.createAccessor('times').setType('SCALAR').setArray(times).setBuffer(buffer);
  let nonzero = 0;
  for (let e = 0; e < values.length; e++) if (values[e] !== 0) nonzero++;
  // sparse only where it is smaller (not for one key, nor for two smooth ones)
  const output = document.createAccessor('weights').setType('SCALAR').setArray(values).setBuffer(buffer).setSparse(2 * nonzero < values.length);
  const sampler = document.createAnimationSampler().setInput(input).setOutput(output).setInterpolation(interpolation);
  const gltfAnimation = document.createAnimation(options.name ?? 'lattice').addSampler(sampler);
  for (const node of root.listNodes()) {
    const mesh = node.getMesh();
    if (!mesh || !mesh.listPrimitives().some((p) => p.listTargets().length === n)) continue;
    gltfAnimation.addChannel(document.createAnimationChannel().setTargetNode(node).setTargetPath('weights').setSampler(sampler));
  }
  return gltfAnimation;
}
