// The Web Worker behind WebParallelEvaluator (messages through comlink): one chunk per call. With
// shared memory the chunk is written into the page's SharedArrayBuffer views and nothing comes
// back; without it the task carries copies of just the chunk, and its target is transferred back.
import * as Comlink from 'comlink';
import type { DeformTarget } from '../core/index.js';
import { evaluateChunk, type ChunkTask } from '../parallel/chunkTask.js';

const api = {
  evaluate(task: ChunkTask, shared: boolean): DeformTarget | undefined {
    evaluateChunk(task);
    if (shared) return undefined;
    const t = task.target, buffers = [t.positions.buffer, t.normals?.buffer, t.detJ?.buffer].filter((b): b is ArrayBuffer => b !== undefined);
    return Comlink.transfer(t, buffers);
  },
};

export type EvaluateWorkerApi = typeof api;

Comlink.expose(api);
