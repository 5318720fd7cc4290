// Decides a big model's closedness and rest volume off the main thread (the core's meshVolume builds an
// edge map over every triangle: ~150 ms at 300k vertices). One request per worker (VolumeReadout.setMesh).
import { meshVolume, signedVolume } from '../../core/index.js';
import { snapToGrid } from './snapToGrid.js';

/** `rest` and `index` as ModelTriangles has them; the worker snaps its own welded copy. */
export interface ClosednessRequest { rest: Float32Array; index: Uint32Array }
export interface ClosednessReply { closed: boolean; restVolume: number; error?: string }

interface WorkerScope {
  onmessage: ((event: MessageEvent<ClosednessRequest>) => void) | null;
  postMessage(message: ClosednessReply): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = (event: MessageEvent<ClosednessRequest>) => {
  const { rest, index } = event.data;
  try {
    const closed = meshVolume(snapToGrid(rest), index).closed;
    scope.postMessage({ closed, restVolume: closed ? signedVolume(rest, index) : NaN });
  } catch (error) {
    scope.postMessage({ closed: false, restVolume: NaN, error: error instanceof Error ? error.message : String(error) });
  }
};
