// npm run bench:parallel [-- --sizes 1000000] [-- --threads 1,2] [-- --cases full-bspline-10,...] [-- --repeats 7] [-- --quick] [-- --json FILE]
// Full evaluation, one thread against N worker threads in the same run, in two forms:
//   NAME-tN          evaluate of a bound point set: FfdBinding (t1, `npm run bench`'s fast path)
//                    against latticework/node's ParallelBinding (tN), shared float32/float64 targets;
//   NAME-bind-tN     bind + evaluate, what `ffd deform` does once per file: FfdBinding.bind + evaluate
//                    (t1) against ParallelEvaluator.evaluate (tN, a warm pool).
import { writeFileSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { availableParallelism, loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { Worker } from 'node:worker_threads';
import { FfdBinding, fitLattice, type BasisKind, type DeformTarget, type Lattice } from '../src/core/index.js';
import { displaceAll, makePoints } from './pointCloud.js';
import { ParallelBinding, ParallelEvaluator, sharedFloat32, sharedFloat64 } from '../src/node/index.js';
import { busiest, threadTimes } from './threadTimes.js';

interface Row { case: string; threads: number; points: number; wall_ms: number; cpu_ms: number; mpoints_per_s: number; speedup: number; note: string }

const { values } = parseArgs({ options: { json: { type: 'string' }, sizes: { type: 'string' }, threads: { type: 'string' }, cases: { type: 'string' }, repeats: { type: 'string' }, quick: { type: 'boolean' } } });
const sizes = (values.sizes ?? '1000000').split(',').map(Number);
const cores = availableParallelism();
const threadCounts = (values.threads ?? Array.from({ length: cores }, (_, i) => i + 1).join(',')).split(',').map(Number);
const repeats = values.repeats ? Number(values.repeats) : values.quick ? 3 : 7;
const only = values.cases?.split(',');

// A full collection before the timed runs: each case's setup (point clouds, bindings: hundreds of MB)
// leaves garbage whose concurrent marking would otherwise run on V8's helper threads during the
// first timed runs, taking a core from the workers of an N-thread row while a one-thread row has
// the idle core to spare.
setFlagsFromString('--expose-gc');
const collectGarbage = runInNewContext('gc') as () => void;
const WARM_ROUNDS = 3;

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Wall and process CPU ms; `threads`: the busiest threads' CPU ms (as many as the row has workers) and the rest of the process's threads. */
type Timing = { wall: number; cpu: number; threads?: { top: number[]; rest: number } };

/**
 * Median wall and process CPU time (all threads: process.cpuUsage counts the workers too), in ms, of
 * each runner; the runners take turns, run by run, so a one-thread and an N-thread row see the same
 * load on a shared machine.
 */
async function timeTogether(runners: Array<() => unknown>, workers: number[] = runners.map(() => 1)): Promise<Timing[]> {
  for (const run of runners) await run(); // warm-up: JIT, pool start, first touch
  collectGarbage();
  // V8's helper threads keep sweeping/marking for the next few runs after a collection (5–15 ms of CPU
  // each, measured): let them finish before the timed runs, in which they would share the cores
  for (let w = 0; w < WARM_ROUNDS; w++) for (const run of runners) await run();
  const wall = runners.map((): number[] => []), cpu = runners.map((): number[] => []);
  const tops = runners.map((): number[][] => []), rests = runners.map((): number[] => []);
  for (let r = 0; r < repeats; r++) {
    for (let i = 0; i < runners.length; i++) {
      const th0 = threadTimes(), c0 = process.cpuUsage(), t0 = performance.now();
      await runners[i]();
      wall[i].push(performance.now() - t0);
      const c = process.cpuUsage(c0), th = busiest(th0, threadTimes(), workers[i]);
      cpu[i].push((c.user + c.system) / 1000);
      tops[i].push(th.top); rests[i].push(th.rest);
    }
  }
  return runners.map((_, i) => ({
    wall: median(wall[i]), cpu: median(cpu[i]),
    threads: tops[i][0]?.length ? { top: tops[i][0].map((_, k) => median(tops[i].map((t) => t[k] ?? 0))), rest: median(rests[i]) } : undefined,
  }));
}

/** ", busiest threads 19.4 + 19.2 ms CPU (t1/2 = 18.4), rest 0.6": where a tN row's CPU went, against an even share of t1's. */
function threadNote(t: Timing, one: Timing): string {
  if (!t.threads) return '';
  const n = t.threads.top.length;
  return `; busiest threads ${t.threads.top.map((x) => x.toFixed(1)).join(' + ')} ms CPU (t1/${n} = ${(one.cpu / n).toFixed(1)}), rest ${t.threads.rest.toFixed(1)}`;
}

/** Fixed integer work in a worker (no memory traffic): the control rows. */
const CONTROL = `const { parentPort } = require('node:worker_threads');
parentPort.on('message', (n) => { let x = 0; for (let i = 0; i < n; i++) x = (x + i * 7) % 1000003; parentPort.postMessage(x); });`;

/**
 * How much parallelism the machine gives this process right now: the same fixed work on one worker,
 * then split over N, taking turns. On a shared machine (the scheduler's autogroups share the cores
 * between sessions) this bounds what any N-thread row can show; on idle cores it is ≈ N.
 */
async function control(threads: number): Promise<{ one: Timing; many: Timing }> {
  const workers = Array.from({ length: threads }, () => new Worker(CONTROL, { eval: true }));
  const ask = (w: Worker, n: number) => new Promise((done) => { w.once('message', done); w.postMessage(n); });
  const work = 40_000_000;
  try {
    const [one, many] = await timeTogether([() => ask(workers[0], work), () => Promise.all(workers.map((w) => ask(w, work / threads)))]);
    return { one, many };
  } finally {
    await Promise.all(workers.map((w) => w.terminate()));
  }
}

const rows: Row[] = [];
function record(name: string, threads: number, points: number, t: Timing, base: number, note: string): void {
  const row: Row = { case: name, threads, points, wall_ms: t.wall, cpu_ms: t.cpu, mpoints_per_s: points / t.wall / 1000, speedup: base / t.wall, note };
  rows.push(row);
  const label = `${name}-t${threads}`;
  console.log(`| ${label.padEnd(30)} | ${String(points).padStart(8)} | ${t.wall.toFixed(1).padStart(8)} | ${t.cpu.toFixed(1).padStart(8)} | ${row.mpoints_per_s.toFixed(2).padStart(7)} | ${('×' + row.speedup.toFixed(2)).padStart(6)} | ${note}`);
}

console.log(`latticework parallel bench — node ${process.version}, ${cores} cores, load average ${loadavg().map((x) => x.toFixed(2)).join(' ')} at start`);
console.log(`median of ${repeats} runs, the rows of a case taking turns run by run; rate and speedup (×t1) from wall time against the same case's t1 row; CPU = the process, workers included`);
console.log(`| ${'case'.padEnd(30)} | ${'points'.padStart(8)} | ${'wall ms'.padStart(8)} | ${'CPU ms'.padStart(8)} | ${'Mpts/s'.padStart(7)} | ${'×t1'.padStart(6)} | what`);
console.log(`|${'-'.repeat(32)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(9)}|${'-'.repeat(8)}|------`);

for (const threads of threadCounts.filter((t) => t > 1)) {
  const { one, many } = await control(threads);
  record('control-alu', 1, 0, one, one.wall, 'fixed integer work on one worker (no memory traffic)');
  record('control-alu', threads, 0, many, one.wall, `the same work split over ${threads} workers: the parallelism this machine gives now`);
}
const pools = new Map(threadCounts.filter((t) => t > 1).map((t) => [t, new ParallelEvaluator({ threads: t })]));
const cases: Array<[string, BasisKind, number, boolean, boolean]> = [
  ['full-bernstein-4', 'bernstein', 4, false, false],
  ['full-bspline-10', 'bspline', 10, false, false],
  ['full-bernstein-4-normals', 'bernstein', 4, true, false],
  ['full-bspline-10-f64', 'bspline', 10, false, true],
];
for (const n of sizes) {
  const { positions, normals } = makePoints(n, sharedFloat64);
  for (const [name, basis, count, withNormals, float64] of cases) {
    if (only && !only.includes(name)) continue;
    const l = fitLattice(positions, { counts: [count, count, count], basis });
    displaceAll(l);
    const make = float64 ? sharedFloat64 : sharedFloat32;
    const target: DeformTarget = { positions: make(3 * n), normals: withNormals ? make(3 * n) : undefined };
    const rest = withNormals ? normals : undefined;
    const what = `${basis} ${count}³${withNormals ? ', + normals' : ''}, ${float64 ? 'float64' : 'float32'} output`;
    const bound = FfdBinding.bind(l, positions, rest);
    const parallel = await Promise.all([...pools.keys()].map((threads) => ParallelBinding.bind(l, positions, rest, { threads })));
    const [one, ...many] = await timeTogether([() => bound.evaluate(l, target), ...parallel.map((p) => () => p.evaluate(l, target))],
      [1, ...parallel.map((p) => p.threads)]);
    record(name, 1, n, one, one.wall, `${what}; FfdBinding.evaluate, main thread`);
    many.forEach((t, i) => record(name, parallel[i].threads, n, t, one.wall, `ParallelBinding.evaluate, ${parallel[i].threads} workers${threadNote(t, one)}`));
    await Promise.all(parallel.map((p) => p.dispose()));
    const evaluators = [...pools.values()];
    const [oneBind, ...manyBind] = await timeTogether([
      () => FfdBinding.bind(l, positions, rest).evaluate(l, target), ...evaluators.map((pool) => () => pool.evaluate(l, positions, rest, target)),
    ]);
    record(`${name}-bind`, 1, n, oneBind, oneBind.wall, 'FfdBinding.bind + evaluate, main thread (ffd deform --threads 1)');
    manyBind.forEach((t, i) => record(`${name}-bind`, evaluators[i].threads, n, t, oneBind.wall, `ParallelEvaluator.evaluate, ${evaluators[i].threads} workers, ≤ ${evaluators[i].threads * 4} chunks`));
  }
}
await Promise.all([...pools.values()].map((p) => p.destroy()));
console.log(`load average ${loadavg().map((x) => x.toFixed(2)).join(' ')} at the end`);

if (values.json) {
  writeFileSync(values.json, JSON.stringify(rows, null, 2) + '\n');
  console.log(`wrote ${rows.length} rows to ${values.json}`);
}
