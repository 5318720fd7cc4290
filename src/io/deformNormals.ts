// Normals that follow a deformation: n' ∝ cof(J)·n, scaled back to the length n had. A normal the
// deformation does not turn keeps its exact value (the writers then keep its bytes or text).
import { FfdBinding } from '../core/binding.js';
import { FfdError } from '../core/errors.js';
import { type BindWeights } from '../core/evaluate/pointScale.js';
import { type Lattice } from '../core/lattice.js';
import { weightScale } from '../core/evaluate/pointScale.js';
import type { NormalRefs } from './meshDocument.js';

/**
 * A deformed unit normal this close (per component) to its rest direction is the rest normal: the
 * deformation did not turn it, and rewriting it would only change its last digits. 4 ulps of 1.
 */
const SAME_DIRECTION = 4 * Number.EPSILON;

/**
 * One normal per vertex: `unit` holds the binding's unit normals for `normals` at `at` (the
 * positions the lattice was evaluated at, with `weights`). Returns the new normals.
 */
export function deformVertexNormals(lattice: Lattice, at: Float64Array, normals: Float64Array, unit: Float64Array, weights?: BindWeights): Float64Array {
  repairUnitNormals(lattice, at, normals, unit, (r) => r, weightScale(at.length / 3, weights));
  return keepLengths(normals, unit, null);
}

/**
 * OBJ-style normals indexed separately from vertices (and glTF's, flattened the same way): each
 * (normal, vertex) pair is deformed with the Jacobian at that vertex; a normal used at several
 * vertices gets the normalised mean of its deformed directions (exact when it is used at one
 * place). Unused normals, and normals that no use turns, stay as they are. Returns the new normals.
 */
export function deformIndexedNormals(lattice: Lattice, positions: Float64Array, normals: Float64Array, refs: NormalRefs, weights?: BindWeights): Float64Array {
  const { normal, vertex } = refs;
  const pairs = normal.length;
  const at = new Float64Array(3 * pairs), restNormal = new Float64Array(3 * pairs);
  for (let r = 0; r < pairs; r++) {
    for (let c = 0; c < 3; c++) {
      at[3 * r + c] = positions[3 * vertex[r] + c];
      restNormal[3 * r + c] = normals[3 * normal[r] + c];
    }
  }
  const unit = new Float64Array(3 * pairs);
  // each (vertex, normal) pair takes its vertex's weight
  const w = weights?.weights, pairWeights = w && Float64Array.from(vertex, (v) => w[v]);
  FfdBinding.bind(lattice, at, restNormal, weights && { ...weights, weights: pairWeights }).evaluate(lattice, { positions: new Float64Array(3 * pairs), normals: unit });
  const scale = weightScale(positions.length / 3, weights);
  repairUnitNormals(lattice, at, restNormal, unit, (r) => vertex[r], scale && Float64Array.from(vertex, (v) => scale[v]));
  const count = normals.length / 3;
  const sum = new Float64Array(normals.length);
  /** 1 where some use of the normal turned it. */
  const turnedAt = new Uint8Array(count);
  for (let r = 0; r < pairs; r++) {
    const n = normal[r];
    const o = 3 * r;
    if (!sameDirection(restNormal, length3(restNormal[o], restNormal[o + 1], restNormal[o + 2]), unit, o)) turnedAt[n] = 1;
    for (let c = 0; c < 3; c++) sum[3 * n + c] += unit[3 * r + c];
  }
  return keepLengths(normals, sum, turnedAt);
}

/**
 * Scales each deformed normal to the length of its rest normal (files with unit normals keep unit
 * normals; the few with other lengths keep theirs). A normal the deformation did not turn (with
 * `turnedAt`: one marked 0) keeps its exact rest value; so does a degenerate result (cof(J)·n = 0
 * where the lattice folds space flat).
 */
function keepLengths(rest: Float64Array, deformed: Float64Array, turnedAt: Uint8Array | null): Float64Array {
  for (let o = 0; o < rest.length; o += 3) {
    const restLength = length3(rest[o], rest[o + 1], rest[o + 2]);
    const length = length3(deformed[o], deformed[o + 1], deformed[o + 2]);
    const untouched = turnedAt ? !turnedAt[o / 3] : sameDirection(rest, restLength, deformed, o);
    if (untouched || !(length > 0) || !Number.isFinite(length)) {
      deformed[o] = rest[o]; deformed[o + 1] = rest[o + 1]; deformed[o + 2] = rest[o + 2];
      continue;
    }
    const scale = restLength / length;
    deformed[o] *= scale; deformed[o + 1] *= scale; deformed[o + 2] *= scale;
  }
  return deformed;
}

/** True when unit[o..o+2] is the direction of rest[o..o+2] (length restLength), to SAME_DIRECTION per component. */
function sameDirection(rest: Float64Array, restLength: number, unit: Float64Array, o: number): boolean {
  if (!(restLength > 0) || !Number.isFinite(restLength)) return true; // nothing to turn
  return Math.abs(unit[o] - rest[o] / restLength) <= SAME_DIRECTION
    && Math.abs(unit[o + 1] - rest[o + 1] / restLength) <= SAME_DIRECTION
    && Math.abs(unit[o + 2] - rest[o + 2] / restLength) <= SAME_DIRECTION;
}

/** |(x, y, z)|: a plain square root where the squares cannot over- or underflow, else Math.hypot (slower). */
function length3(x: number, y: number, z: number): number {
  const squares = x * x + y * y + z * z;
  return squares > 1e-290 && squares < 1e290 ? Math.sqrt(squares) : Math.hypot(x, y, z);
}

/**
 * The binding forms cof(J) from J as it is; where J is huge (control points ~1e308 apart, or a
 * 1e-300-thin lattice bent) its cofactors overflow and the "unit" normal comes out 0 or NaN. The
 * direction does not depend on J's scale: such normals are recomputed from J / max|J|. A Jacobian
 * that itself overflows is refused, naming the vertex (vertexOf maps a normal row to it). `scale`
 * (per row: weights × strength, as the binding's): J = I + c·(J₁ − I), J₁ the lattice's own, as
 * the binding forms it (c·∂D/∂X, the weight locally constant).
 */
function repairUnitNormals(
  lattice: Lattice, at: Float64Array, rest: Float64Array, unit: Float64Array, vertexOf: (row: number) => number,
  scale: Float64Array | undefined,
): void {
  const cof = new Float64Array(9);
  for (let o = 0; o < unit.length; o += 3) {
    const squared = unit[o] * unit[o] + unit[o + 1] * unit[o + 1] + unit[o + 2] * unit[o + 2];
    if (squared > 0.5 && squared < 2) continue; // a unit normal: fine
    if (!(length3(rest[o], rest[o + 1], rest[o + 2]) > 0)) continue; // a zero rest normal stays zero
    const J = lattice.jacobian([at[o], at[o + 1], at[o + 2]]);
    const c = scale ? scale[o / 3] : 1;
    if (!(c > 0)) continue; // an untouched point: the binding wrote its rest normal
    if (c !== 1) for (let e = 0; e < 9; e++) J[e] = e % 4 === 0 ? 1 + c * (J[e] - 1) : c * J[e];
    let largest = 0;
    for (let e = 0; e < 9; e++) largest = Math.max(largest, Math.abs(J[e]));
    if (!Number.isFinite(largest)) {
      throw new FfdError(`vertex ${vertexOf(o / 3) + 1}: the lattice's Jacobian overflows float64 there, so its normal cannot be deformed`);
    }
    for (let e = 0; e < 9; e++) J[e] /= largest;
    cofactor(cof, J);
    const x = cof[0] * rest[o] + cof[1] * rest[o + 1] + cof[2] * rest[o + 2];
    const y = cof[3] * rest[o] + cof[4] * rest[o + 1] + cof[5] * rest[o + 2];
    const z = cof[6] * rest[o] + cof[7] * rest[o + 1] + cof[8] * rest[o + 2];
    const length = length3(x, y, z);
    const inverse = length > 0 && Number.isFinite(length) ? 1 / length : 0;
    unit[o] = x * inverse; unit[o + 1] = y * inverse; unit[o + 2] = z * inverse;
  }
}

/** out = cof(m) (row-major 3×3): the inverse-transpose times det, finite for a singular m too. */
function cofactor(out: Float64Array, m: Float64Array): void {
  out[0] = m[4] * m[8] - m[5] * m[7]; out[1] = m[5] * m[6] - m[3] * m[8]; out[2] = m[3] * m[7] - m[4] * m[6];
  out[3] = m[2] * m[7] - m[1] * m[8]; out[4] = m[0] * m[8] - m[2] * m[6]; out[5] = m[1] * m[6] - m[0] * m[7];
  out[6] = m[1] * m[5] - m[2] * m[4]; out[7] = m[2] * m[3] - m[0] * m[5]; out[8] = m[0] * m[4] - m[1] * m[3];
}
