// Deforms a parsed mesh document in place with a lattice: positions, then the normals that
// follow the deformation (exactly, with the lattice Jacobian at the vertex they sit at).
import { FfdBinding, type Lattice } from '../core/index.js';
import type { MeshDocument } from '../io/meshDocument.js';

export function deformDocument(lattice: Lattice, document: MeshDocument): void {
  const rest = document.positions;
  const deformed = new Float64Array(rest.length);
  const { normals, normalRefs } = document;
  if (normals && !normalRefs) {
    // One normal per vertex: a single binding does both.
    const deformedNormals = new Float64Array(normals.length);
    FfdBinding.bind(lattice, rest, normals).evaluate(lattice, { positions: deformed, normals: deformedNormals });
    keepLengths(normals, deformedNormals);
    normals.set(deformedNormals);
  } else {
    FfdBinding.bind(lattice, rest).evaluate(lattice, { positions: deformed });
    // Normals are moved before the positions: they are evaluated at the rest positions.
    if (normals && normalRefs && normalRefs.normal.length > 0) deformIndexedNormals(lattice, document);
  }
  rest.set(deformed);
}

/**
 * OBJ-style normals indexed separately from vertices: each (normal, vertex) pair is deformed with
 * the Jacobian at that vertex; a normal used at several vertices gets the normalised mean of its
 * deformed directions (exact when it is used at one place). Unused normals stay as they are.
 */
function deformIndexedNormals(lattice: Lattice, document: MeshDocument): void {
  const normals = document.normals!, { normal, vertex } = document.normalRefs!;
  const pairs = normal.length;
  const at = new Float64Array(3 * pairs), restNormal = new Float64Array(3 * pairs);
  for (let r = 0; r < pairs; r++) {
    for (let c = 0; c < 3; c++) {
      at[3 * r + c] = document.positions[3 * vertex[r] + c];
      restNormal[3 * r + c] = normals[3 * normal[r] + c];
    }
  }
  const deformed = new Float64Array(3 * pairs);
  FfdBinding.bind(lattice, at, restNormal).evaluate(lattice, { positions: new Float64Array(3 * pairs), normals: deformed });
  const sum = new Float64Array(normals.length);
  for (let r = 0; r < pairs; r++) {
    for (let c = 0; c < 3; c++) sum[3 * normal[r] + c] += deformed[3 * r + c];
  }
  const used = new Uint8Array(normals.length / 3);
  for (let r = 0; r < pairs; r++) used[normal[r]] = 1;
  for (let n = 0; n < used.length; n++) {
    if (!used[n]) for (let c = 0; c < 3; c++) sum[3 * n + c] = normals[3 * n + c];
  }
  keepLengths(normals, sum);
  normals.set(sum);
}

/**
 * Scales each deformed normal to the length of its rest normal (files with unit normals keep unit
 * normals; the few with other lengths keep theirs). A degenerate result keeps the rest normal.
 */
function keepLengths(rest: Float64Array, deformed: Float64Array): void {
  for (let o = 0; o < rest.length; o += 3) {
    const length = Math.hypot(deformed[o], deformed[o + 1], deformed[o + 2]);
    const restLength = Math.hypot(rest[o], rest[o + 1], rest[o + 2]);
    if (!(length > 0) || !Number.isFinite(length)) {
      deformed[o] = rest[o]; deformed[o + 1] = rest[o + 1]; deformed[o + 2] = rest[o + 2];
      continue;
    }
    const scale = restLength / length;
    deformed[o] *= scale; deformed[o + 1] *= scale; deformed[o + 2] *= scale;
  }
}
