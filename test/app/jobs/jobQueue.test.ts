import { describe, expect, it } from 'vitest';
import { JobQueue } from '../../../src/app/jobs/jobQueue.js';

function deferred(): { promise: Promise<void>; resolve: () => void } {
  let resolve!: () => void;
  const promise = new Promise<void>((r) => { resolve = r; });
  return { promise, resolve };
}

describe('JobQueue', () => {
  it('starts a job only after the one before it has finished, in the order asked', async () => {
    const q = new JobQueue();
    const log: string[] = [];
    const gate = deferred();
    const a = q.run(async () => { log.push('a start'); await gate.promise; log.push('a end'); return 1; });
    const b = q.run(() => { log.push('b'); return 2; });
    await Promise.resolve();
    await Promise.resolve();
    expect(log).toEqual(['a start']);
    gate.resolve();
    expect(await a).toBe(1);
    expect(await b).toBe(2);
    expect(log).toEqual(['a start', 'a end', 'b']);
  });

  it('a failing job rejects for its caller and does not stop the next', async () => {
    const q = new JobQueue();
    const failed = q.run(async () => { throw new Error('boom'); });
    const next = q.run(async () => 'ran');
    await expect(failed).rejects.toThrow('boom');
    expect(await next).toBe('ran');
  });

  it('idle() waits for everything queued so far', async () => {
    const q = new JobQueue();
    let done = 0;
    for (let i = 0; i < 3; i++) void q.run(async () => { await Promise.resolve(); done++; });
    void q.run(async () => { throw new Error('ignored'); }).catch(() => undefined);
    await q.idle();
    expect(done).toBe(3);
  });
});
