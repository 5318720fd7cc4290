/**
 * Runs async work one job at a time, in the order asked (model loads, structure edits, undo across
 * models), so a slow job never interleaves with the next. A failed job does not stop the ones after it;
 * its caller gets the rejection.
 */
export class JobQueue {
  private tail: Promise<unknown> = Promise.resolve();

  run<T>(job: () => Promise<T> | T): Promise<T> {
    const p = this.tail.then(job, job);
    this.tail = p.catch(() => undefined);
    return p;
  }

  /** Resolves once every job queued so far has finished (failed or not). */
  idle(): Promise<void> {
    return this.tail.then(() => undefined);
  }
}
