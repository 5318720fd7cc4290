// Fits the lattice to a big model and encodes the GPU backend's per-vertex local coordinates off the main
// thread (fitLattice and encodeLocalCoordinates are each ~150 ms at 300k vertices on the page). The page
// then binds with these (BindHints.local), so its bind is only wrapping. One request per worker.
import { prepareBinding } from './prepareBinding.js';
import type { PrepareReply, PrepareRequest } from './protocol.js';

interface WorkerScope {
  onmessage: ((event: MessageEvent<PrepareRequest>) => void) | null;
  postMessage(message: PrepareReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = (event: MessageEvent<PrepareRequest>) => {
  try {
    const { lattice, local } = prepareBinding(event.data);
    scope.postMessage({ type: 'done', lattice, local }, local ? local.map((a) => a.buffer as ArrayBuffer) : []);
  } catch (error) {
    scope.postMessage({ type: 'error', message: error instanceof Error ? error.message : String(error) }, []);
  }
};
