// npm run bench:cage [-- --sizes 100000,1000000] [-- --runs 3] [-- --kinds mvc,green] [-- --threads 1,2]
// Cage deformation on one thread, plain JS: bind (one full pass: the per-point normalisation and
// classification), a full evaluation with every cage vertex moved, and an edit moving one cage
// vertex, for mean value and Green coordinates, on a UV sphere grid of radius 0.8 inside a
// 320-triangle cage (the icosahedron subdivided twice, radius 1), beside the plain references
// (timed on a few hundred points, scaled to N) and Blender 3.4's Mesh Deform from issue 19. Then
// bind + first evaluation through latticework/node's ParallelCageEvaluator per thread count (a
// fresh pool each run, its start included, as one `ffd deform --cage` pays it).
import { availableParallelism, loadavg } from 'node:os';
import { performance } from 'node:perf_hooks';
import { parseArgs } from 'node:util';
import { CageBinding, CAGE_BYTES_PER_POINT, greenDeformReference, mvcDeformReference, type CageCoordinates, type Vec3 } from '../src/core/index.js';
import { ParallelCageEvaluator } from '../src/node/index.js';
import { icosphere } from '../test/core/cage/cages.js';
import { sphere } from './cliMeshes.js';

const { values } = parseArgs({ options: { sizes: { type: 'string' }, runs: { type: 'string' }, kinds: { type: 'string' }, threads: { type: 'string' } } });
const kinds = (values.kinds ?? 'mvc,green').split(',') as CageCoordinates[];
const sizes = (values.sizes ?? '100000,1000000').split(',').map(Number);
const runs = Number(values.runs ?? 3);
const threadCounts = (values.threads ?? '1,2').split(',').map(Number);
const cage = icosphere(2);
const posed = cage.vertices.map((x, i) => x * (1 + 0.1 * Math.sin(i)));
// CPU ms of this thread's process (user + system): on a shared machine the wall time also counts
// the other processes' turns; both are printed, wall (CPU).
const cpuMs = (): number => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
let lastCpu = 0;
const time = (work: () => void): number => { const t = performance.now(), c = cpuMs(); work(); lastCpu = cpuMs() - c; return performance.now() - t; };
/** Runs `work` `times` times: the median wall ms and the CPU ms of that same run. */
function medianTimed(times: number, work: () => void): string {
  const runs = Array.from({ length: times }, () => [time(work), lastCpu]).sort((a, b) => a[0] - b[0]);
  const [wall, cpu] = runs[Math.floor(times / 2)];
  return `${wall < 100 ? wall.toFixed(1) : wall.toFixed(0)} (${cpu < 100 ? cpu.toFixed(1) : cpu.toFixed(0)})`;
}
const BLENDER: Record<number, string> = { 100000: '4600 / 18', 1000000: '16000 / 353' };

function grid(n: number): Float64Array {
  const side = Math.round(Math.sqrt(n));
  const s = sphere(side, side).positions, out = new Float64Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = 0.8 * s[i];
  return out;
}

function referenceMsPerPoint(kind: CageCoordinates, points: Float64Array): number {
  const count = Math.min(200, points.length / 3), deform = kind === 'mvc' ? mvcDeformReference : greenDeformReference;
  const ms = time(() => { for (let i = 0; i < count; i++) deform(cage, posed, [points[3 * i], points[3 * i + 1], points[3 * i + 2]] as Vec3); });
  return ms / count;
}

console.log(`cage deform, ${cage.triangles.length / 3}-triangle cage (${cage.vertices.length / 3} vertices), one thread, plain JS; median of ${runs}; node ${process.version}, ${availableParallelism()} cores, load ${loadavg()[0].toFixed(2)}`);
console.log(`binding memory: ${CAGE_BYTES_PER_POINT} bytes per point (no weight table; a dense one is ${cage.vertices.length / 3 * 4} B a point as float32)\n`);
console.log('| points | coordinates | bind ms (CPU) | full evaluation ms (CPU) | one-vertex edit ms (CPU) | reference full evaluation ms, scaled | Blender Mesh Deform bind / edit ms |');
console.log('|---:|---|---:|---:|---:|---:|---:|');
for (const n of sizes) {
  const points = grid(n), count = points.length / 3, out = new Float64Array(points.length);
  for (const kind of kinds) {
    let binding: CageBinding | undefined;
    const bind = medianTimed(runs, () => { binding = CageBinding.bind(cage, points, kind); });
    const full = medianTimed(runs, () => binding!.evaluate(posed, out));
    const edited = posed.slice();
    const edit = medianTimed(runs, () => {
      edited[3 * 7] += 0.01; // vertex 7 moves a little each run
      binding!.edit(edited, out, [7]);
    });
    const reference = referenceMsPerPoint(kind, points) * count;
    console.log(`| ${count} | ${kind} | ${bind} | ${full} | ${edit} | ${reference.toFixed(0)} | ${BLENDER[n] ?? '–'} |`);
  }
}

/** Wall ms (CPU ms of every thread of the process) of one awaited call. */
async function timedAsync(work: () => Promise<void>): Promise<string> {
  const t = performance.now(), c = cpuMs();
  await work();
  return `${(performance.now() - t).toFixed(0)} (${(cpuMs() - c).toFixed(0)})`;
}

console.log('\nbind + first evaluation on worker threads (ParallelCageEvaluator; CPU: every thread of the process). First call: the pool starts (from the sources, each worker also compiles the core through tsx); then one call on the warm pool\n');
console.log('| points | coordinates | threads | first call ms (CPU) | warm pool ms (CPU) |');
console.log('|---:|---|---:|---:|---:|');
for (const n of sizes) {
  const points = grid(n), count = points.length / 3, out = new Float64Array(points.length);
  for (const kind of kinds) {
    for (const threads of threadCounts) {
      const evaluator = new ParallelCageEvaluator({ threads });
      try {
        const first = await timedAsync(() => evaluator.evaluate(cage, kind, points, posed, out));
        const warm = await timedAsync(() => evaluator.evaluate(cage, kind, points, posed, out));
        console.log(`| ${count} | ${kind} | ${threads} | ${first} | ${warm} |`);
      } finally {
        await evaluator.destroy();
      }
    }
  }
}
