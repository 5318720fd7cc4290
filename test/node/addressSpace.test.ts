// How many worker threads fit under `ulimit -v`, read from /proc texts: V8 aborts the process when a
// worker cannot reserve its address space, so pools check first.
import { describe, expect, it } from 'vitest';
import { WORKER_ADDRESS_SPACE, workersThatFit } from '../../src/node/addressSpace.js';

const limits = (soft: string) => `Limit                     Soft Limit           Hard Limit           Units     \nMax cpu time              unlimited            unlimited            seconds   \nMax address space         ${soft}            unlimited            bytes     \n`;
const status = (kB: number) => `Name:\tnode\nVmPeak:\t 9999999 kB\nVmSize:\t ${kB} kB\nVmRSS:\t 50000 kB\n`;

describe('workersThatFit', () => {
  it('is unbounded without a limit or without /proc', () => {
    expect(workersThatFit(limits('unlimited'), status(1_000_000))).toBe(Number.POSITIVE_INFINITY);
    expect(workersThatFit(null, null)).toBe(Number.POSITIVE_INFINITY);
  });

  it('counts the whole workers that fit in what the limit leaves', () => {
    const used = 1_040_000; // kB, a deform process before its pool starts
    const limit = (n: number) => String(1024 * used + n * WORKER_ADDRESS_SPACE);
    expect(workersThatFit(limits(limit(0)), status(used))).toBe(0);
    expect(workersThatFit(limits(limit(2.5)), status(used))).toBe(2);
    expect(workersThatFit(limits(limit(3)), status(used))).toBe(3);
    expect(workersThatFit(limits(String(1024 * used - 1)), status(used))).toBe(0);
    expect(workersThatFit(limits(String(1.5 * 2 ** 30)), null)).toBe(Math.floor(1.5 * 2 ** 30 / WORKER_ADDRESS_SPACE));
  });
});
