// A piscina pool whose failures are errors its caller catches, never a crash: a worker that fails
// while starting makes piscina emit 'error' on the pool (an uncaught exception without a listener,
// in about half the runs, depending on whether a task had reached the worker yet), and a pool whose
// workers are gone could leave queued tasks waiting. Here every failure rejects every task in flight
// with a WorkerPoolError, so the caller can do the work on its own thread instead.
import { Piscina } from 'piscina';
import { workerScript } from './workerScript.js';

/** The worker threads failed (did not start, died, or have no room): the work was not done. */
export class WorkerPoolError extends Error {
  override readonly name = 'WorkerPoolError';
}

export class WorkerPool {
  readonly size: number;
  private readonly pool: Piscina;
  private failure: WorkerPoolError | null = null;
  private readonly failed: Promise<never>;

  /** `size` workers of the module `script` (see workerScript.ts); `idleTimeout` in ms. */
  constructor(script: string, size: number, idleTimeout: number) {
    const { filename, execArgv } = workerScript(script);
    this.size = size;
    let fail: (error: WorkerPoolError) => void = () => undefined;
    this.failed = new Promise<never>((_, reject) => { fail = reject; });
    this.failed.catch(() => undefined); // nothing may be waiting when it fails
    this.pool = new Piscina({ filename, execArgv, minThreads: size, maxThreads: size, idleTimeout, atomics: 'disabled' });
    this.pool.on('error', (error: unknown) => {
      this.failure ??= poolError(error);
      fail(this.failure);
    });
  }

  /** Runs one task; any failure of the pool rejects it with a WorkerPoolError. */
  run<T>(task: unknown): Promise<T> {
    if (this.failure) return Promise.reject(this.failure);
    const ran = this.pool.run(task).catch((error: unknown) => {
      throw this.failure ?? poolError(error);
    }) as Promise<T>;
    return Promise.race([ran, this.failed]);
  }

  /** Worker threads running now. */
  get threads(): number {
    return this.pool.threads.length;
  }

  /** Stops the workers (a failed pool too: its errors are already reported). */
  async destroy(): Promise<void> {
    await this.pool.destroy().catch(() => undefined);
  }

  /** Stops the workers once their tasks are done. */
  async close(): Promise<void> {
    await this.pool.close().catch(() => undefined);
  }
}

function poolError(error: unknown): WorkerPoolError {
  const message = error instanceof Error ? error.message : String(error);
  return new WorkerPoolError(`a worker thread failed: ${message}`, { cause: error });
}
