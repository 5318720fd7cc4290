import { hash3, tableSizeFor } from './intHash.js';

/**
 * Welds positions closer than `tolerance` (per axis) into one vertex: returns, per input vertex, its welded
 * id (0..count-1, in first-seen order) and the welded positions. A spatial hash of cells `tolerance` wide is
 * searched in the 27 cells around each point, so two points straddling a cell border still weld.
 */
export function weldPositions(positions: Float32Array, tolerance: number): { remap: Uint32Array; positions: Float64Array; count: number } {
  const n = positions.length / 3;
  const remap = new Uint32Array(n);
  const out = new Float64Array(n * 3);
  const size = tableSizeFor(n);
  const mask = size - 1;
  // table slot -> head welded id of that cell's list (-1 empty); cell coordinates per slot
  const heads = new Int32Array(size).fill(-1);
  const cells = new Int32Array(size * 3);
  const next = new Int32Array(n);
  const inv = tolerance > 0 ? 1 / tolerance : 0;
  let count = 0;
  const findSlot = (cx: number, cy: number, cz: number): number => {
    let slot = hash3(cx, cy, cz) & mask;
    while (heads[slot] !== -1 && (cells[3 * slot] !== cx || cells[3 * slot + 1] !== cy || cells[3 * slot + 2] !== cz)) {
      slot = (slot + 1) & mask;
    }
    return slot;
  };
  for (let i = 0; i < n; i++) {
    const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
    const cx = Math.floor(x * inv), cy = Math.floor(y * inv), cz = Math.floor(z * inv);
    let found = -1;
    for (let dx = -1; dx <= 1 && found < 0; dx++) {
      for (let dy = -1; dy <= 1 && found < 0; dy++) {
        for (let dz = -1; dz <= 1 && found < 0; dz++) {
          const slot = findSlot(cx + dx, cy + dy, cz + dz);
          for (let w = heads[slot]; w !== -1; w = next[w]) {
            if (Math.abs(out[3 * w] - x) <= tolerance && Math.abs(out[3 * w + 1] - y) <= tolerance
              && Math.abs(out[3 * w + 2] - z) <= tolerance) {
              found = w;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = count++;
      out[3 * found] = x;
      out[3 * found + 1] = y;
      out[3 * found + 2] = z;
      const slot = findSlot(cx, cy, cz);
      if (heads[slot] === -1) {
        cells[3 * slot] = cx;
        cells[3 * slot + 1] = cy;
        cells[3 * slot + 2] = cz;
      }
      next[found] = heads[slot];
      heads[slot] = found;
    }
    remap[i] = found;
  }
  return { remap, positions: out.slice(0, count * 3), count };
}

/**
 * Face-varying vertices: input vertices that sit on the same welded position AND carry equal attribute
 * values (UV, colour) become one attribute vertex; a UV seam keeps two. Returns the per-input-vertex id
 * and the attribute values per attribute vertex.
 */
export function weldAttributes(positionIds: Uint32Array, attributes: Float32Array, size: number):
  { remap: Uint32Array; values: Float64Array; count: number } {
  const n = positionIds.length;
  const remap = new Uint32Array(n);
  const values = new Float64Array(n * size);
  // hash the float bits (with -0 folded into 0, which === treats as equal)
  const scratch = new Float32Array(1);
  const scratchBits = new Int32Array(scratch.buffer);
  const tableSize = tableSizeFor(n);
  const mask = tableSize - 1;
  const slots = new Int32Array(tableSize).fill(-1); // -> representative input vertex
  let count = 0;
  for (let i = 0; i < n; i++) {
    let h = positionIds[i] | 0;
    for (let k = 0; k < size; k++) {
      scratch[0] = attributes[i * size + k] + 0;
      h = hash3(h, scratchBits[0], k);
    }
    let slot = h & mask;
    let id = -1;
    for (;;) {
      const r = slots[slot];
      if (r === -1) break;
      if (positionIds[r] === positionIds[i] && sameValues(attributes, r * size, i * size, size)) {
        id = remap[r];
        break;
      }
      slot = (slot + 1) & mask;
    }
    if (id < 0) {
      slots[slot] = i;
      id = count++;
      for (let k = 0; k < size; k++) values[id * size + k] = attributes[i * size + k];
    }
    remap[i] = id;
  }
  return { remap, values: values.slice(0, count * size), count };
}

function sameValues(a: Float32Array, i: number, j: number, size: number): boolean {
  for (let k = 0; k < size; k++) if (a[i + k] !== a[j + k]) return false;
  return true;
}
