// Shared by the morph-target tests: a small glTF model, an animation over it, the Khronos validator,
// and a plain glTF-spec evaluation of the exported animation (what an engine computes).
import { Document, NodeIO, type Accessor, type Primitive } from '@gltf-transform/core';
import { createRequire } from 'node:module';
import {
  createAnimation, fitLattice, FfdBinding, poseAt, type Interpolation, type LatticeAnimation, type Lattice,
} from '../../src/core/index.js';
import { rng } from '../core/helpers.js';

interface ValidatorReport { issues: { numErrors: number; numWarnings: number; messages: { code: string; message: string; severity: number; pointer?: string }[] } }
const validator = createRequire(import.meta.url)('gltf-validator') as { validateBytes(data: Uint8Array, options?: object): Promise<ValidatorReport> };

/** The Khronos glTF validator's report on a GLB. */
export async function validateGlb(bytes: Uint8Array): Promise<ValidatorReport['issues']> {
  return (await validator.validateBytes(bytes, { maxIssues: 50 })).issues;
}

/** A UV sphere (positions, normals, triangles) of about rings·segments vertices. */
export function sphere(rings: number, segments: number): { positions: Float32Array; normals: Float32Array; indices: Uint32Array } {
  const positions: number[] = [], normals: number[] = [], indices: number[] = [];
  for (let r = 0; r <= rings; r++) {
    const theta = (r / rings) * Math.PI;
    for (let s = 0; s <= segments; s++) {
      const phi = (s / segments) * 2 * Math.PI;
      const n = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi)];
      normals.push(...n);
      positions.push(...n);
    }
  }
  for (let r = 0; r < rings; r++) for (let s = 0; s < segments; s++) {
    const a = r * (segments + 1) + s, b = a + segments + 1;
    indices.push(a, b, a + 1, b, b + 1, a + 1);
  }
  return { positions: Float32Array.from(positions), normals: Float32Array.from(normals), indices: Uint32Array.from(indices) };
}

/** A document with one sphere mesh under a translated, rotated, scaled node (the targets live in its local space). */
export function sphereDocument(rings = 12, segments = 16): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const { positions, normals, indices } = sphere(rings, segments);
  const prim = doc.createPrimitive()
    .setAttribute('POSITION', doc.createAccessor('position').setType('VEC3').setArray(positions).setBuffer(buffer))
    .setAttribute('NORMAL', doc.createAccessor('normal').setType('VEC3').setArray(normals).setBuffer(buffer))
    .setIndices(doc.createAccessor('index').setType('SCALAR').setArray(indices).setBuffer(buffer));
  const mesh = doc.createMesh('ball').addPrimitive(prim);
  const node = doc.createNode('ball').setMesh(mesh).setTranslation([0.5, -1, 2]).setScale([2, 1, 1.5])
    .setRotation([0, Math.sin(0.3), 0, Math.cos(0.3)]);
  doc.createScene().addChild(node);
  return doc;
}

/**
 * An animation of `keys` random poses fitted around `worldPositions`. `region` limits the lattice
 * to the part of the box with x below that fraction (a `keep` lattice over part of the model).
 */
export function randomMotion(worldPositions: Float64Array, keys: number, interpolation: Interpolation, seed = 1, region = 1): LatticeAnimation {
  const random = rng(seed);
  const full = fitLattice(worldPositions, { counts: [3, 3, 3], basis: 'bernstein', outside: 'keep', padding: 0.05 });
  const [S, T, U] = full.frame.axes;
  const lattice = full.with({ frame: { origin: full.frame.origin, axes: [S.map((x) => x * region) as typeof S, T, U] } });
  const size = Math.hypot(...lattice.frame.axes[0]); // motion relative to the lattice's own size
  return createAnimation({
    lattice,
    interpolation,
    fps: 24,
    keys: Array.from({ length: keys }, (_, i) => {
      const pose = lattice.clone();
      for (let e = 0; e < pose.points.length; e++) pose.points[e] += 0.15 * size * (random() * 2 - 1);
      return { time: i === 0 ? 0 : i * 0.4 + 0.3 * random(), points: pose.points, name: `pose${i}` };
    }),
  });
}

/** World-space deformed positions of poseAt(t), in float64 (the core's truth). */
export function coreMeshAt(animation: LatticeAnimation, rest: Float64Array, t: number): Float64Array {
  const pose: Lattice = poseAt(animation, t), out = new Float64Array(rest.length);
  FfdBinding.bind(pose, rest).evaluate(pose, { positions: out });
  return out;
}

export async function roundTrip(doc: Document): Promise<{ bytes: Uint8Array; doc: Document }> {
  const io = new NodeIO();
  const bytes = await io.writeBinary(doc);
  return { bytes, doc: await io.readBinary(bytes) };
}

/** glTF 2.0 sampler (spec Appendix C) at time t: the weights vector. */
export function sampleWeights(input: Float32Array, output: Float32Array, interpolation: string, t: number): Float64Array {
  const m = input.length, n = output.length / m / (interpolation === 'CUBICSPLINE' ? 3 : 1);
  const value = (k: number, part = 1) => output.subarray(interpolation === 'CUBICSPLINE' ? (3 * k + part) * n : k * n, (interpolation === 'CUBICSPLINE' ? (3 * k + part) * n : k * n) + n);
  if (t <= input[0] || m === 1) return Float64Array.from(value(0));
  if (t >= input[m - 1]) return Float64Array.from(value(m - 1));
  let k = 0;
  while (!(t < input[k + 1])) k++;
  const td = input[k + 1] - input[k], u = (t - input[k]) / td;
  const a = value(k), b = value(k + 1);
  if (interpolation === 'STEP') return Float64Array.from(a);
  if (interpolation === 'LINEAR') return Float64Array.from(a, (x, i) => (1 - u) * x + u * b[i]);
  const out = value(k, 2), inn = value(k + 1, 0);
  return Float64Array.from(a, (x, i) => (2 * u ** 3 - 3 * u ** 2 + 1) * x + td * (u ** 3 - 2 * u ** 2 + u) * out[i]
    + (-2 * u ** 3 + 3 * u ** 2) * b[i] + td * (u ** 3 - u ** 2) * inn[i]);
}

/** Local positions of a primitive morphed with `weights` (base + Σ wᵢ·targetᵢ), as an engine does. */
export function morphed(primitive: Primitive, weights: ArrayLike<number>, semantic = 'POSITION'): Float64Array {
  const base = primitive.getAttribute(semantic)!.getArray()!;
  const out = Float64Array.from(base);
  primitive.listTargets().forEach((target, i) => {
    const delta = (target.getAttribute(semantic) as Accessor).getArray()!;
    for (let e = 0; e < out.length; e++) out[e] += weights[i] * delta[e];
  });
  return out;
}

/** Skinned world positions at time t, from the file alone (glTF spec skinning, translation-only joints). */
export function skinnedAt(doc: Document, t: number): Float64Array {
  const node = doc.getRoot().listNodes().find((n) => n.getSkin())!;
  const skin = node.getSkin()!, joints = skin.listJoints();
  const translation = joints.map((j) => j.getTranslation().slice());
  for (const channel of doc.getRoot().listAnimations()[0].listChannels()) {
    const sampler = channel.getSampler()!;
    const value = sampleWeights(sampler.getInput()!.getArray() as Float32Array, sampler.getOutput()!.getArray() as Float32Array, sampler.getInterpolation(), t);
    translation[joints.indexOf(channel.getTargetNode()!)] = Array.from(value);
  }
  const ibm = skin.getInverseBindMatrices()!.getArray()!;
  const primitive = node.getMesh()!.listPrimitives()[0];
  const position = primitive.getAttribute('POSITION')!;
  const out = new Float64Array(3 * position.getCount());
  const p: number[] = [0, 0, 0], jw: number[] = [0, 0, 0, 0], ww: number[] = [0, 0, 0, 0];
  for (let v = 0; v < position.getCount(); v++) {
    position.getElement(v, p);
    for (let set = 0; primitive.getAttribute(`JOINTS_${set}`); set++) {
      primitive.getAttribute(`JOINTS_${set}`)!.getElement(v, jw);
      primitive.getAttribute(`WEIGHTS_${set}`)!.getElement(v, ww);
      for (let e = 0; e < 4; e++) {
        if (ww[e] === 0) continue;
        const j = jw[e], m = ibm.subarray(16 * j, 16 * j + 16);
        for (let r = 0; r < 3; r++) {
          // joint global = T(translation) (its parent, the root, is the identity)
          const x = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] + translation[j][r];
          out[3 * v + r] += ww[e] * x;
        }
      }
    }
  }
  return out;
}
