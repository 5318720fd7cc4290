// Exactly repeated vertex positions, found once: an STL stores every triangle's corners on their
// own, so a closed mesh holds each point about six times. The evaluation of a point depends on
// that point alone (the threads split the points and agree bit for bit), so evaluating each
// distinct xyz once and copying the result to its repeats gives the same numbers in less time.

export interface Weld {
  /** The distinct xyz triples, in order of first use. */
  readonly unique: Float64Array;
  /** For each vertex, its triple in `unique`. */
  readonly index: Uint32Array;
}

/**
 * The distinct positions (equal bit for bit: 0 and -0 differ) with an index per vertex, or null
 * where none repeats. Open addressing on the six 32-bit words of a triple; no Map (2^24 entries at most).
 */
export function weldPositions(positions: Float64Array): Weld | null {
  const n = positions.length / 3;
  if (n < 2) return null;
  const words = new Uint32Array(positions.buffer, positions.byteOffset, 2 * positions.length);
  let size = 2;
  while (size < 2 * n) size *= 2;
  const mask = size - 1, table = new Int32Array(size).fill(-1);
  const index = new Uint32Array(n), firstOf = new Uint32Array(n);
  let count = 0;
  for (let v = 0; v < n; v++) {
    const w = 6 * v;
    let h = 0x811c9dc5;
    for (let k = 0; k < 6; k++) h = Math.imul(h ^ words[w + k], 0x01000193);
    h ^= h >>> 15;
    for (let slot = h & mask; ; slot = (slot + 1) & mask) {
      const u = table[slot];
      if (u < 0) {
        table[slot] = count;
        firstOf[count] = v;
        index[v] = count++;
        break;
      }
      const f = 6 * firstOf[u];
      if (words[f] === words[w] && words[f + 1] === words[w + 1] && words[f + 2] === words[w + 2]
        && words[f + 3] === words[w + 3] && words[f + 4] === words[w + 4] && words[f + 5] === words[w + 5]) {
        index[v] = u;
        break;
      }
    }
  }
  if (count === n) return null;
  const unique = new Float64Array(3 * count);
  for (let u = 0; u < count; u++) {
    const f = 3 * firstOf[u];
    unique[3 * u] = positions[f];
    unique[3 * u + 1] = positions[f + 1];
    unique[3 * u + 2] = positions[f + 2];
  }
  return { unique, index };
}

/** The per-vertex array of a welded evaluation: row index[v] of `values` (3 per row) for each vertex. */
export function unweld(weld: Weld, values: Float64Array): Float64Array {
  const { index } = weld, out = new Float64Array(3 * index.length);
  for (let v = 0; v < index.length; v++) {
    const u = 3 * index[v];
    out[3 * v] = values[u];
    out[3 * v + 1] = values[u + 1];
    out[3 * v + 2] = values[u + 2];
  }
  return out;
}
