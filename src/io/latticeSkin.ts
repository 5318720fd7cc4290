// "Lattice as a skin": the lattice animation as glTF skinning instead of morph targets. One
// translation-only joint per control point (rest at P⁰ⱼ, animated to Pⱼ(t)), the basis weights as
// skin weights. With partition-of-unity weights Σwⱼ = 1, skinning gives Σ wⱼ (X + dⱼ) = X + Σ wⱼ dⱼ:
// the FFD itself, exact where a vertex has at most `influences` nonzero weights (8 covers trilinear
// cells), approximate otherwise (the largest weights are kept and renormalised; the report says how
// many vertices that touches). Engines then animate 3·N numbers per frame instead of blending meshes.
//
// Bases with negative weights (Catmull–Rom) cannot be skin weights: refused. Points a `keep` lattice
// leaves alone are bound to a static root joint. Each mesh must be shown by exactly one node.
import type { Accessor, Document, Node } from '@gltf-transform/core';
import { FieldEvaluator } from '../core/fieldEvaluator.js';
import { AxisBasis } from '../core/basis.js';
import { FfdError } from '../core/errors.js';
import { keyTangent } from '../core/animation/keyWeights.js';
import { validateAnimation, type LatticeAnimation } from '../core/animation/animation.js';
import { worldToLocal } from '../core/frame.js';
import { type Vec3 } from '../core/types.js';
import { gltfKeyTimes } from './morphAnimation.js';

export interface LatticeSkinOptions {
  /** Joints per vertex: 4 (JOINTS_0) or 8 (JOINTS_0 + JOINTS_1). Default 8. */
  influences?: 4 | 8;
}

export interface LatticeSkinReport {
  joints: number;
  vertices: number;
  /** Vertices whose weights had to be truncated to `influences` (approximate there). */
  truncated: number;
}

const INSIDE = 1e-9;

export function addLatticeSkin(document: Document, animation: LatticeAnimation, options: LatticeSkinOptions = {}): LatticeSkinReport {
  validateAnimation(animation);
  gltfKeyTimes(animation); // keys float32 cannot tell apart: refused before anything is added
  const influences = options.influences ?? 8;
  const shape = animation.shape;
  if (shape.basis.includes('catmull-rom')) throw new FfdError('basis: catmull-rom weights can be negative, which skin weights cannot be; use the morph-target export');
  const root = document.getRoot();
  const buffer = root.listBuffers()[0] ?? document.createBuffer();
  const scene = root.listScenes()[0] ?? document.createScene();

  // the joints: a static root (index N) over one joint per control point at its rest position
  const n = shape.count;
  const skeleton = document.createNode('lattice');
  scene.addChild(skeleton);
  const joints: Node[] = [];
  for (let q = 0; q < n; q++) {
    const joint = document.createNode(`cp${q}`).setTranslation(shape.restPoint(q));
    skeleton.addChild(joint);
    joints.push(joint);
  }
  joints.push(skeleton);

  const bases = shape.basis.map((kind, a) => new AxisBasis(kind, shape.counts[a]));
  // outside 'falloff': the weights scale by φ and the still joint takes the rest, 1 − φ (exact: X' is linear in c·D)
  const field = new FieldEvaluator(shape);
  const [, ny, nz] = shape.counts;
  const idx = bases.map((b) => new Int32Array(b.m)), w = bases.map((b) => new Float64Array(b.m));
  const weightOf = new Map<number, number>();
  let vertices = 0, truncated = 0;
  const meshNodes = root.listNodes().filter((node) => node.getMesh());
  for (const node of meshNodes) {
    const mesh = node.getMesh()!;
    if (meshNodes.filter((other) => other.getMesh() === mesh).length > 1) throw new FfdError(`mesh "${mesh.getName()}" is shown by several nodes: a lattice skin needs one node per mesh`);
    if (node.getSkin()) throw new FfdError(`node "${node.getName()}" is already skinned`);
    const m = node.getWorldMatrix();
    const ibm = new Float32Array(16 * (n + 1));
    for (let j = 0; j <= n; j++) {
      // IBMⱼ = T(−P⁰ⱼ)·M: joint j at P⁰ⱼ then gives the world position M·v, moved by dⱼ
      const p = j < n ? shape.restPoint(j) : [0, 0, 0];
      ibm.set(m, 16 * j);
      for (let r = 0; r < 3; r++) ibm[16 * j + 12 + r] = m[12 + r] - p[r];
    }
    node.setSkin(document.createSkin(`${mesh.getName() || 'mesh'} lattice`).setSkeleton(skeleton)
      .setInverseBindMatrices(document.createAccessor().setType('MAT4').setArray(ibm).setBuffer(buffer)));
    for (const joint of joints) node.getSkin()!.addJoint(joint);

    const done = new Map<Accessor, Accessor[]>();
    for (const primitive of mesh.listPrimitives()) {
      const position = primitive.getAttribute('POSITION');
      if (!position) continue;
      if (primitive.getAttribute('JOINTS_0')) throw new FfdError(`mesh "${mesh.getName()}" already has skin weights`);
      let attributes = done.get(position);
      if (!attributes) {
        const count = position.getCount(), sets = influences / 4;
        const jointArrays = Array.from({ length: sets }, () => (n + 1 <= 256 ? new Uint8Array(4 * count) : new Uint16Array(4 * count)));
        const weightArrays = Array.from({ length: sets }, () => new Float32Array(4 * count));
        const local: number[] = [0, 0, 0];
        for (let v = 0; v < count; v++, vertices++) {
          position.getElement(v, local);
          const world: Vec3 = [0, 1, 2].map((r) => m[r] * local[0] + m[4 + r] * local[1] + m[8 + r] * local[2] + m[12 + r]) as Vec3;
          const [s, t, u] = worldToLocal(shape.frame, world);
          const inside = s >= -INSIDE && s <= 1 + INSIDE && t >= -INSIDE && t <= 1 + INSIDE && u >= -INSIDE && u <= 1 + INSIDE;
          weightOf.clear();
          const fade = inside || shape.outside === 'extend' ? 1 : shape.outside === 'falloff' ? field.scaleAt(s, t, u, null, 0) : 0;
          if (fade > 0) {
            bases[0].eval(s, idx[0], w[0], null); bases[1].eval(t, idx[1], w[1], null); bases[2].eval(u, idx[2], w[2], null);
            for (let a = 0; a < bases[0].m; a++) for (let b = 0; b < bases[1].m; b++) for (let c = 0; c < bases[2].m; c++) {
              const weight = w[0][a] * w[1][b] * w[2][c];
              if (weight === 0) continue;
              const q = (idx[0][a] * ny + idx[1][b]) * nz + idx[2][c]; // clamped nodes repeat: add them up
              weightOf.set(q, (weightOf.get(q) ?? 0) + fade * weight);
            }
            if (fade < 1) weightOf.set(n, 1 - fade);
          } else {
            weightOf.set(n, 1);
          }
          const ranked = [...weightOf].filter(([, x]) => x > 0).sort((x, y) => y[1] - x[1]);
          if (ranked.length > influences || ranked.length < weightOf.size) truncated++;
          const kept = ranked.slice(0, influences);
          const total = kept.reduce((sum, [, x]) => sum + x, 0);
          kept.forEach(([joint, weight], e) => {
            jointArrays[e >> 2][4 * v + (e & 3)] = joint;
            weightArrays[e >> 2][4 * v + (e & 3)] = weight / total;
          });
        }
        attributes = [];
        for (let set = 0; set < sets; set++) {
          attributes.push(document.createAccessor().setType('VEC4').setArray(jointArrays[set]).setBuffer(buffer));
          attributes.push(document.createAccessor().setType('VEC4').setArray(weightArrays[set]).setBuffer(buffer));
        }
        done.set(position, attributes);
      }
      for (let set = 0; 2 * set < attributes.length; set++) {
        primitive.setAttribute(`JOINTS_${set}`, attributes[2 * set]).setAttribute(`WEIGHTS_${set}`, attributes[2 * set + 1]);
      }
    }
  }
  addJointAnimation(document, animation, joints.slice(0, n), buffer);
  return { joints: n + 1, vertices, truncated };
}

/** Translation channels for the joints some key moves: LINEAR / STEP / CUBICSPLINE on the control points. */
function addJointAnimation(document: Document, animation: LatticeAnimation, joints: Node[], buffer: ReturnType<Document['createBuffer']>): void {
  const keys = animation.keys, k = keys.length, rest = animation.shape.points;
  const interpolation = k === 1 ? 'STEP' : ({ linear: 'LINEAR', step: 'STEP', smooth: 'CUBICSPLINE' } as const)[animation.interpolation];
  const cubic = interpolation === 'CUBICSPLINE';
  const input = document.createAccessor('times').setType('SCALAR').setBuffer(buffer)
    .setArray(gltfKeyTimes(animation));
  const gltfAnimation = document.createAnimation('lattice skin');
  const tangents = keys.map((_, i) => keyTangent(new Float64Array(k), animation, i));
  joints.forEach((joint, q) => {
    if (keys.every((key) => key.points[3 * q] === rest[3 * q] && key.points[3 * q + 1] === rest[3 * q + 1] && key.points[3 * q + 2] === rest[3 * q + 2])) return;
    const values = new Float32Array((cubic ? 9 : 3) * k);
    keys.forEach((key, i) => {
      const o = (cubic ? 9 : 3) * i + (cubic ? 3 : 0);
      for (let c = 0; c < 3; c++) values[o + c] = key.points[3 * q + c];
      if (!cubic) return;
      for (let c = 0; c < 3; c++) {
        let m = 0;
        for (let e = 0; e < k; e++) m += tangents[i][e] * keys[e].points[3 * q + c];
        values[9 * i + c] = m; values[9 * i + 6 + c] = m;
      }
    });
    const sampler = document.createAnimationSampler().setInput(input).setInterpolation(interpolation)
      .setOutput(document.createAccessor().setType('VEC3').setArray(values).setBuffer(buffer));
    gltfAnimation.addSampler(sampler).addChannel(document.createAnimationChannel().setTargetNode(joint).setTargetPath('translation').setSampler(sampler));
  });
}
