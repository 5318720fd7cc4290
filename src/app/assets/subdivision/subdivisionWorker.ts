// The Web Worker that runs Loop subdivision off the main thread: one request per worker, progress while it
// runs, the finished geometry's arrays (attributes unpacked, bounds computed) transferred back, so the page
// only wraps them. Cancelling terminates the worker (see subdivideInWorker).
import { geometryArrayBuffers, toGeometryArrays } from './geometryArrays.js';
import { loopSubdivide } from './loopSubdivide.js';
import type { SubdivisionReply, SubdivisionRequest } from './protocol.js';

/** The worker's global scope, typed narrowly (the project's lib is DOM; pulling in the webworker lib would retype globals for every file). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<SubdivisionRequest>) => void) | null;
  postMessage(message: SubdivisionReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = (event: MessageEvent<SubdivisionRequest>) => {
  const { mesh, layout, level, settings } = event.data;
  const post = (reply: SubdivisionReply, transfer: ArrayBuffer[] = []): void => scope.postMessage(reply, transfer);
  try {
    const result = loopSubdivide(mesh, level, settings, { onProgress: (progress) => post({ type: 'progress', progress }) });
    const geometry = toGeometryArrays(result, layout);
    post({ type: 'done', geometry }, geometryArrayBuffers(geometry));
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
