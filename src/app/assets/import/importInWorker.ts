import { ImportCancelled, ModelImportError } from './modelImportError.js';
import type { ImportReply, ImportRequest } from './protocol.js';
import type { SceneArrays } from '../sceneArrays.js';

/**
 * Runs one import request in a module worker. A copy of the bytes is transferred to it (the caller's
 * ArrayBuffer is the document's and stays usable). Progress is the worker's fraction 0..1; aborting `signal` terminates
 * the worker at once and rejects with ImportCancelled. Worker errors come back as ModelImportError with
 * the same text as on the page.
 */
export function importInWorker(request: ImportRequest, onProgress: (fraction: number) => void, signal?: AbortSignal): Promise<SceneArrays | null> {
  return new Promise((resolve, reject) => {
    if (signal?.aborted) {
      reject(new ImportCancelled());
      return;
    }
    const worker = new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module', name: 'model-import' });
    const finish = (): void => {
      worker.terminate();
      signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = (): void => {
      finish();
      reject(new ImportCancelled());
    };
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (event: MessageEvent<ImportReply>) => {
      const reply = event.data;
      if (reply.type === 'progress') onProgress(reply.fraction);
      else if (reply.type === 'done') {
        finish();
        resolve(reply.scene);
      } else {
        finish();
        reject(reply.problem !== undefined ? new ModelImportError(request.fileName, reply.problem) : new Error(reply.message));
      }
    };
    worker.onerror = (event) => {
      finish();
      reject(new Error(`import worker failed: ${event.message || 'could not start'}`));
    };
    // one copy, transferred (the document keeps its ArrayBuffer; cloning it in postMessage cost far more)
    const bytes = request.bytes.slice(0);
    worker.postMessage({ ...request, bytes }, [bytes]);
  });
}
