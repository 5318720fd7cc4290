import { FfdError } from '../errors.js';

export interface MeshVolume {
  /** Σ over triangles of a·(b×c)/6: the enclosed volume of a closed mesh, positive for outward-facing triangles. */
  volume: number;
  /** True when every edge (after welding vertices at identical positions) is shared by exactly two triangles in opposite directions. */
  closed: boolean;
  /** Edges that break closedness (used once, more than twice, or twice in the same direction). */
  openEdges: number;
}

/**
 * Signed volume by tetrahedra against the origin, and whether the mesh is closed, so a caller can say
 * "open mesh" instead of showing a meaningless number. The volume is always returned (for an open
 * mesh it depends on the origin). Closedness is the slow part (a sort over the edges); when the
 * positions change but the triangles do not, call `meshClosure` once and `signedVolume` per frame.
 */
export function meshVolume(positions: ArrayLike<number>, index: ArrayLike<number>): MeshVolume {
  const openEdges = meshClosure(positions, index);
  return { volume: signedVolume(positions, index), closed: openEdges === 0, openEdges };
}

/** Σ a·(b×c)/6 over the triangles; `index` is 3 per triangle. */
export function signedVolume(positions: ArrayLike<number>, index: ArrayLike<number>): number {
  checkIndex(positions, index);
  let sum = 0;
  for (let t = 0; t < index.length; t += 3) {
    const a = 3 * index[t], b = 3 * index[t + 1], c = 3 * index[t + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const bx = positions[b], by = positions[b + 1], bz = positions[b + 2];
    const cx = positions[c], cy = positions[c + 1], cz = positions[c + 2];
    sum += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  }
  return sum / 6;
}

/**
 * Number of edges that keep the mesh from being closed and consistently oriented (0: closed).
 * Vertices at exactly the same position are welded first (UV and normal seams split vertices without
 * opening the surface); triangles that collapse to a line or point are skipped.
 */
export function meshClosure(positions: ArrayLike<number>, index: ArrayLike<number>): number {
  checkIndex(positions, index);
  const canon = weld(positions);
  const keys: number[] = [];
  const nv = canon.length;
  for (let t = 0; t < index.length; t += 3) {
    const a = canon[index[t]], b = canon[index[t + 1]], c = canon[index[t + 2]];
    if (a === b || b === c || c === a) continue;
    pushEdge(keys, a, b, nv); pushEdge(keys, b, c, nv); pushEdge(keys, c, a, nv);
  }
  const sorted = Float64Array.from(keys).sort();
  // Each undirected edge must appear exactly as one forward (even key) and one backward (odd key) use.
  let open = 0;
  for (let i = 0; i < sorted.length;) {
    let j = i;
    while (j < sorted.length && Math.floor(sorted[j] / 2) === Math.floor(sorted[i] / 2)) j++;
    if (!(j - i === 2 && sorted[i] % 2 === 0 && sorted[i + 1] % 2 === 1)) open++;
    i = j;
  }
  return open;
}

function pushEdge(keys: number[], a: number, b: number, nv: number): void {
  keys.push(a < b ? 2 * (a * nv + b) : 2 * (b * nv + a) + 1);
}

/** canon[v] = the smallest vertex index with exactly v's position. */
function weld(positions: ArrayLike<number>): Int32Array {
  const n = positions.length / 3;
  const order = Array.from({ length: n }, (_, i) => i);
  order.sort((p, q) => positions[3 * p] - positions[3 * q] || positions[3 * p + 1] - positions[3 * q + 1] || positions[3 * p + 2] - positions[3 * q + 2] || p - q);
  const canon = new Int32Array(n);
  for (let r = 0; r < n; r++) {
    const v = order[r], prev = r > 0 ? order[r - 1] : -1;
    const same = prev >= 0 && positions[3 * v] === positions[3 * prev] && positions[3 * v + 1] === positions[3 * prev + 1] && positions[3 * v + 2] === positions[3 * prev + 2];
    canon[v] = same ? canon[prev] : v;
  }
  return canon;
}

function checkIndex(positions: ArrayLike<number>, index: ArrayLike<number>): void {
  if (positions.length % 3 !== 0) throw new FfdError(`positions: expected 3 numbers per vertex, got ${positions.length}`);
  if (index.length % 3 !== 0) throw new FfdError(`index: expected 3 vertices per triangle, got ${index.length} indices`);
  const n = positions.length / 3;
  for (let i = 0; i < index.length; i++) {
    const v = index[i];
    if (!(v >= 0 && v < n) || !Number.isInteger(v)) throw new FfdError(`index: entry ${i} refers to vertex ${v}, out of range 0..${n - 1}`);
  }
}
