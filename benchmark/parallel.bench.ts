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

interface Row { case: string; threads: number; points: number; wall_ms: number; best_ms: number; cpu_ms: number; mpoints_per_s: number; speedup: number; best_speedup: number; note: string }

const { values } = parseArgs({ options: { json: { type: 'string' }, sizes: { type: 'string' }, threads: { type: 'string' }, cases: { type: 'string' }, repeats: { type: 'string' }, quick: { type: 'boolean' } } });
const sizes = (values.sizes ?? '1000000').split(',').map(Number);
const cores = availableParallelism();
const threadCounts = (values.threads ?? Array.from({ length: cores }, (_, i) => i + 1).join(',')).split(',').map(Number);
const repeats = values.repeats ? Number(values.repeats) : values.quick ? 2 : 7;
const only = values.cases?.split(',');

// A full collection before the timed runs: each case's setup (point clouds, bindings: hundreds of MB)
// leaves garbage whose concurrent marking would otherwise run on V8's helper threads during the
// first timed runs, taking a core from the workers of an N-thread row while a one-thread row has
// the idle core to spare.
setFlagsFromString('--expose-gc');
const collectGarbage = runInNewContext('gc') as () => void;
const WARM_ROUNDS = 3;

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/**
 * Median and fastest wall ms, median process CPU ms; `threads`: the busiest threads' CPU ms (as many as
 * the row has workers) and the rest of the process's threads.
 */
type Timing = { wall: number; best: number; cpu: number; threads?: { top: number[]; rest: number } };

/** Timed runs per burst; each burst starts with one untimed run (see timeTogether). */
const BURST = 3;

/**
 * Median and fastest wall and median process CPU time (all threads: process.cpuUsage counts the workers
 * too), in ms, of each runner. The runners take turns in bursts, so a one-thread and an N-thread row see
 * the same load on a shared machine; each burst's first run is untimed: it finds one core idle since the
 * other row's burst (a one-thread row leaves the second core idle), and on this VM a core idle for even
 * 30 ms runs the next ~10 ms of work markedly slower (measured: a 2-worker Bernstein-4 evaluation 24 ms
 * after a 30 ms pause, 14 ms back to back), which a sustained run such as `ffd deform` on a big file never
 * sees past its first milliseconds.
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
      await runners[i]();
      for (let b = 0; b < BURST; b++) {
        const th0 = threadTimes(), c0 = process.cpuUsage(), t0 = performance.now();
        await runners[i]();
        wall[i].push(performance.now() - t0);
        const c = process.cpuUsage(c0), th = busiest(th0, threadTimes(), workers[i]);
        cpu[i].push((c.user + c.system) / 1000);
        tops[i].push(th.top); rests[i].push(th.rest);
      }
    }
  }
  return runners.map((_, i) => ({
    wall: median(wall[i]), best: Math.min(...wall[i]), cpu: median(cpu[i]),
    threads: tops[i][0]?.length ? { top: tops[i][0].map((_, k) => median(tops[i].map((t) => t[k] ?? 0))), rest: median(rests[i]) } : undefined,
  }));
}

/** ", busiest threads 19.4 + 19.2 ms CPU (t1/2 = 18.4), rest 0.6": where a tN row's CPU went, against an even share of t1's. */
function threadNote(t: Timing, one: Timing): string {
  if (!t.threads) return '';
  const n = t.threads.top.length;
  return `; busiest threads ${t.threads.top.map((x) => x.toFixed(1)).join(' + ')} ms CPU (t1/${n} = ${(one.cpu / n).toFixed(1)}), rest ${t.threads.rest.toFixed(1)}`;
}

/** Fixed integer work in a worker, one dependency chain (latency-bound, no memory traffic): control-alu. */
const CONTROL_ALU = `const { parentPort } = require('node:worker_threads');
parentPort.on('message', (n) => { let x = 0; for (let i = 0; i < n; i++) x = (x + i * 7) % 1000003; parentPort.postMessage(x); });`;

/**
 * Fixed floating-point work in a worker, eight independent multiply-add chains over an L1-resident array
 * (throughput-bound, as the kernels are): control-fp. Where the machine's two vCPUs share one physical
 * core's FP units (hyperthread siblings on the host, or a neighbour's load there), this row drops towards
 * ×1 while control-alu, which leaves the units mostly idle, stays near ×2.
 */
const CONTROL_FP = `const { parentPort } = require('node:worker_threads');
const a = new Float64Array(2048).map((_, i) => 1 + i * 1e-6);
parentPort.on('message', (n) => {
  let s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
  for (let r = 0; r < n / 2048; r++) for (let i = 0; i < 2048; i += 8) {
    s0 = s0 * 0.999 + a[i]; s1 = s1 * 0.999 + a[i + 1]; s2 = s2 * 0.999 + a[i + 2]; s3 = s3 * 0.999 + a[i + 3];
    s4 = s4 * 0.999 + a[i + 4]; s5 = s5 * 0.999 + a[i + 5]; s6 = s6 * 0.999 + a[i + 6]; s7 = s7 * 0.999 + a[i + 7];
  }
  parentPort.postMessage(s0 + s1 + s2 + s3 + s4 + s5 + s6 + s7);
});`;

/**
 * How much parallelism the machine gives this process right now: the same fixed work on one worker,
 * then split over N, taking turns. On a shared machine (the scheduler's autogroups share the cores
 * between sessions) this bounds what any N-thread row can show; on idle cores it is ≈ N.
 */
async function control(threads: number, source: string, work: number): Promise<{ one: Timing; many: Timing }> {
  const workers = Array.from({ length: threads }, () => new Worker(source, { eval: true }));
  const ask = (w: Worker, n: number) => new Promise((done) => { w.once('message', done); w.postMessage(n); });
  try {
    const [one, many] = await timeTogether([() => ask(workers[0], work), () => Promise.all(workers.map((w) => ask(w, work / threads)))]);
    return { one, many };
  } finally {
    await Promise.all(workers.map((w) => w.terminate()));
  }
}

const rows: Row[] = [];
function record(name: string, threads: number, points: number, t: Timing, base: Timing, note: string): void {
  const row: Row = { case: name, threads, points, wall_ms: t.wall, best_ms: t.best, cpu_ms: t.cpu, mpoints_per_s: points / t.wall / 1000, speedup: base.wall / t.wall, best_speedup: base.best / t.best, note };
  rows.push(row);
  const label = `${name}-t${threads}`;
  console.log(`| ${label.padEnd(30)} | ${String(points).padStart(8)} | ${t.wall.toFixed(1).padStart(8)} | ${t.best.toFixed(1).padStart(8)} | ${t.cpu.toFixed(1).padStart(8)} | ${row.mpoints_per_s.toFixed(2).padStart(7)} | ${('×' + row.speedup.toFixed(2)).padStart(6)} | ${('×' + row.best_speedup.toFixed(2)).padStart(7)} | ${note}`);
}

console.log(`latticework parallel bench — node ${process.version}, ${cores} cores, load average ${loadavg().map((x) => x.toFixed(2)).join(' ')} at start`);
console.log(`median of ${repeats * BURST} runs, the rows of a case taking turns in ${repeats} bursts of 1 untimed + ${BURST} timed runs; rate and speedup (×t1) from the median wall time against the same case's t1 row, best ×t1 from the fastest runs of each (noise only ever adds time); CPU = the process, workers included`);
console.log(`| ${'case'.padEnd(30)} | ${'points'.padStart(8)} | ${'wall ms'.padStart(8)} | ${'best ms'.padStart(8)} | ${'CPU ms'.padStart(8)} | ${'Mpts/s'.padStart(7)} | ${'×t1'.padStart(6)} | ${'best ×t1'.padStart(7)} | what`);
console.log(`|${'-'.repeat(32)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(9)}|${'-'.repeat(8)}|${'-'.repeat(10)}|------`);

for (const threads of threadCounts.filter((t) => t > 1)) {
  const alu = await control(threads, CONTROL_ALU, 40_000_000);
  record('control-alu', 1, 0, alu.one, alu.one, 'fixed integer work on one worker, one dependency chain (no memory traffic)');
  record('control-alu', threads, 0, alu.many, alu.one, `the same work split over ${threads} workers: the parallelism this machine gives now`);
  const fp = await control(threads, CONTROL_FP, 60_000_000);
  record('control-fp', 1, 0, fp.one, fp.one, 'fixed floating-point work on one worker, 8 independent chains (throughput-bound, as the kernels)');
  record('control-fp', threads, 0, fp.many, fp.one, `the same split over ${threads} workers: the FP throughput this machine's cores give now`);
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
    record(name, 1, n, one, one, `${what}; FfdBinding.evaluate, main thread`);
    many.forEach((t, i) => record(name, parallel[i].threads, n, t, one, `ParallelBinding.evaluate, ${parallel[i].threads} workers${threadNote(t, one)}`));
    await Promise.all(parallel.map((p) => p.dispose()));
    const evaluators = [...pools.values()];
    const [oneBind, ...manyBind] = await timeTogether([
      () => FfdBinding.bind(l, positions, rest).evaluate(l, target), ...evaluators.map((pool) => () => pool.evaluate(l, positions, rest, target)),
    ]);
    record(`${name}-bind`, 1, n, oneBind, oneBind, 'FfdBinding.bind + evaluate, main thread (ffd deform --threads 1)');
    manyBind.forEach((t, i) => record(`${name}-bind`, evaluators[i].threads, n, t, oneBind, `ParallelEvaluator.evaluate, ${evaluators[i].threads} workers, ≤ ${evaluators[i].threads * 4} chunks`));
  }
}
await Promise.all([...pools.values()].map((p) => p.destroy()));
console.log(`load average ${loadavg().map((x) => x.toFixed(2)).join(' ')} at the end`);

if (values.json) {
  writeFileSync(values.json, JSON.stringify(rows, null, 2) + '\n');
  console.log(`wrote ${rows.length} rows to ${values.json}`);
}
