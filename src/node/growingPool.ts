// The pool an evaluator starts on first use and grows when a call needs more workers: a smaller pool
// retires once its tasks are done (the address-space check runs before each start).
import { checkAddressSpace } from './addressSpace.js';
import { WorkerPool } from './workerPool.js';

export class GrowingPool {
  private pool: WorkerPool | undefined;

  constructor(private readonly script: string) {}

  /** A pool of at least `size` workers (the caller passes no more than the work has chunks). */
  ensure(size: number): WorkerPool {
    if (this.pool && this.pool.size >= size) return this.pool;
    checkAddressSpace(size);
    void this.pool?.close();
    this.pool = new WorkerPool(this.script, size, 30_000);
    return this.pool;
  }

  /** Worker threads running now: none before the first `ensure`. */
  get workers(): number {
    return this.pool?.threads ?? 0;
  }

  /** Stops the workers; a later `ensure` starts new ones. */
  async destroy(): Promise<void> {
    const pool = this.pool;
    this.pool = undefined;
    await pool?.destroy();
  }
}
