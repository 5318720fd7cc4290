// Deforms a parsed mesh document in place with a lattice: positions, then the normals that follow
// the deformation (exactly, with the lattice Jacobian at the vertex they sit at). What the lattice
// leaves where it was keeps its exact value, so an unchanged file is written back byte for byte.
import { FfdBinding } from '../core/binding.js';
import { type BindWeights } from '../core/evaluate/pointScale.js';
import { type DeformTarget } from '../core/deformTarget.js';
import { type Lattice } from '../core/lattice.js';
import { deformIndexedNormals, deformVertexNormals } from './deformNormals.js';
import { checkFinitePositions, checkLocalCoordinates, rangeScale, scaledLattice } from './deformRange.js';
import type { MeshDocument, NormalRefs } from './meshDocument.js';
import { unweld, weldPositions, type Weld } from './weldPositions.js';

/**
 * A full evaluation, as `FfdBinding.bind(lattice, positions, normals).evaluate(lattice, target)`
 * computes it, bit for bit: e.g. latticework/node's ParallelEvaluator on worker threads.
 */
export type FullEvaluation = (lattice: Lattice, positions: Float64Array, normals: Float64Array | undefined, target: DeformTarget,
  weights?: BindWeights) => void | Promise<void>;

/** The document's inputs to the evaluation (scaled into range, see deformRange.ts). */
interface Plan {
  factor: number;
  scaled: Lattice;
  at: Float64Array;
  /** The rest normals evaluated with the positions (one per vertex), or undefined. */
  vertexNormals: Float64Array | undefined;
  /** One per vertex, as given to the binding (the indexed normals take them from their vertex). */
  weights: BindWeights | undefined;
  /** Where `at` holds each distinct rest position once (an STL without weights), else null. */
  weld: Weld | null;
}

/**
 * Moves the document's positions with the lattice and turns its normals with cof(J), keeping each
 * normal's length (see deformNormals.ts for normals shared by several vertices). A vertex the
 * lattice does not move keeps its exact coordinates (-0 included); a normal whose direction the
 * deformation does not change keeps its exact value, so its bytes or text are written back as
 * they were. Inputs near the end of float64's range are evaluated scaled (see deformRange.ts);
 * what would still overflow is an FfdError naming the vertex, and the document is left unchanged.
 */
export function deformMesh(lattice: Lattice, document: MeshDocument, weights?: BindWeights): void {
  deformPlanned(planOf(lattice, document, weights), document);
}

function deformPlanned(plan: Plan, document: MeshDocument): void {
  const { weights } = plan;
  const binding = FfdBinding.bind(plan.scaled, plan.at, plan.vertexNormals, weights);
  // an error names the file's vertex, so it comes from the evaluation of every vertex
  if (plan.weld && !inRange(plan.scaled, binding.localCoordinates)) { deformPlanned(unwelded(plan, document), document); return; }
  checkLocalCoordinates(plan.scaled, binding.localCoordinates);
  const target = targetOf(plan, (n) => new Float64Array(n));
  binding.evaluate(plan.scaled, target);
  finish(plan, document, target);
}

/**
 * deformMesh with the full evaluation done by `evaluate` (e.g. on every core), into shared memory
 * where the platform has it: the document comes out byte-identical to deformMesh's. Where the
 * evaluation leaves float64's range, deformMesh itself is run so the error names the same vertex.
 */
export async function deformMeshWith(lattice: Lattice, document: MeshDocument, evaluate: FullEvaluation, weights?: BindWeights): Promise<void> {
  const plan = planOf(lattice, document, weights);
  const shared = typeof SharedArrayBuffer === 'function';
  const target = targetOf(plan, (n) => (shared ? new Float64Array(new SharedArrayBuffer(8 * n)) : new Float64Array(n)));
  await evaluate(plan.scaled, plan.at, plan.vertexNormals, target, weights);
  const p = target.positions;
  for (let i = 0; i < p.length; i++) {
    if (!Number.isFinite(p[i])) { deformMesh(lattice, document, weights); return; } // throws the one-thread path's error
  }
  finish(plan, document, target);
}

function planOf(lattice: Lattice, document: MeshDocument, weights: BindWeights | undefined): Plan {
  const rest = document.positions;
  const factor = rangeScale(lattice, rest);
  const scaled = scaledLattice(lattice, factor);
  const { normals, normalRefs } = document;
  // weights and normals are per vertex, so only bare repeated points are welded
  const weld = document.repeatsPositions && !weights && !normals ? weldPositions(rest) : null;
  const points = weld ? weld.unique : rest;
  const at = factor === 1 ? points : points.map((x) => x / factor);
  const perVertex = normals !== null && (normalRefs === null || isOnePerVertex(normalRefs, normals.length / 3, rest.length / 3));
  return { factor, scaled, at, vertexNormals: perVertex ? normals : undefined, weights, weld };
}

/** The plan with every vertex evaluated on its own. */
function unwelded(plan: Plan, document: MeshDocument): Plan {
  const rest = document.positions;
  return { ...plan, at: plan.factor === 1 ? rest : rest.map((x) => x / plan.factor), weld: null };
}

/** Whether checkLocalCoordinates passes (without its error, which must name a vertex of the file). */
function inRange(lattice: Lattice, local: Float64Array): boolean {
  try {
    checkLocalCoordinates(lattice, local);
    return true;
  } catch {
    return false;
  }
}

function targetOf(plan: Plan, make: (length: number) => Float64Array): { positions: Float64Array; normals?: Float64Array } {
  return { positions: make(plan.at.length), normals: plan.vertexNormals ? make(plan.vertexNormals.length) : undefined };
}

/** Scales back, checks the range, turns the normals and writes the changed values into the document. */
function finish(plan: Plan, document: MeshDocument, target: { positions: Float64Array; normals?: Float64Array }): void {
  const { factor, scaled, at } = plan;
  const rest = document.positions, { normals, normalRefs } = document;
  const evaluated = target.positions;
  if (factor !== 1) for (let i = 0; i < evaluated.length; i++) evaluated[i] *= factor;
  const deformed = plan.weld ? unweld(plan.weld, evaluated) : evaluated;
  checkFinitePositions(deformed);

  let turned: Float64Array | null = null;
  if (plan.vertexNormals) turned = deformVertexNormals(scaled, at, plan.vertexNormals, target.normals!, plan.weights);
  // Indexed normals are evaluated at the rest positions, so before those are overwritten.
  else if (normals && normalRefs && normalRefs.normal.length > 0) turned = deformIndexedNormals(scaled, at, normals, normalRefs, plan.weights);

  for (let i = 0; i < rest.length; i++) {
    // !== keeps the exact rest value (and its -0) where the lattice adds nothing
    if (deformed[i] !== rest[i]) rest[i] = deformed[i];
  }
  if (turned) normals!.set(turned);
}

/**
 * True when the refs say normal i is used at vertex i and only there (glTF's NORMAL accessors): then
 * one binding does positions and normals, as for refs === null, with the same result.
 */
function isOnePerVertex(refs: NormalRefs, normalCount: number, vertexCount: number): boolean {
  const { normal, vertex } = refs;
  if (normal.length !== vertexCount || normalCount !== vertexCount) return false;
  for (let r = 0; r < normal.length; r++) if (normal[r] !== r || vertex[r] !== r) return false;
  return true;
}
