/** What a one-shot worker's reply means: the result, a failure, or (undefined) not yet (progress). */
export type ReplyOutcome<T> = { value: T } | { error: Error } | undefined;

export interface WorkerJob<Reply, T> {
  /**
   * Starts the worker. A factory at the call site, because bundlers find module workers only in the
   * literal form `new Worker(new URL('./w.ts', import.meta.url), { type: 'module' })`.
   */
  start(): Worker;
  request: unknown;
  transfer?: Transferable[];
  /** Turns each reply into an outcome (and reports progress on the way). */
  onReply(reply: Reply): ReplyOutcome<T>;
  /** Aborting terminates the worker at once and rejects with `cancelled()`. */
  signal?: AbortSignal;
  cancelled(): Error;
  /** Names the worker in "<what> worker failed: …" when it cannot start or throws. */
  what: string;
}

/**
 * Runs one request in a fresh worker and terminates it once the job settles (done, failed or
 * cancelled): the import, bind-prepare and subdivision jobs. Nothing is left running after Cancel.
 */
export function runWorkerJob<Reply, T>(job: WorkerJob<Reply, T>): Promise<T> {
  return new Promise((resolve, reject) => {
    const { signal } = job;
    if (signal?.aborted) {
      reject(job.cancelled());
      return;
    }
    const worker = job.start();
    const finish = (): void => {
      worker.onmessage = null; // a reply already in flight changes nothing
      worker.onerror = null;
      worker.terminate();
      signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = (): void => {
      finish();
      reject(job.cancelled());
    };
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (event: MessageEvent<Reply>) => {
      let outcome: ReplyOutcome<T>;
      try {
        outcome = job.onReply(event.data);
      } catch (error) {
        outcome = { error: error instanceof Error ? error : new Error(String(error)) };
      }
      if (!outcome) return;
      finish();
      if ('error' in outcome) reject(outcome.error);
      else resolve(outcome.value);
    };
    worker.onerror = (event) => {
      finish();
      reject(new Error(`${job.what} worker failed: ${event.message || 'could not start'}`));
    };
    worker.postMessage(job.request, job.transfer ?? []);
  });
}
