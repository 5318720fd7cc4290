// Deforms a parsed mesh document by a cage: every vertex through a CageBinding (bind and evaluation
// in one pass), on this thread or through an evaluation that gives the same result bit for bit
// (latticework/node's ParallelCageEvaluator on worker threads). What the cage leaves where it was
// keeps its exact value, and an unmoved cage leaves the file as it was.
// Normals are not turned yet (the coordinates' Jacobian is not computed): they are kept, with a warning.
import { CageBinding, type CageCoordinates } from '../core/cage/cageBinding.js';
import { FfdError } from '../core/errors.js';
import { type Cage } from '../core/cage/cage.js';
import { type CageDocument } from '../core/cage/cageJson.js';
import type { MeshDocument } from '../io/meshDocument.js';

/** out = points deformed by the cage posed at `posed`, as CageBinding.bind(cage, points, kind, posed, out) writes it. */
export type CageEvaluation = (cage: Cage, kind: CageCoordinates, points: Float64Array, posed: Float64Array, out: Float64Array) => void | Promise<void>;

const onThisThread: CageEvaluation = (cage, kind, points, posed, out) => { CageBinding.bind(cage, points, kind, posed, out); };

/** Moves `document`'s positions by the cage; returns the warnings to print. On failure the document is untouched. */
export async function deformByCage(cage: CageDocument, document: MeshDocument, evaluate: CageEvaluation = onThisThread): Promise<string[]> {
  const rest = document.positions;
  const normals = document.normals;
  const warnings = normals && normals.length > 0 ? ['normals are kept as they were: cage deformation does not turn normals yet'] : [];
  // an unmoved cage is the identity: skip the rounding of Σ w p / W, so the file comes back as it was
  if (cage.posed.every((x, i) => x === cage.cage.vertices[i])) return warnings;
  const out = new Float64Array(rest.length);
  await evaluate(cage.cage, cage.coordinates, rest, cage.posed, out);
  for (let i = 0; i < out.length; i++) {
    if (!Number.isFinite(out[i])) throw new FfdError(`vertex ${Math.floor(i / 3) + 1}: the cage moves it to a non-finite position (${out[i]})`);
  }
  for (let i = 0; i < rest.length; i++) if (out[i] !== rest[i]) rest[i] = out[i];
  return warnings;
}
