import { fitLattice, parseLattice, stringifyLattice } from '../../../core/index.js';
import { encodeLocalCoordinates } from '../../../three/backends/gpu/localAttribute.js';
import type { PrepareRequest } from './protocol.js';

/**
 * What the bind-preparation worker computes: the lattice JSON (the given text, or the fit) and, when asked,
 * each mesh's encoded local coordinates against that lattice exactly as the page will parse it.
 */
export function prepareBinding(request: PrepareRequest): { lattice: string; local: Float32Array[] | null } {
  const { positions, meshVertices, lattice: wanted, encode } = request;
  const text = typeof wanted === 'string' ? wanted : stringifyLattice(fitLattice(positions, wanted));
  const lattice = parseLattice(text);
  if (!encode) return { lattice: text, local: null };
  const local: Float32Array[] = [];
  let o = 0;
  for (const n of meshVertices) {
    local.push(encodeLocalCoordinates(new Float32Array(3 * n), lattice, positions.subarray(3 * o, 3 * (o + n))));
    o += n;
  }
  return { lattice: text, local };
}
