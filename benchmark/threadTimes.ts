// CPU time per thread of this process (Linux: /proc/self/task/<tid>/schedstat, nanoseconds on the CPU).
// A thread's counter is brought up to date when it sleeps, so the deltas of worker threads measured
// across a run they start and end asleep are exact (the running main thread's is up to a tick behind:
// use process.cpuUsage for it). Empty where /proc is missing.
import { readdirSync, readFileSync } from 'node:fs';

export type ThreadTimes = Map<string, number>;

export function threadTimes(): ThreadTimes {
  const times: ThreadTimes = new Map();
  let tids: string[];
  try { tids = readdirSync('/proc/self/task'); } catch { return times; }
  for (const tid of tids) {
    try { times.set(tid, Number(readFileSync(`/proc/self/task/${tid}/schedstat`, 'utf8').split(' ')[0]) / 1e6); } catch { /* ended */ }
  }
  return times;
}

/** The busiest `n` threads' CPU ms between two readings (largest first), and the rest together. */
export function busiest(before: ThreadTimes, after: ThreadTimes, n: number): { top: number[]; rest: number } {
  const deltas = [...after].map(([tid, ms]) => ms - (before.get(tid) ?? 0)).sort((a, b) => b - a);
  return { top: deltas.slice(0, n), rest: deltas.slice(n).reduce((s, x) => s + x, 0) };
}
