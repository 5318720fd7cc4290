// The normals' repair path (deformNormals.ts: where the binding's cof(J)·n came out 0 or non-finite) uses the
// weighted Jacobian I + c·∂D/∂X, as the binding does, for per-vertex and indexed normals.
import { describe, expect, it } from 'vitest';
import { Lattice, type BindWeights } from '../../src/core/index.js';
import { deformMesh } from '../../src/io/deformMesh.js';
import type { MeshDocument, NormalRefs } from '../../src/io/meshDocument.js';

interface Doc extends MeshDocument { positions: Float64Array; normals: Float64Array | null; normalRefs: NormalRefs | null }

/**
 * A unit box whose x = 1 face moves to x = −1: D = (−2x, 0, 0), J = diag(−1, 1, 1). At weight ½ the weighted
 * J = I + ½·∂D/∂X = diag(0, 1, 1) folds x flat: cof(J)·(0, 1, 0) = 0, so the normal (0, 1, 0) has no deformed
 * direction and keeps its rest value (as any degenerate normal). The unweighted J would flip it to (0, −1, 0).
 */
function folding(): Lattice {
  const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2], basis: 'bernstein' });
  for (let q = 0; q < lattice.count; q++) {
    const [i] = lattice.ijk(q), p = lattice.getPoint(q);
    if (i === 1) lattice.setPoint(q, [-1, p[1], p[2]]);
  }
  return lattice;
}

describe('deformed normals with weights where cof(J)·n vanishes', () => {
  const weights: BindWeights = { weights: [0.5, 1] };

  it('per-vertex normals: the weighted Jacobian decides (rest normal kept at the fold, flipped at weight 1)', () => {
    const d: Doc = { positions: Float64Array.from([0.5, 0.5, 0.5, 0.5, 0.25, 0.75]), normals: Float64Array.from([0, 1, 0, 0, 1, 0]), normalRefs: null };
    deformMesh(folding(), d, weights);
    expect(Array.from(d.normals!)).toEqual([0, 1, 0, 0, -1, 0]);
    expect(Array.from(d.positions)).toEqual([0, 0.5, 0.5, -0.5, 0.25, 0.75]);
  });

  it('indexed normals (OBJ vn): the same', () => {
    const refs: NormalRefs = { normal: Int32Array.from([0, 1]), vertex: Int32Array.from([0, 1]) } as unknown as NormalRefs;
    const d: Doc = { positions: Float64Array.from([0.5, 0.5, 0.5, 0.5, 0.25, 0.75]), normals: Float64Array.from([0, 1, 0, 0, 2, 0, 1, 0, 0]), normalRefs: refs };
    deformMesh(folding(), d, weights);
    expect(Array.from(d.normals!)).toEqual([0, 1, 0, 0, -2, 0, 1, 0, 0]);
  });
});
