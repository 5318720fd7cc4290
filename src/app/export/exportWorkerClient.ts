import type { DeformTarget } from '../../core/index.js';
import type { ExportReply, ExportRequest } from './protocol.js';

/** Rejection of a cancelled export (the worker is terminated; nothing is downloaded). */
export class ExportCancelled extends Error {
  constructor() {
    super('export cancelled');
    this.name = 'ExportCancelled';
  }
}

/**
 * One export's worker on the page side: requests go one at a time, progress comes back as a fraction,
 * `signal` aborting terminates the worker at once and rejects the pending request with ExportCancelled.
 * `close()` when done.
 */
export class ExportWorkerClient {
  private readonly worker: Worker;
  private pending: { resolve: (reply: ExportReply) => void; reject: (error: Error) => void } | null = null;
  private readonly onAbort = (): void => this.fail(new ExportCancelled());
  private closed = false;

  constructor(private readonly signal?: AbortSignal, private readonly onProgress?: (fraction: number) => void) {
    this.worker = new Worker(new URL('./exportWorker.ts', import.meta.url), { type: 'module', name: 'latticework-export' });
    this.worker.onmessage = (event: MessageEvent<ExportReply>) => {
      const reply = event.data;
      if (reply.type === 'progress') { this.onProgress?.(reply.fraction); return; }
      const p = this.pending;
      this.pending = null;
      if (reply.type === 'error') p?.reject(new Error(reply.message));
      else p?.resolve(reply);
    };
    this.worker.onerror = (event) => this.fail(new Error(`export worker failed: ${event.message || 'could not start'}`));
    signal?.addEventListener('abort', this.onAbort, { once: true });
  }

  /** Full evaluation of each mesh (root-space rest positions/normals; copies: they are transferred). */
  async evaluate(request: Extract<ExportRequest, { type: 'evaluate' }>): Promise<DeformTarget[]> {
    const buffers = request.meshes.flatMap((m) => [m.positions.buffer, m.normals?.buffer]).filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
    const reply = await this.send(request, buffers);
    if (reply.type !== 'evaluated') throw new Error(`export worker: expected 'evaluated', got '${reply.type}'`);
    return reply.targets;
  }

  /** The written file (a Blob made in the worker) for a 'scene' or 'imported' request. */
  async write(request: Extract<ExportRequest, { type: 'scene' | 'imported' }>, transfer: ArrayBuffer[]): Promise<Blob> {
    const reply = await this.send(request, transfer);
    if (reply.type !== 'written') throw new Error(`export worker: expected 'written', got '${reply.type}'`);
    return reply.blob;
  }

  /** The animated GLB (a Blob made in the worker), its morph-target report and warnings. */
  async bake(request: Extract<ExportRequest, { type: 'animated' }>, transfer: ArrayBuffer[]): Promise<Omit<Extract<ExportReply, { type: 'baked' }>, 'type'>> {
    const reply = await this.send(request, transfer);
    if (reply.type !== 'baked') throw new Error(`export worker: expected 'baked', got '${reply.type}'`);
    return { blob: reply.blob, report: reply.report, warnings: reply.warnings };
  }

  close(): void {
    if (this.closed) return;
    this.closed = true;
    this.signal?.removeEventListener('abort', this.onAbort);
    this.worker.terminate();
  }

  private send(request: ExportRequest, transfer: ArrayBuffer[]): Promise<ExportReply> {
    if (this.signal?.aborted) return Promise.reject(new ExportCancelled());
    if (this.closed) return Promise.reject(new Error('export worker: used after close()'));
    if (this.pending) return Promise.reject(new Error('export worker: one request at a time'));
    return new Promise((resolve, reject) => {
      this.pending = { resolve, reject };
      this.worker.postMessage(request, transfer);
    });
  }

  private fail(error: Error): void {
    const p = this.pending;
    this.pending = null;
    this.close();
    p?.reject(error);
  }
}
