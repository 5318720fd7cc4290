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
 * mesh it depends on the origin). Closedness is the slower part (welding, then an adjacency pass); when the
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
  const canon = weld(positions), nv = canon.length;
  // outgoing directed edges a→b per (welded) vertex, in compressed rows
  const start = new Int32Array(nv + 1);
  const live = (t: number): boolean => {
    const a = canon[index[t]], b = canon[index[t + 1]], c = canon[index[t + 2]];
    return a !== b && b !== c && c !== a; // a triangle collapsed to a line or point adds no surface
  };
  for (let t = 0; t < index.length; t += 3) {
    if (!live(t)) continue;
    for (let e = 0; e < 3; e++) start[canon[index[t + e]] + 1]++;
  }
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  const fill = start.slice(0, nv), out = new Int32Array(start[nv]);
  for (let t = 0; t < index.length; t += 3) {
    if (!live(t)) continue;
    for (let e = 0; e < 3; e++) out[fill[canon[index[t + e]]]++] = canon[index[t + (e + 1) % 3]];
  }
  const uses = (a: number, b: number): number => {
    let n = 0;
    for (let i = start[a]; i < start[a + 1]; i++) if (out[i] === b) n++;
    return n;
  };
  // each undirected edge must be used exactly once a→b and once b→a
  let open = 0;
  for (let a = 0; a < nv; a++) {
    for (let i = start[a]; i < start[a + 1]; i++) {
      const b = out[i];
      let first = true;
      for (let j = start[a]; j < i; j++) if (out[j] === b) { first = false; break; }
      if (!first) continue;
      const forward = uses(a, b), backward = uses(b, a);
      // count the edge once: from its smaller end, or from this end when the other never uses it
      if ((a < b || backward === 0) && !(forward === 1 && backward === 1)) open++;
    }
  }
  return open;
}

/** canon[v] = the first vertex with exactly v's position: an open-addressing hash on the coordinates' bits. */
function weld(positions: ArrayLike<number>): Int32Array {
  const n = positions.length / 3;
  const canon = new Int32Array(n);
  let size = 1;
  while (size < 2 * n) size *= 2;
  const table = new Int32Array(size).fill(-1), mask = size - 1;
  const xyz = new Float64Array(3), bits = new Uint32Array(xyz.buffer);
  for (let v = 0; v < n; v++) {
    const x = positions[3 * v], y = positions[3 * v + 1], z = positions[3 * v + 2];
    xyz[0] = x === 0 ? 0 : x; xyz[1] = y === 0 ? 0 : y; xyz[2] = z === 0 ? 0 : z; // −0 and 0 are the same point
    let h = 0x811c9dc5;
    for (let w = 0; w < 6; w++) h = Math.imul(h ^ bits[w], 0x01000193);
    h ^= h >>> 15;
    for (let slot = h & mask; ; slot = (slot + 1) & mask) {
      const u = table[slot];
      if (u < 0) { table[slot] = v; canon[v] = v; break; }
      if (positions[3 * u] === x && positions[3 * u + 1] === y && positions[3 * u + 2] === z) { canon[v] = u; break; }
    }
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
