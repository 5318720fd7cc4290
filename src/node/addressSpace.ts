// Each worker thread reserves a large block of address space when it starts (its V8 heap and
// code range: about 590 MB on Node 20, x64), and when the reservation fails under an address-space
// limit (`ulimit -v`) V8 aborts the whole process with SIGTRAP: nothing can catch that. So a pool
// compares the limit with what its workers will reserve before it starts them (Linux: /proc).
import { readFileSync } from 'node:fs';
import { WorkerPoolError } from './workerPool.js';

/** Address space one worker thread reserves as it starts (590 MB measured on Node 20, x64; rounded up). */
export const WORKER_ADDRESS_SPACE = 640 * 2 ** 20;

/**
 * How many worker threads fit under the process's address-space limit, given the texts of
 * /proc/self/limits and /proc/self/status; Infinity without a limit or without /proc.
 */
export function workersThatFit(limits: string | null = proc('limits'), status: string | null = proc('status')): number {
  const limit = limits === null ? null : /^Max address space\s+(\S+)/m.exec(limits)?.[1];
  if (!limit || !/^\d+$/.test(limit)) return Number.POSITIVE_INFINITY; // "unlimited", or unknown
  const used = status === null ? null : /^VmSize:\s+(\d+)\s*kB/m.exec(status)?.[1];
  const free = Number(limit) - (used ? 1024 * Number(used) : 0);
  return Math.max(0, Math.floor(free / WORKER_ADDRESS_SPACE));
}

/** Throws WorkerPoolError when `workers` threads would not fit (see workersThatFit). */
export function checkAddressSpace(workers: number): void {
  const fit = workersThatFit();
  if (workers <= fit) return;
  throw new WorkerPoolError(`the address-space limit (ulimit -v) leaves room for ${fit} worker thread${fit === 1 ? '' : 's'} of about ${WORKER_ADDRESS_SPACE >> 20} MB, not ${workers}`);
}

function proc(name: string): string | null {
  try {
    return readFileSync(`/proc/self/${name}`, 'utf8');
  } catch {
    return null;
  }
}
