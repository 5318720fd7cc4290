import { describe, expect, it } from 'vitest';
import { runWorkerJob, type WorkerJob } from '../../../src/app/jobs/workerJob.js';

type Reply = { type: 'progress'; f: number } | { type: 'done'; v: number } | { type: 'error'; message: string };

/** A stand-in for a module worker: records what it was sent and whether it was terminated. */
class FakeWorker {
  onmessage: ((e: MessageEvent<Reply>) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  sent: { request: unknown; transfer: Transferable[] }[] = [];
  terminated = 0;
  postMessage(request: unknown, transfer: Transferable[]): void { this.sent.push({ request, transfer }); }
  terminate(): void { this.terminated++; }
  reply(r: Reply): void { this.onmessage?.({ data: r } as MessageEvent<Reply>); }
}

function job(worker: FakeWorker, progress: number[], signal?: AbortSignal): WorkerJob<Reply, number> {
  return {
    start: () => worker as unknown as Worker,
    request: { ask: 1 },
    signal,
    cancelled: () => new Error('cancelled!'),
    what: 'test',
    onReply: (r) => {
      if (r.type === 'progress') { progress.push(r.f); return undefined; }
      if (r.type === 'done') return { value: r.v };
      return { error: new Error(r.message) };
    },
  };
}

describe('runWorkerJob', () => {
  it('reports progress, resolves with the result and terminates the worker once', async () => {
    const w = new FakeWorker();
    const progress: number[] = [];
    const p = runWorkerJob(job(w, progress));
    expect(w.sent).toEqual([{ request: { ask: 1 }, transfer: [] }]);
    w.reply({ type: 'progress', f: 0.5 });
    expect(w.terminated).toBe(0);
    w.reply({ type: 'done', v: 42 });
    await expect(p).resolves.toBe(42);
    expect(progress).toEqual([0.5]);
    expect(w.terminated).toBe(1);
  });

  it('rejects with the reply error, and with "<what> worker failed" when the worker throws', async () => {
    const a = new FakeWorker();
    const pa = runWorkerJob(job(a, []));
    a.reply({ type: 'error', message: 'bad data' });
    await expect(pa).rejects.toThrow('bad data');
    const b = new FakeWorker();
    const pb = runWorkerJob(job(b, []));
    b.onerror?.({ message: 'boom' } as ErrorEvent);
    await expect(pb).rejects.toThrow('test worker failed: boom');
    expect([a.terminated, b.terminated]).toEqual([1, 1]);
  });

  it('abort terminates at once and rejects with cancelled(); later replies change nothing', async () => {
    const w = new FakeWorker();
    const controller = new AbortController();
    const p = runWorkerJob(job(w, [], controller.signal));
    controller.abort();
    await expect(p).rejects.toThrow('cancelled!');
    expect(w.terminated).toBe(1);
    w.reply({ type: 'done', v: 1 }); // a reply already in flight
    expect(w.terminated).toBe(1);
  });

  it('an already aborted signal never starts a worker', async () => {
    const controller = new AbortController();
    controller.abort();
    let started = false;
    const p = runWorkerJob({ ...job(new FakeWorker(), [], controller.signal), start: () => { started = true; return new FakeWorker() as unknown as Worker; } });
    await expect(p).rejects.toThrow('cancelled!');
    expect(started).toBe(false);
  });
});
