// Fits the lattice to a big model and encodes the GPU backend's per-vertex local coordinates off the main
// thread (fitLattice and encodeLocalCoordinates are each ~150 ms at 300k vertices on the page). The page
// then binds with these (BindHints.local), so its bind is only wrapping. One request per worker.
import { fitLattice, parseLattice, stringifyLattice } from '../../../core/index.js';
import { encodeLocalCoordinates } from '../../../three/backends/gpu/localAttribute.js';
import type { PrepareReply, PrepareRequest } from './protocol.js';

interface WorkerScope {
  onmessage: ((event: MessageEvent<PrepareRequest>) => void) | null;
  postMessage(message: PrepareReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = (event: MessageEvent<PrepareRequest>) => {
  const { positions, meshVertices, lattice: wanted, encode } = event.data;
  try {
    const text = typeof wanted === 'string' ? wanted : stringifyLattice(fitLattice(positions, wanted));
    // encode against the lattice exactly as the page will parse it
    const lattice = parseLattice(text);
    let local: Float32Array[] | null = null;
    if (encode) {
      local = [];
      let o = 0;
      for (const n of meshVertices) {
        const rest = positions.subarray(3 * o, 3 * (o + n));
        local.push(encodeLocalCoordinates(new Float32Array(3 * n), lattice, rest));
        o += n;
      }
    }
    scope.postMessage({ type: 'done', lattice: text, local }, local ? local.map((a) => a.buffer as ArrayBuffer) : []);
  } catch (error) {
    scope.postMessage({ type: 'error', message: error instanceof Error ? error.message : String(error) }, []);
  }
};
