// Deforms a parsed mesh document in place with a lattice: positions, then the normals that follow
// the deformation (exactly, with the lattice Jacobian at the vertex they sit at). What the lattice
// leaves where it was keeps its exact value, so an unchanged file is written back byte for byte.
import { FfdBinding, type Lattice } from '../core/index.js';
import { deformIndexedNormals, deformVertexNormals } from './deformNormals.js';
import { checkFinitePositions, checkLocalCoordinates, rangeScale, scaledLattice } from './deformRange.js';
import type { MeshDocument, NormalRefs } from './meshDocument.js';

/**
 * Moves the document's positions with the lattice and turns its normals with cof(J), keeping each
 * normal's length (see deformNormals.ts for normals shared by several vertices). A vertex the
 * lattice does not move keeps its exact coordinates (-0 included); a normal whose direction the
 * deformation does not change keeps its exact value, so its bytes or text are written back as
 * they were. Inputs near the end of float64's range are evaluated scaled (see deformRange.ts);
 * what would still overflow is an FfdError naming the vertex, and the document is left unchanged.
 */
export function deformMesh(lattice: Lattice, document: MeshDocument): void {
  const rest = document.positions;
  const factor = rangeScale(lattice, rest);
  const scaled = scaledLattice(lattice, factor);
  const at = factor === 1 ? rest : rest.map((x) => x / factor);
  const { normals, normalRefs } = document;
  const perVertex = normals !== null && (normalRefs === null || isOnePerVertex(normalRefs, normals.length / 3, rest.length / 3));

  const binding = FfdBinding.bind(scaled, at, perVertex ? normals : undefined);
  checkLocalCoordinates(scaled, binding.localCoordinates);
  const deformed = new Float64Array(rest.length);
  const unit = perVertex ? new Float64Array(normals.length) : undefined;
  binding.evaluate(scaled, { positions: deformed, normals: unit });
  if (factor !== 1) for (let i = 0; i < deformed.length; i++) deformed[i] *= factor;
  checkFinitePositions(deformed);

  let turned: Float64Array | null = null;
  if (perVertex) turned = deformVertexNormals(scaled, at, normals, unit!);
  // Indexed normals are evaluated at the rest positions, so before those are overwritten.
  else if (normals && normalRefs && normalRefs.normal.length > 0) turned = deformIndexedNormals(scaled, at, normals, normalRefs);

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
