/// <reference lib="webworker" />
// The Web Worker that runs Loop subdivision off the main thread: one request per worker, progress while it
// runs, the result's arrays transferred back. Cancelling terminates the worker (see subdivideInWorker).
import { loopSubdivide } from './loopSubdivide.js';
import { transferablesOf, type SubdivisionReply, type SubdivisionRequest } from './protocol.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;

scope.onmessage = (event: MessageEvent<SubdivisionRequest>) => {
  const { mesh, level, settings } = event.data;
  const post = (reply: SubdivisionReply, transfer: ArrayBuffer[] = []): void => scope.postMessage(reply, transfer);
  try {
    const result = loopSubdivide(mesh, level, settings, { onProgress: (progress) => post({ type: 'progress', progress }) });
    post({ type: 'done', result }, transferablesOf([result.positions, result.normals, result.attributes, result.index]));
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
