// npm run bench [-- --json FILE] [-- --sizes 100000,1000000] [-- --quick]
// Prints, per case, the fast path and the seed's plain triple sum side by side, and their ratio.
import { writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { FfdBinding, fitLattice, type BasisKind, type DeformTarget, type Lattice } from '../src/core/index.js';
import { displaceAll, makePoints } from './pointCloud.js';
import { seedEvalWorld } from './seedReference.js';

interface Row { case: string; points: number; ms: number; mpoints_per_s: number; wall_ms: number; reference_ms: number; ratio: number; note: string }

const { values } = parseArgs({ options: { json: { type: 'string' }, sizes: { type: 'string' }, quick: { type: 'boolean' } } });
const sizes = (values.sizes ?? '100000,1000000').split(',').map(Number);
const repeats = values.quick ? 2 : 5;

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/**
 * Median CPU time of the process per run, in ms (wall time is kept for the table too). These machines
 * are shared: CPU time does not count the time spent waiting for a core, wall time does.
 */
function time(run: () => void, n = repeats): { cpu: number; wall: number } {
  run(); // warm-up (JIT, first-touch allocation)
  const cpu: number[] = [], wall: number[] = [];
  for (let r = 0; r < n; r++) {
    const c0 = process.cpuUsage(), t0 = performance.now();
    run();
    wall.push(performance.now() - t0);
    const c = process.cpuUsage(c0);
    cpu.push((c.user + c.system) / 1000);
  }
  return { cpu: median(cpu), wall: median(wall) };
}

/** The seed evaluates every vertex on every change; measured on a sample and scaled to `points`. */
function referenceMs(l: Lattice, positions: Float64Array, points: number): number {
  const sample = Math.min(points, l.count > 200 ? 2000 : 20000);
  const ms = time(() => {
    for (let p = 0; p < sample; p++) seedEvalWorld(l, [positions[3 * p], positions[3 * p + 1], positions[3 * p + 2]]);
  }, 2).cpu;
  return (ms * points) / sample;
}

const rows: Row[] = [];
/** Drag steps with weights beside the same steps without (issue 18's goal: at most 10 % slower). */
const paired: string[] = [];
function record(name: string, points: number, fast: { cpu: number; wall: number }, ref: number, note: string): void {
  const ms = fast.cpu;
  rows.push({ case: name, points, ms, mpoints_per_s: points / ms / 1000, wall_ms: fast.wall, reference_ms: ref, ratio: ref / ms, note });
  const r = rows[rows.length - 1];
  console.log(`| ${r.case.padEnd(24)} | ${String(points).padStart(8)} | ${ms.toFixed(2).padStart(9)} | ${r.mpoints_per_s.toFixed(2).padStart(7)} | ${r.wall_ms.toFixed(2).padStart(9)} | ${ref.toFixed(0).padStart(9)} | ${('×' + r.ratio.toFixed(0)).padStart(7)} | ${note}`);
}

console.log(`latticework bench — node ${process.version}, one thread, median of ${repeats} runs of CPU time; output buffers are Float32Array (the editor's) unless marked float64`);
console.log(`seed = the report's evaluator (factorials per call, triple sum per vertex), timed on a sample and scaled to the size`);
console.log(`| ${'case'.padEnd(24)} | ${'points'.padStart(8)} | ${'ms'.padStart(9)} | ${'Mpts/s'.padStart(7)} | ${'wall ms'.padStart(9)} | ${'seed ms'.padStart(9)} | ${'ratio'.padStart(7)} | what`);
console.log(`|${'-'.repeat(26)}|${'-'.repeat(10)}|${'-'.repeat(11)}|${'-'.repeat(9)}|${'-'.repeat(11)}|${'-'.repeat(11)}|${'-'.repeat(9)}|------`);
for (const n of sizes) {
  const { positions, normals } = makePoints(n);
  // drag: one control point of a 4×4×4 Bernstein lattice moves per step
  {
    const l = fitLattice(positions, { counts: [4, 4, 4] });
    const b = FfdBinding.bind(l, positions, normals);
    const pos: DeformTarget = { positions: new Float32Array(3 * n) };
    b.evaluate(l, pos);
    const q = l.index(1, 2, 1);
    let step = 0;
    const drag = (target: DeformTarget) => () => {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
      step++;
      b.update(l, [q], target);
    };
    const ref = referenceMs(l, positions, n);
    record('drag-positions', n, time(drag(pos), 10), ref, 'Bernstein 4³, 1 point moved');
    const withNormals: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    b.evaluate(l, withNormals);
    record('drag-normals', n, time(drag(withNormals), 10), ref, 'positions + exact normals');
    // the same drags on a weighted binding (a vertex group: weights in (0, 1], strength 0.8)
    const weights = new Float32Array(n);
    for (let p = 0; p < n; p++) weights[p] = 0.25 + 0.75 * ((p * 2654435761) % 1000) / 1000;
    const wb = FfdBinding.bind(l, positions, normals, { weights, strength: 0.8 });
    const wpos: DeformTarget = { positions: new Float32Array(3 * n) };
    wb.evaluate(l, wpos);
    const wdrag = (target: DeformTarget) => () => {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
      step++;
      wb.update(l, [q], target);
    };
    record('drag-positions-weights', n, time(wdrag(wpos), 10), ref, 'as drag-positions, per-point weights × strength');
    const wnormals: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    wb.evaluate(l, wnormals);
    record('drag-normals-weights', n, time(wdrag(wnormals), 10), ref, 'as drag-normals, per-point weights × strength');
    // the same step with and without weights, alternated so both see the same machine load
    for (const [what, a, b] of [['positions', drag(pos), wdrag(wpos)], ['normals', drag(withNormals), wdrag(wnormals)]] as const) {
      const plain: number[] = [], weighted: number[] = [];
      for (let r = 0; r < 15; r++) { plain.push(time(a, 1).cpu); weighted.push(time(b, 1).cpu); }
      paired.push(`| drag-${what} | ${String(n).padStart(8)} | ${median(plain).toFixed(2).padStart(9)} | ${median(weighted).toFixed(2).padStart(11)} | ${(median(weighted) / median(plain)).toFixed(3).padStart(7)} |`);
    }
  }
  // a local-support lattice's drag (the moved point's buckets re-evaluated), with and without weights
  {
    const l = fitLattice(positions, { counts: [6, 6, 6], basis: 'bspline' });
    const weights = Float32Array.from({ length: n }, (_, p) => 0.25 + 0.75 * ((p * 2654435761) % 1000) / 1000);
    const q = l.index(2, 3, 2);
    let step = 0;
    const stepOf = (b: FfdBinding, target: DeformTarget) => () => {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
      step++;
      b.update(l, [q], target);
    };
    const plain = FfdBinding.bind(l, positions, normals), weighted = FfdBinding.bind(l, positions, normals, { weights, strength: 0.8 });
    const a: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    const c: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    plain.evaluate(l, a); weighted.evaluate(l, c);
    const ms: number[][] = [[], []];
    for (let r = 0; r < 15; r++) { ms[0]!.push(time(stepOf(plain, a), 1).cpu); ms[1]!.push(time(stepOf(weighted, c), 1).cpu); }
    paired.push(`| drag-bspline-6-normals | ${String(n).padStart(8)} | ${median(ms[0]!).toFixed(2).padStart(9)} | ${median(ms[1]!).toFixed(2).padStart(11)} | ${(median(ms[1]!) / median(ms[0]!)).toFixed(3).padStart(7)} |`);
    plain.dispose(); weighted.dispose();
  }
  const full = (name: string, basis: BasisKind, count: number, withNormals = false, float64 = false) => {
    const l = fitLattice(positions, { counts: [count, count, count], basis });
    displaceAll(l);
    const b = FfdBinding.bind(l, positions, normals);
    const Out = float64 ? Float64Array : Float32Array;
    const target: DeformTarget = { positions: new Out(3 * n), normals: withNormals ? new Out(3 * n) : undefined };
    const heavy = basis === 'bernstein' && count >= 10 && n >= 1e6;
    const ms = time(() => b.evaluate(l, target), heavy ? 2 : repeats);
    // the seed has only Bernstein; for other bases the same triple sum over all control points is the plain way
    const ref = referenceMs(basis === 'bernstein' ? l : fitLattice(positions, { counts: [count, count, count] }), positions, n);
    record(name, n, ms, ref, `${basis} ${count}³, every point displaced${withNormals ? ', + normals' : ''}${float64 ? ', float64 output (the CLI)' : ''}`);
  };
  full('full-bernstein-4', 'bernstein', 4);
  full('full-bernstein-4-normals', 'bernstein', 4, true);
  full('full-bernstein-10', 'bernstein', 10);
  full('full-bspline-10', 'bspline', 10);
  full('full-bspline-10-normals', 'bspline', 10, true);
  full('full-bernstein-4-f64', 'bernstein', 4, false, true);
  full('full-bspline-10-f64', 'bspline', 10, false, true);
}

console.log(`\ndrag with weights vs without (median of 15 alternated steps, CPU ms; goal ratio ≤ 1.10)`);
console.log('| case | points | plain ms | weights ms | ratio |');
console.log('|------|--------|----------|------------|-------|');
for (const line of paired) console.log(line);

if (values.json) {
  writeFileSync(values.json, JSON.stringify(rows, null, 2) + '\n');
  console.log(`wrote ${rows.length} rows to ${values.json}`);
}
