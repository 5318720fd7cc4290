import * as THREE from 'three';
import { FfdBinding, Lattice, localToWorld, type BasisKind, type BindWeights, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { weightScale } from '../../../src/core/evaluate/pointScale.js';
import { FieldEvaluator } from '../../../src/core/fieldEvaluator.js';
import { GpuDeformBackend } from '../../../src/three/index.js';
import { randomLattice, rng } from '../../core/helpers.js';
import { shapedCases } from './shapedCases.js';
import type { TfJob } from './transformFeedback.js';

/** One agreement case: a lattice, float32 rest points around it, and what the core (float64) makes of them. */
export interface AgreementCase {
  name: string;
  lattice: Lattice;
  job: TfJob;
  /** The core's float64 result in the mesh's space (ObjectDeformer's mapping when the mesh has a transform). */
  position: Float64Array;
  normal: Float64Array;
  detJ: Float64Array;
  /** Length of the rest lattice's bounding-box diagonal. */
  diagonal: number;
  /** Points the core leaves untouched (c = w′·s·φ ≤ 0, or outside a keep box): the shader must give their rest bits. */
  untouched: number[];
}

export function toBase64(data: Float32Array): string {
  return Buffer.from(data.buffer, data.byteOffset, data.byteLength).toString('base64');
}

export function fromBase64(text: string): Float32Array {
  const bytes = Buffer.from(text, 'base64');
  return new Float32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
}

const KINDS: BasisKind[] = ['bernstein', 'bspline', 'linear', 'catmull-rom'];

/** Points at random local coordinates in [−0.3, 1.3]³ (inside and outside), as float32 world points. */
function randomPoints(lattice: Lattice, random: () => number, n: number): number[] {
  const out: number[] = [];
  for (let p = 0; p < n; p++) {
    const stu: Vec3 = [random() * 1.6 - 0.3, random() * 1.6 - 0.3, random() * 1.6 - 0.3];
    // a third of them near a face or a knot, where float32 rounding could flip the shader's decisions
    if (p % 3 === 0) {
      const a = p % 9 === 0 ? 0 : p % 9 === 3 ? 1 : 2;
      const n1 = lattice.counts[a] - 1;
      const pick = [0, 1, Math.round(random() * n1) / n1][Math.floor(random() * 3)]!;
      stu[a] = pick + [0, 1e-10, -1e-10, 3e-8, -3e-8][Math.floor(random() * 5)]!;
    }
    out.push(...localToWorld(lattice.frame, stu));
  }
  return out;
}

/** On an axis-aligned unit frame at the origin the float32 points can sit on faces and knots exactly. */
function alignedPoints(lattice: Lattice, random: () => number): number[] {
  const specials = [0, -5e-10, 5e-10, -2e-9, 2e-9, 1, Math.fround(1 - 2 ** -24), Math.fround(1 + 2 ** -23), 0.5, 0.25, 1 / 3, 2 / 3, -0.2, 1.2];
  const out: number[] = [];
  for (let p = 0; p < 600; p++) {
    out.push(specials[Math.floor(random() * specials.length)]!, specials[Math.floor(random() * specials.length)]!, specials[Math.floor(random() * specials.length)]!);
  }
  return out;
}

function randomNormals(random: () => number, n: number): Float32Array {
  const out = new Float32Array(3 * n);
  for (let p = 0; p < n; p++) {
    const v = new THREE.Vector3(random() * 2 - 1, random() * 2 - 1, random() * 2 - 1).normalize();
    out[3 * p] = v.x; out[3 * p + 1] = v.y; out[3 * p + 2] = v.z;
  }
  return out;
}

export function diagonalOf(lattice: Lattice): number {
  const box = new THREE.Box3();
  // a cylinder's or sphere's frame units span [−1, 1] across (and a sphere's along U too)
  const kind = lattice.shape.kind, lo = kind === 'box' ? 0 : -1, low = kind === 'sphere' ? -1 : 0;
  for (const c of [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 0, 1], [0, 1, 1], [1, 1, 1]] as Vec3[]) {
    box.expandByPoint(new THREE.Vector3(...localToWorld(lattice.frame, [c[0] || lo, c[1] || lo, c[2] || low])));
  }
  return box.min.distanceTo(box.max);
}

/**
 * Builds the job exactly as the backend binds a mesh: GpuDeformBackend.bind gives the GLSL, the encoded
 * attribute and the texture; `toRoot` (mesh → lattice space) exercises the mesh-transform path.
 */
export function makeCase(name: string, lattice: Lattice, rootPoints: number[], random: () => number, toRoot?: THREE.Matrix4,
  weights?: BindWeights): AgreementCase {
  const n = rootPoints.length / 3;
  const restRoot = new Float32Array(rootPoints);
  const normalsRoot = randomNormals(random, n);
  let meshPositions = restRoot, meshNormals = normalsRoot;
  if (toRoot) {
    // the mesh's own attributes are the root points taken back through toRoot (then bound as given)
    const toLocal = toRoot.clone().invert();
    const nm = new THREE.Matrix3().getNormalMatrix(toLocal);
    meshPositions = new Float32Array(3 * n); meshNormals = new Float32Array(3 * n);
    const v = new THREE.Vector3();
    for (let p = 0; p < n; p++) {
      v.fromArray(restRoot, 3 * p).applyMatrix4(toLocal).toArray(meshPositions, 3 * p);
      v.fromArray(normalsRoot, 3 * p).applyMatrix3(nm).normalize().toArray(meshNormals, 3 * p);
    }
    // and bound as ObjectDeformer binds: mesh attributes through toRoot
    const nmr = new THREE.Matrix3().getNormalMatrix(toRoot);
    for (let p = 0; p < n; p++) {
      v.fromArray(meshPositions, 3 * p).applyMatrix4(toRoot).toArray(restRoot, 3 * p);
      v.fromArray(meshNormals, 3 * p).applyMatrix3(nmr).normalize().toArray(normalsRoot, 3 * p);
    }
  }
  const binding = new GpuDeformBackend().bind(lattice, restRoot, normalsRoot, undefined, weights);
  const R = toRoot ? new THREE.Matrix3().setFromMatrix4(toRoot) : new THREE.Matrix3();
  const Rinv = R.clone().invert();
  const [width, height] = binding.displacements.size;
  const job: TfJob = {
    glsl: binding.glsl, count: n, local: toBase64(binding.local), position: toBase64(meshPositions), normal: toBase64(meshNormals),
    texWidth: width, texHeight: height, texels: toBase64(binding.displacements.texels),
    dual: binding.uniforms.ffdDual.value.elements.slice(), toRoot: R.elements.slice(), toLocal: Rinv.elements.slice(),
    strength: binding.uniforms.ffdStrength.value, invertWeights: binding.uniforms.ffdInvertWeights.value,
    axes: binding.uniforms.ffdAxes.value.elements.slice(), falloffDistance: binding.uniforms.ffdFalloffDistance.value,
  };
  if (weights?.weights) job.weight = toBase64(Float32Array.from(weights.weights));
  const target = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n), detJ: new Float64Array(n) };
  const core = FfdBinding.bind(lattice, restRoot, normalsRoot, weights);
  core.evaluate(lattice, target);
  const field = new FieldEvaluator(lattice), scale = weightScale(n, weights), L = core.localCoordinates;
  const untouched: number[] = [];
  for (let p = 0; p < n; p++) if ((scale && !(scale[p]! > 0)) || !field.moves(L[3 * p]!, L[3 * p + 1]!, L[3 * p + 2]!)) untouched.push(p);
  binding.dispose();
  if (toRoot) {
    // ObjectDeformer's CPU path: positions through toLocal, normals through Rᵀ, normalised
    const toLocal = toRoot.clone().invert();
    const Rt = R.clone().transpose();
    const v = new THREE.Vector3();
    for (let p = 0; p < n; p++) {
      v.fromArray(target.positions, 3 * p).applyMatrix4(toLocal).toArray(target.positions, 3 * p);
      v.fromArray(target.normals, 3 * p).applyMatrix3(Rt).normalize().toArray(target.normals, 3 * p);
    }
  }
  return { name, lattice, job, position: target.positions, normal: target.normals, detJ: target.detJ, diagonal: diagonalOf(lattice), untouched };
}

export function agreementCases(): AgreementCase[] {
  const random = rng(9);
  const cases: AgreementCase[] = [];
  const count = () => 2 + Math.floor(random() * 6);
  for (const kind of KINDS) {
    for (const outside of ['keep', 'extend'] as OutsideMode[]) {
      const lattice = randomLattice(random, [count(), count(), count()], [kind, kind, kind], outside, 0.15);
      cases.push(makeCase(`${kind} ${lattice.counts.join('×')} ${outside}`, lattice, randomPoints(lattice, random, 1200), random));
    }
  }
  const mixed: [BasisKind, BasisKind, BasisKind, OutsideMode][] = [['bernstein', 'bspline', 'catmull-rom', 'keep'], ['linear', 'bernstein', 'bspline', 'extend']];
  for (const [a, b, c, outside] of mixed) {
    const lattice = randomLattice(random, [count(), count(), count()], [a, b, c], outside, 0.15);
    cases.push(makeCase(`${a}/${b}/${c} ${lattice.counts.join('×')} ${outside}`, lattice, randomPoints(lattice, random, 1200), random));
  }
  for (const outside of ['keep', 'extend'] as OutsideMode[]) {
    const lattice = randomLattice(random, [16, 16, 16], ['bernstein', 'bernstein', 'bernstein'], outside, 0.05);
    cases.push(makeCase(`bernstein 16×16×16 ${outside}`, lattice, randomPoints(lattice, random, 1200), random));
  }
  const big: [Vec3, BasisKind, OutsideMode][] = [[[64, 64, 3], 'bspline', 'extend'], [[3, 64, 64], 'catmull-rom', 'keep'], [[64, 2, 2], 'bernstein', 'keep'], [[2, 3, 64], 'linear', 'extend']];
  for (const [counts, kind, outside] of big) {
    const lattice = randomLattice(random, counts, [kind, kind, kind], outside, 0.02);
    cases.push(makeCase(`${kind} ${counts.join('×')} ${outside}`, lattice, randomPoints(lattice, random, 800), random));
  }
  const aligned: [BasisKind, BasisKind, BasisKind, OutsideMode][] = [['linear', 'bspline', 'bernstein', 'keep'], ['bernstein', 'catmull-rom', 'linear', 'extend']];
  for (const [a, b, c, outside] of aligned) {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [4, 3, 5], basis: [a, b, c], outside });
    for (let q = 0; q < lattice.count; q++) {
      const p = lattice.getPoint(q);
      lattice.setPoint(q, [p[0] + 0.08 * (random() - 0.5), p[1] + 0.08 * (random() - 0.5), p[2] + 0.08 * (random() - 0.5)]);
    }
    cases.push(makeCase(`aligned faces/knots ${a}/${b}/${c} ${outside}`, lattice, alignedPoints(lattice, random), random));
  }
  // the format's largest Bernstein lattice: degree 63 on every axis, 64³ texel fetches per point
  const huge = randomLattice(random, [64, 64, 64], ['bernstein', 'bernstein', 'bernstein'], 'extend', 0.01);
  cases.push(makeCase('bernstein 64×64×64 extend', huge, randomPoints(huge, random, 4), random));
  const moved = randomLattice(random, [5, 4, 5], ['bspline', 'bspline', 'bspline'], 'extend', 0.15);
  const toRoot = new THREE.Matrix4().compose(new THREE.Vector3(0.3, -0.2, 0.5), new THREE.Quaternion().setFromEuler(new THREE.Euler(0.4, -0.7, 0.2)), new THREE.Vector3(1.5, 0.7, 1.1));
  cases.push(makeCase('bspline 5×4×5 extend, mesh with a transform', moved, randomPoints(moved, random, 1200), random, toRoot));
  weightedCases(random, cases);
  shapedCases(random, cases, makeCase);
  const rest = new Lattice({ frame: moved.frame, counts: [16, 16, 16], basis: 'bernstein', outside: 'keep' });
  cases.push(makeCase('rest bernstein 16×16×16 (identity)', rest, randomPoints(rest, random, 600), random));
  return cases;
}

/** Weights in [0, 1], a fifth of them exactly 0 or 1 (the untouched and the full points). */
function randomWeights(random: () => number, n: number): Float32Array {
  return Float32Array.from({ length: n }, (_, p) => (p % 10 === 0 ? 0 : p % 10 === 5 ? 1 : random()));
}

/**
 * Per-vertex weights × strength (inverted too), strength alone, and the falloff outside mode (both curves,
 * with and without weights, and with a mesh transform): the points reach 0.6 of the lattice size beyond
 * each face, past the falloff distance, so every part of the shell and the cut-off is read back.
 */
function weightedCases(random: () => number, cases: AgreementCase[]): void {
  const count = () => 3 + Math.floor(random() * 4);
  const wide = (lattice: Lattice, n: number): number[] => {
    const out: number[] = [];
    for (let p = 0; p < n; p++) out.push(...localToWorld(lattice.frame, [random() * 2.2 - 0.6, random() * 2.2 - 0.6, random() * 2.2 - 0.6]));
    return out;
  };
  const kinds: [BasisKind, OutsideMode, BindWeights['strength'], boolean][] = [
    ['bspline', 'extend', 0.7, false], ['bernstein', 'keep', 1.4, true], ['catmull-rom', 'extend', 1, true], ['linear', 'keep', 0.5, false],
  ];
  for (const [kind, outside, strength, invert] of kinds) {
    const lattice = randomLattice(random, [count(), count(), count()], [kind, kind, kind], outside, 0.15);
    const points = randomPoints(lattice, random, 1200);
    const weights = { weights: randomWeights(random, points.length / 3), strength, invertWeights: invert };
    cases.push(makeCase(`weights ${kind} ${lattice.counts.join('×')} ${outside}, strength ${strength}${invert ? ', inverted' : ''}`,
      lattice, points, random, undefined, weights));
  }
  const strong = randomLattice(random, [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'extend', 0.15);
  cases.push(makeCase('strength 0.6 alone, bspline 4×4×4 extend', strong, randomPoints(strong, random, 800), random, undefined, { strength: 0.6 }));
  const falloffs: [BasisKind, BasisKind, BasisKind, 'smooth' | 'linear', boolean][] = [
    ['bspline', 'bspline', 'bspline', 'smooth', false], ['bernstein', 'bernstein', 'bernstein', 'linear', false],
    ['catmull-rom', 'linear', 'bernstein', 'smooth', true], ['linear', 'bspline', 'catmull-rom', 'linear', true],
  ];
  for (const [a, b, c, curve, weighted] of falloffs) {
    const base = randomLattice(random, [count(), count(), count()], [a, b, c], 'extend', 0.15);
    const lattice = base.with({ outside: 'falloff', falloff: { distance: 0.35 * diagonalOf(base), curve } });
    const points = wide(lattice, 1500);
    const weights = weighted ? { weights: randomWeights(random, points.length / 3), strength: 0.8 } : undefined;
    cases.push(makeCase(`falloff ${curve} ${a}/${b}/${c} ${lattice.counts.join('×')}${weighted ? ', weights' : ''}`, lattice, points, random, undefined, weights));
  }
  const moved = randomLattice(random, [4, 5, 4], ['bspline', 'bspline', 'bspline'], 'extend', 0.15);
  const fade = moved.with({ outside: 'falloff', falloff: { distance: 0.3 * diagonalOf(moved) } });
  const toRoot = new THREE.Matrix4().compose(new THREE.Vector3(-0.4, 0.1, 0.3), new THREE.Quaternion().setFromEuler(new THREE.Euler(-0.3, 0.5, 0.9)), new THREE.Vector3(0.8, 1.3, 1.2));
  const points = wide(fade, 1200);
  cases.push(makeCase('falloff smooth bspline 4×5×4, weights, mesh with a transform', fade, points, random, toRoot,
    { weights: randomWeights(random, points.length / 3), strength: 1, invertWeights: true }));
}
