// "Export GLB (animated)" of a scene with lattice stacks. The one-lattice bake (animatedExport.ts) writes
// one morph target per key, exact because FFD is linear in one lattice's control points; a stack is not
// (lattice 2 evaluated at lattice 1's output), and each lattice has its own keys, so this bakes FRAMES:
// at every frame of the play range (all lattices' keys, at the animation's fps) each lattice takes its
// pose from its own keys, each mesh goes through its stack on the CPU (StackBinding, as the editor shows
// it), and the result − rest is that frame's morph target; the weights animation is one-hot per frame,
// LINEAR between frames. Lattice copies are posed, so the editor's live lattices are not touched.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { applyPoseAt, parseLattice, stringifyLattice, type Lattice, type LatticeAnimation } from '../../core/index.js';
import { MAX_MORPH_KEYS } from '../../io/morphAnimation.js';
import { collectMeshes } from '../../three/boundMesh.js';
import { objectMeshRange, type SceneModel } from '../model/sceneModel.js';
import { StackBinding } from '../scene/latticeStack.js';
import type { AnimatedLattice } from '../scene/latticeSet.js';

export type { AnimatedLattice };
import { DEFAULT_FPS, playRangeOf } from '../timeline/timelineModel.js';
import { restCopy, type AnimatedGlb } from './animatedExport.js';

/** The frame times baked: every frame of `fps` from the earliest first key to the latest last key (both ends in). */
export function bakeTimes(animations: readonly LatticeAnimation[], fps: number): number[] {
  const range = playRangeOf(animations);
  if (!range) return [animations[0]?.keys[0]?.time ?? 0];
  const [start, end] = range;
  const frames = Math.floor((end - start) * fps + 1e-9);
  if (frames + 2 > MAX_MORPH_KEYS) {
    throw new Error(`the animation spans ${frames + 1} frames at ${fps} fps; a stacked scene bakes one morph target per frame, at most ${MAX_MORPH_KEYS} (lower the fps)`);
  }
  const times = Array.from({ length: frames + 1 }, (_, f) => start + f / fps);
  if (end - times[times.length - 1]! > 1e-9) times.push(end); // a last key off the frame grid
  return times;
}

/**
 * Each mesh's deformed positions (and normals, where the mesh has them) at each of `times`, through its
 * object's stack of `lattices` (ids from `stackOf`): frames[f][mesh].
 */
export function stackFrames(model: SceneModel, lattices: readonly AnimatedLattice[], stackOf: (objectId: string) => readonly string[],
  times: readonly number[]): { positions: Float32Array; normals: Float32Array | null }[][] {
  const copies = new Map(lattices.map((l) => [l.id, { lattice: parseLattice(stringifyLattice(l.lattice)), animation: l.animation }]));
  const inputs = model.deformer.exportInputs().meshes;
  const stacks: Lattice[][] = [];
  for (const o of model.objects) {
    const [start, end] = objectMeshRange(model, o.id)!;
    const stack = stackOf(o.id).map((id) => copies.get(id)?.lattice).filter((l): l is Lattice => l !== undefined);
    for (let m = start; m < end; m++) stacks[m] = stack;
  }
  const bindings = inputs.map((m, i) => new StackBinding(() => stacks[i] ?? [], m.positions, m.normals ?? undefined, m.weights));
  try {
    return times.map((t) => {
      for (const { lattice, animation } of copies.values()) {
        if (animation && animation.shape.points.length === lattice.points.length) applyPoseAt(lattice, animation, t);
      }
      return bindings.map((b, i) => {
        const target = { positions: new Float32Array(inputs[i]!.positions.length), normals: inputs[i]!.normals ? new Float32Array(inputs[i]!.normals!.length) : undefined };
        b.evaluate(stacks[i]?.[0] ?? lattices[0]!.lattice, target);
        return { positions: target.positions, normals: target.normals ?? null };
      });
    });
  } finally {
    for (const b of bindings) b.dispose();
  }
}

/** The stacked scene as a GLB: the rest meshes (root space) with one morph target per frame and its weights animation. */
export async function exportStackedAnimatedGlb(model: SceneModel, lattices: readonly AnimatedLattice[],
  stackOf: (objectId: string) => readonly string[], fps?: number): Promise<AnimatedGlb & { frames: number }> {
  const animations = lattices.map((l) => l.animation).filter((a): a is LatticeAnimation => a !== null);
  const rate = fps ?? animations[0]?.fps ?? DEFAULT_FPS;
  const times = bakeTimes(animations, rate);
  const frames = stackFrames(model, lattices, stackOf, times);
  const group = restCopy(model, false);
  const inputs = model.deformer.exportInputs().meshes;
  const n = times.length;
  const values = new Float32Array(n * n);
  for (let f = 0; f < n; f++) values[f * n + f] = 1;
  const tracks: THREE.KeyframeTrack[] = [];
  let vertices = 0, mostMoved = 0, accessors = 0;
  collectMeshes(group).forEach((mesh, i) => {
    const g = mesh.geometry;
    const rest = inputs[i]!.positions, restNormals = inputs[i]!.normals;
    // the base normals are the ones the stack deformed, so each target's NORMAL is their change
    if (restNormals) g.setAttribute('normal', new THREE.BufferAttribute(Float32Array.from(restNormals), 3));
    else g.computeVertexNormals();
    const delta = (a: Float32Array, b: ArrayLike<number>) => { const d = new Float32Array(a.length); for (let k = 0; k < a.length; k++) d[k] = a[k]! - b[k]!; return d; };
    g.morphAttributes.position = frames.map((fr) => new THREE.BufferAttribute(delta(fr[i]!.positions, rest), 3));
    if (restNormals) g.morphAttributes.normal = frames.map((fr) => new THREE.BufferAttribute(delta(fr[i]!.normals!, restNormals), 3));
    g.morphTargetsRelative = true;
    mesh.updateMorphTargets();
    tracks.push(new THREE.NumberKeyframeTrack(`${mesh.uuid}.morphTargetInfluences`, times as number[], values));
    vertices += rest.length / 3;
    accessors += n * (restNormals ? 2 : 1);
    for (const fr of frames) {
      let moved = 0;
      for (let v = 0; v < rest.length; v += 3) if (fr[i]!.positions[v] !== rest[v] || fr[i]!.positions[v + 1] !== rest[v + 1] || fr[i]!.positions[v + 2] !== rest[v + 2]) moved++;
      mostMoved = Math.max(mostMoved, moved);
    }
  });
  const clip = new THREE.AnimationClip('lattice', -1, tracks);
  const bytes = new Uint8Array(await new GLTFExporter().parseAsync(group, { binary: true, animations: [clip] }) as ArrayBuffer);
  return { frames: n, bytes, report: { primitives: tracks.length, accessors, sparseAccessors: 0, vertices, mostMoved, warnings: [] }, warnings: [] };
}
