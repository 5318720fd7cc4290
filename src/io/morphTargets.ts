// Key poses of a lattice animation as glTF morph targets: the document's meshes stay the rest pose,
// and every primitive gets one target per key holding (mesh deformed by that key) − rest, for
// POSITION and NORMAL. FFD is linear in the control points for a fixed binding, so weights wᵢ(t)
// from keyWeights() on these targets reproduce the mesh of poseAt(t) exactly (positions); normals
// blend linearly (first order: glTF has no other way).
//
// The deformation is the core's, in float64, on the same world-space view of the document that
// `ffd deform` uses (gltfMeshDocument): GltfMeshDocument.apply() takes each key's world result back
// into the primitives' own coordinates; the difference to the rest accessor is the target.
import type { Accessor, Document, Primitive } from '@gltf-transform/core';
import { FfdBinding } from '../core/binding.js';
import { keyLattice, keyName, type LatticeAnimation } from '../core/animation/animation.js';
import { MeshFormatError } from './formatError.js';
import { gltfMeshDocument } from './gltf.js';
import { checkMorphAnimation } from './morphAnimation.js';

export interface MorphTargetOptions {
  /**
   * Sparse accessors for targets where fewer than this share of the vertices move
   * (default 1/3; 0 never, > 1 always).
   */
  sparseBelow?: number;
}

export interface MorphTargetReport {
  /** Primitives that got targets. */
  primitives: number;
  /** Target accessors written (POSITION and NORMAL, all keys), and how many of them are sparse. */
  accessors: number;
  sparseAccessors: number;
  /** Vertices of the document and the most any one key moves. */
  vertices: number;
  mostMoved: number;
  warnings: string[];
}

interface AttributeRun {
  accessor: Accessor;
  rest: Float32Array;
  /** The delta accessor of each key. */
  targets: Accessor[];
}

/** Adds one morph target per key to every primitive of `document` (in place). */
export function addMorphTargets(document: Document, animation: LatticeAnimation, options: MorphTargetOptions = {}): MorphTargetReport {
  checkMorphAnimation(animation);
  const sparseBelow = options.sparseBelow ?? 1 / 3;
  const root = document.getRoot();
  const primitives: Primitive[] = [];
  for (const mesh of root.listMeshes()) {
    for (const primitive of mesh.listPrimitives()) {
      if (!primitive.getAttribute('POSITION')) continue;
      if (primitive.listTargets().length > 0) throw new MeshFormatError(`mesh "${mesh.getName() || root.listMeshes().indexOf(mesh)}" already has morph targets; bake onto a mesh without them`);
      primitives.push(primitive);
    }
  }
  const runs = new Map<Accessor, AttributeRun>();
  for (const primitive of primitives) {
    for (const semantic of ['POSITION', 'NORMAL'] as const) {
      const accessor = primitive.getAttribute(semantic);
      if (!accessor || runs.has(accessor)) continue;
      const array = accessor.getArray();
      if (!(array instanceof Float32Array) || accessor.getType() !== 'VEC3') {
        throw new MeshFormatError(`${semantic} accessor "${accessor.getName() || '(unnamed)'}" is not float VEC3 (quantized input): dequantize it first`);
      }
      runs.set(accessor, { accessor, rest: array.slice(), targets: [] });
    }
  }

  const mesh = gltfMeshDocument(document);
  const rest = mesh.positions.slice();
  const positions = new Float64Array(rest.length);
  const binding = FfdBinding.bind(animation.shape, rest);
  // glTF normals are per vertex: normal r sits at vertex normalRefs.vertex[r]
  const refs = mesh.normalRefs, restNormals = mesh.normals?.slice();
  let normalBinding: FfdBinding | undefined, normals: Float64Array | undefined, normalAt: Int32Array | undefined;
  let normalSites: Float64Array | undefined;
  if (refs && restNormals) {
    normalAt = refs.vertex;
    const at = new Float64Array(restNormals.length);
    for (let r = 0; r < normalAt.length; r++) for (let c = 0; c < 3; c++) at[3 * r + c] = rest[3 * normalAt[r] + c];
    normalBinding = FfdBinding.bind(animation.shape, at, restNormals);
    normals = new Float64Array(restNormals.length);
    normalSites = new Float64Array(restNormals.length);
  }

  const buffer = root.listBuffers()[0] ?? document.createBuffer();
  let sparseAccessors = 0, mostMoved = 0;
  animation.keys.forEach((_, i) => {
    const pose = keyLattice(animation, i);
    binding.evaluate(pose, { positions });
    mesh.positions.set(positions);
    let moved = 0;
    for (let v = 0; v < positions.length; v += 3) {
      if (positions[v] !== rest[v] || positions[v + 1] !== rest[v + 1] || positions[v + 2] !== rest[v + 2]) moved++;
    }
    mostMoved = Math.max(mostMoved, moved);
    if (normalBinding && normals && normalSites && restNormals && normalAt && mesh.normals) {
      normalBinding.evaluate(pose, { positions: normalSites, normals });
      // a vertex the lattice leaves in place keeps its normal bit for bit (no rounding-noise delta)
      for (let r = 0; r < normalAt.length; r++) {
        const v = 3 * normalAt[r];
        if (positions[v] === rest[v] && positions[v + 1] === rest[v + 1] && positions[v + 2] === rest[v + 2]) {
          for (let c = 0; c < 3; c++) normals[3 * r + c] = restNormals[3 * r + c];
        }
      }
      mesh.normals.set(normals);
    }
    mesh.apply(); // world → each primitive's coordinates, into the accessors
    for (const run of runs.values()) {
      const now = run.accessor.getArray() as Float32Array;
      const delta = new Float32Array(now.length);
      let nonzero = 0;
      for (let e = 0; e < now.length; e += 3) {
        delta[e] = now[e] - run.rest[e]; delta[e + 1] = now[e + 1] - run.rest[e + 1]; delta[e + 2] = now[e + 2] - run.rest[e + 2];
        if (delta[e] !== 0 || delta[e + 1] !== 0 || delta[e + 2] !== 0) nonzero++;
      }
      // glTF wants at least one stored value in a sparse accessor, so an all-zero target stays dense
      const sparse = nonzero > 0 && nonzero < sparseBelow * (now.length / 3);
      if (sparse) sparseAccessors++;
      run.targets.push(document.createAccessor(`${keyName(animation, i)}`).setType('VEC3').setArray(delta).setBuffer(buffer).setSparse(sparse));
      run.accessor.setArray(run.rest.slice()); // back to rest: apply() only writes what moved
    }
  });

  const names = animation.keys.map((_, i) => keyName(animation, i));
  for (const primitive of primitives) {
    const position = runs.get(primitive.getAttribute('POSITION')!)!;
    const normal = primitive.getAttribute('NORMAL') ? runs.get(primitive.getAttribute('NORMAL')!) : undefined;
    names.forEach((name, i) => {
      const target = document.createPrimitiveTarget(name).setAttribute('POSITION', position.targets[i]);
      if (normal) target.setAttribute('NORMAL', normal.targets[i]);
      primitive.addTarget(target);
    });
  }
  for (const gltfMesh of root.listMeshes()) {
    if (!gltfMesh.listPrimitives().some((p) => p.listTargets().length > 0)) continue;
    gltfMesh.setWeights(names.map(() => 0)); // shown without animation: the rest pose
    gltfMesh.setExtras({ ...gltfMesh.getExtras(), targetNames: names });
  }
  return { primitives: primitives.length, accessors: runs.size * names.length, sparseAccessors, vertices: rest.length / 3, mostMoved, warnings: [...mesh.warnings] };
}
