// Deforms a parsed mesh document by a cage, on one thread: every vertex through a CageBinding
// (bind and evaluation in one pass). What the cage leaves where it was keeps its exact value, and
// an unmoved cage leaves the file as it was.
// Normals are not turned yet (the coordinates' Jacobian is not computed): they are kept, with a warning.
import { CageBinding, FfdError, type CageDocument } from '../core/index.js';
import type { MeshDocument } from '../io/meshDocument.js';

/** Moves `document`'s positions by the cage; returns the warnings to print. */
export function deformByCage(cage: CageDocument, document: MeshDocument): string[] {
  const rest = document.positions;
  const normals = document.normals;
  const warnings = normals && normals.length > 0 ? ['normals are kept as they were: cage deformation does not turn normals yet'] : [];
  // an unmoved cage is the identity: skip the rounding of Σ w p / W, so the file comes back as it was
  if (cage.posed.every((x, i) => x === cage.cage.vertices[i])) return warnings;
  const out = new Float64Array(rest.length);
  CageBinding.bind(cage.cage, rest, cage.coordinates, cage.posed, out);
  for (let i = 0; i < out.length; i++) {
    if (!Number.isFinite(out[i])) throw new FfdError(`vertex ${Math.floor(i / 3) + 1}: the cage moves it to a non-finite position (${out[i]})`);
  }
  for (let i = 0; i < rest.length; i++) if (out[i] !== rest[i]) rest[i] = out[i];
  return warnings;
}
