// The timeline as a glTF animation of morph-target weights: one keyframe per key with the one-hot
// weight vector eₖ, so the sampler's own interpolation gives keyWeights(t) (see core keyWeights.ts):
// linear → LINEAR, step → STEP, smooth → CUBICSPLINE with the Catmull–Rom tangents of keyTangent()
// as in- and out-tangents. A single key is a one-keyframe STEP (a constant).
import type { Animation, Document } from '@gltf-transform/core';
import { keyTangent, type LatticeAnimation } from '../core/index.js';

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

const SAMPLER = { linear: 'LINEAR', step: 'STEP', smooth: 'CUBICSPLINE' } as const;

/** Adds an animation driving the weights of every node whose mesh has the animation's targets. */
export function addMorphAnimation(document: Document, animation: LatticeAnimation, options: MorphAnimationOptions = {}): Animation {
  const root = document.getRoot();
  const buffer = root.listBuffers()[0] ?? document.createBuffer();
  const n = animation.keys.length;
  const interpolation = n === 1 ? 'STEP' : SAMPLER[animation.interpolation];
  const times = Float32Array.from(animation.keys, (k) => float32AtOrBelow(k.time));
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
  const output = document.createAccessor('weights').setType('SCALAR').setArray(values).setBuffer(buffer);
  const sampler = document.createAnimationSampler().setInput(input).setOutput(output).setInterpolation(interpolation);
  const gltfAnimation = document.createAnimation(options.name ?? 'lattice').addSampler(sampler);
  for (const node of root.listNodes()) {
    const mesh = node.getMesh();
    if (!mesh || !mesh.listPrimitives().some((p) => p.listTargets().length === n)) continue;
    gltfAnimation.addChannel(document.createAnimationChannel().setTargetNode(node).setTargetPath('weights').setSampler(sampler));
  }
  return gltfAnimation;
}
