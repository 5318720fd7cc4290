/**
 * Per-vertex weights as a document snapshot holds them (Blender's vertex group on the Lattice modifier,
 * plus its strength and invert). The values are cut into chunks of WEIGHT_CHUNK: a snapshot shares the
 * chunks a stroke did not touch with the snapshot before it (the same Float32Array objects), so an undo
 * step costs the chunks it changed, not the whole model, and IndexedDB's structured clone stores a chunk
 * used by many steps once. Immutable, like the rest of the document.
 */
export const WEIGHT_CHUNK = 16384;

export interface WeightsDoc {
  /** Vertices the weights are for (the deformer's vertex order, at the document's subdivision level). */
  count: number;
  /** ceil(count / WEIGHT_CHUNK) chunks, each WEIGHT_CHUNK long but the last; every value in [0, 1]. */
  chunks: readonly Float32Array[];
  strength: number;
  invert: boolean;
}

export function sameWeights(a: WeightsDoc | undefined, b: WeightsDoc | undefined): boolean {
  if (a === b) return true;
  if (!a || !b) return false;
  return a.count === b.count && a.strength === b.strength && a.invert === b.invert
    && a.chunks.length === b.chunks.length && a.chunks.every((c, i) => c === b.chunks[i]);
}

/** The largest vertex count a weights record may claim (the editor's models stay far below). */
const MAX_COUNT = 1 << 28;

/**
 * A weights record read back (IndexedDB gives Float32Arrays; a session file's JSON gives ArrayBuffers),
 * checked field by field; undefined when anything is wrong (the document then has no weights, as one
 * saved before them).
 */
export function weightsFromRecord(x: unknown): WeightsDoc | undefined {
  if (typeof x !== 'object' || x === null) return undefined;
  const r = x as Record<string, unknown>;
  const count = r.count;
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 0 || count > MAX_COUNT) return undefined;
  if (typeof r.strength !== 'number' || !Number.isFinite(r.strength) || typeof r.invert !== 'boolean') return undefined;
  if (!Array.isArray(r.chunks) || r.chunks.length !== Math.ceil(count / WEIGHT_CHUNK)) return undefined;
  const chunks: Float32Array[] = [];
  for (const [i, c] of r.chunks.entries()) {
    const chunk = c instanceof Float32Array ? c
      : Object.prototype.toString.call(c) === '[object ArrayBuffer]' && (c as ArrayBuffer).byteLength % 4 === 0 ? new Float32Array(c as ArrayBuffer) : null;
    const length = Math.min(WEIGHT_CHUNK, count - i * WEIGHT_CHUNK);
    if (!chunk || chunk.length !== length) return undefined;
    for (let k = 0; k < chunk.length; k++) if (!(chunk[k]! >= 0 && chunk[k]! <= 1)) return undefined;
    chunks.push(chunk);
  }
  return { count, chunks, strength: r.strength, invert: r.invert };
}
