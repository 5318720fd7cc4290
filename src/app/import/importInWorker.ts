import { runWorkerJob } from '../jobs/workerJob.js';
import { ImportCancelled, ModelImportError } from './modelImportError.js';
import type { ImportReply, ImportRequest } from './protocol.js';
import type { SceneArrays } from '../assets/sceneArrays.js';

/**
 * Runs one import request in a module worker. A copy of the bytes is transferred to it (the caller's
 * ArrayBuffer is the document's and stays usable). Progress is the worker's fraction 0..1; aborting `signal` terminates
 * the worker at once and rejects with ImportCancelled. Worker errors come back as ModelImportError with
 * the same text as on the page.
 */
export function importInWorker(request: ImportRequest, onProgress: (fraction: number) => void, signal?: AbortSignal): Promise<SceneArrays | null> {
  // one copy, transferred (the document keeps its ArrayBuffer; cloning it in postMessage cost far more)
  const bytes = signal?.aborted ? request.bytes : request.bytes.slice(0);
  return runWorkerJob<ImportReply, SceneArrays | null>({
    start: () => new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module', name: 'model-import' }),
    request: { ...request, bytes },
    transfer: [bytes],
    signal,
    cancelled: () => new ImportCancelled(),
    what: 'import',
    onReply: (reply) => {
      if (reply.type === 'progress') { onProgress(reply.fraction); return undefined; }
      if (reply.type === 'done') return { value: reply.scene };
      return { error: reply.problem !== undefined ? new ModelImportError(request.fileName, reply.problem) : new Error(reply.message) };
    },
  });
}
