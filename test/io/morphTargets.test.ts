import type { Document } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import type { Interpolation } from '../../src/core/index.js';
import { bakeMorphAnimation, readGltfPositions } from '../../src/io/index.js';
import { coreMeshAt, morphed, randomMotion, roundTrip, sampleWeights, sphereDocument, validateGlb } from './morphFixtures.js';

function toWorld(doc: Document, local: Float64Array): Float64Array {
  const m = doc.getRoot().listNodes()[0].getWorldMatrix();
  const out = new Float64Array(local.length);
  for (let v = 0; v < local.length; v += 3) {
    for (let r = 0; r < 3; r++) out[v + r] = m[r] * local[v] + m[4 + r] * local[v + 1] + m[8 + r] * local[v + 2] + m[12 + r];
  }
  return out;
}

function diagonal(p: Float64Array): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < p.length; v += 3) for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], p[v + c]); hi[c] = Math.max(hi[c], p[v + c]); }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

describe('GLB export with morph targets', () => {
  it.each<Interpolation>(['linear', 'smooth', 'step'])('%s: validates with zero errors, and the glTF sampler + targets replay poseAt to 1e-5 of the diagonal', async (interpolation) => {
    const doc = sphereDocument();
    const rest = readGltfPositions(doc);
    const animation = randomMotion(rest, 4, interpolation, 7);
    const report = bakeMorphAnimation(doc, animation);
    expect(report.accessors).toBe(8);
    const { bytes, doc: back } = await roundTrip(doc);
    const issues = await validateGlb(bytes);
    expect(issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(issues.numErrors).toBe(0);

    const mesh = back.getRoot().listMeshes()[0];
    expect(mesh.getExtras().targetNames).toEqual(['pose0', 'pose1', 'pose2', 'pose3']);
    expect(mesh.getWeights()).toEqual([0, 0, 0, 0]);
    const [gltfAnimation] = back.getRoot().listAnimations();
    const sampler = gltfAnimation.listSamplers()[0];
    expect(sampler.getInterpolation()).toBe({ linear: 'LINEAR', smooth: 'CUBICSPLINE', step: 'STEP' }[interpolation]);
    expect(gltfAnimation.listChannels()[0].getTargetPath()).toBe('weights');
    const input = sampler.getInput()!.getArray() as Float32Array, output = sampler.getOutput()!.getArray() as Float32Array;
    const primitive = mesh.listPrimitives()[0];
    const scale = diagonal(rest);
    const last = animation.keys[3].time;
    let worst = 0;
    for (let s = 0; s <= 60; s++) {
      const t = -0.1 + (s / 60) * (last + 0.2);
      const weights = sampleWeights(input, output, sampler.getInterpolation(), t);
      const engine = toWorld(back, morphed(primitive, weights));
      const core = coreMeshAt(animation, rest, t);
      for (let e = 0; e < core.length; e++) worst = Math.max(worst, Math.abs(engine[e] - core[e]));
    }
    expect(worst / scale).toBeLessThan(1e-5);
  });

  it('writes sparse targets when fewer than a third of the vertices move (a keep lattice over part of the model)', async () => {
    const denseDoc = sphereDocument(20, 24), sparseDoc = sphereDocument(20, 24);
    const rest = readGltfPositions(denseDoc);
    const animation = randomMotion(rest, 3, 'linear', 3, 0.2); // the lattice covers the x < 20% slab
    const sparse = bakeMorphAnimation(sparseDoc, animation);
    const dense = bakeMorphAnimation(denseDoc, animation, { sparseBelow: 0 });
    expect(sparse.mostMoved).toBeGreaterThan(0);
    expect(sparse.mostMoved).toBeLessThan(sparse.vertices / 3);
    expect(sparse.sparseAccessors).toBe(6);
    expect(dense.sparseAccessors).toBe(0);
    const a = await roundTrip(sparseDoc), b = await roundTrip(denseDoc);
    expect((await validateGlb(a.bytes)).numErrors).toBe(0);
    expect(a.bytes.length).toBeLessThan(b.bytes.length * 0.6);
    const json = JSON.parse(new TextDecoder().decode(a.bytes.subarray(20, 20 + new DataView(a.bytes.buffer, a.bytes.byteOffset).getUint32(12, true))));
    // the six targets, and the weights channel (sparse since one-hot keyframes are mostly zeros)
    expect(json.accessors.filter((x: { sparse?: unknown; type: string }) => x.sparse && x.type === 'VEC3')).toHaveLength(6);
    expect(json.accessors.filter((x: { sparse?: unknown }) => x.sparse)).toHaveLength(7);
    expect(json.accessors[json.animations[0].samplers[0].output].sparse).toBeDefined();
    // the same targets either way, once read back (a sparse accessor reads as the full array)
    const ta = a.doc.getRoot().listMeshes()[0].listPrimitives()[0].listTargets();
    const tb = b.doc.getRoot().listMeshes()[0].listPrimitives()[0].listTargets();
    ta.forEach((target, i) => expect(target.getAttribute('POSITION')!.getArray()).toEqual(tb[i].getAttribute('POSITION')!.getArray()));
  });

  it('a key equal to the rest pose gives an all-zero (dense) target, still valid', async () => {
    const doc = sphereDocument();
    const rest = readGltfPositions(doc);
    const moving = randomMotion(rest, 2, 'smooth', 2);
    const animation = { ...moving, keys: [{ ...moving.keys[0], points: moving.shape.points }, moving.keys[1]] };
    bakeMorphAnimation(doc, animation);
    const { bytes } = await roundTrip(doc);
    expect((await validateGlb(bytes)).numErrors).toBe(0);
  });

  it('a single key is a constant (one STEP keyframe), valid', async () => {
    const doc = sphereDocument();
    const rest = readGltfPositions(doc);
    bakeMorphAnimation(doc, randomMotion(rest, 1, 'smooth'));
    const { bytes, doc: back } = await roundTrip(doc);
    expect((await validateGlb(bytes)).numErrors).toBe(0);
    expect(back.getRoot().listAnimations()[0].listSamplers()[0].getInterpolation()).toBe('STEP');
  });

  it('the validator check can fail: a corrupted export has errors', async () => {
    const doc = sphereDocument();
    bakeMorphAnimation(doc, randomMotion(readGltfPositions(doc), 2, 'linear'));
    const bytes = (await roundTrip(doc)).bytes.slice();
    bytes[30] = 0; // inside the JSON chunk
    expect((await validateGlb(bytes)).numErrors).toBeGreaterThan(0);
  });

  it('refuses a mesh that already has morph targets', () => {
    const doc = sphereDocument();
    const animation = randomMotion(readGltfPositions(doc), 2, 'linear');
    bakeMorphAnimation(doc, animation);
    expect(() => bakeMorphAnimation(doc, animation)).toThrow(/mesh "ball" already has morph targets/);
  });
});
