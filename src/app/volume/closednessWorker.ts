// Decides a big model's closedness and rest volume off the main thread (the core's meshVolume builds an
// edge map over every triangle: ~150 ms at 300k vertices). One request per worker (VolumeReadout.setMesh).
import { meshVolume, signedVolume } from '../../core/index.js';
import { restVolumeOf, type ObjectVolume } from './objectVolumes.js';
import { snapToGrid } from './snapToGrid.js';

/** `rest` and `index` as ModelTriangles has them; the worker snaps its own welded copy. */
export interface ClosednessRequest { rest: Float32Array; index: Uint32Array; objects?: readonly { start: number; end: number }[] }
/** `objects`: each requested object's own closedness and rest volume, in the request's order. */
export interface ClosednessReply { closed: boolean; restVolume: number; objects?: ObjectVolume[]; error?: string }

interface WorkerScope {
  onmessage: ((event: MessageEvent<ClosednessRequest>) => void) | null;
  postMessage(message: ClosednessReply): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = (event: MessageEvent<ClosednessRequest>) => {
  const { rest, index, objects } = event.data;
  try {
    const welded = snapToGrid(rest);
    const closed = meshVolume(welded, index).closed;
    const each = objects?.map((o) => restVolumeOf(welded, rest, index.subarray(o.start, o.end)));
    scope.postMessage({ closed, restVolume: closed ? signedVolume(rest, index) : NaN, objects: each });
  } catch (error) {
    scope.postMessage({ closed: false, restVolume: NaN, error: error instanceof Error ? error.message : String(error) });
  }
};
