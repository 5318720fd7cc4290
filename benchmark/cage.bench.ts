// npm run bench:cage [-- --sizes 100000,1000000] [-- --kinds mvc,green] [-- --threads 1,2] [-- --sample 100000] [-- --thread-kinds mvc]
// Cage deformation on one thread: bind + first evaluation (one pass: the per-point normalisation,
// classification and the posed result), the first edit of one cage vertex and the next edit of the
// same vertex (a drag step), on a UV sphere grid of radius 0.8 inside a 320-triangle cage (the
// icosahedron subdivided twice, radius 1). MVC: the WebAssembly SIMD kernel (the default path)
// beside its plain-JS twin (the same math, the fallback), the robust per-point JS path (the fast
// path before the kernel; now only for flagged points) and the plain reference, with each one's CPU
// time as a multiple of the wasm's. Green likewise: its wasm full pass (the edits are plain JS), the
// twin, the robust per-point JS path (before the kernel: a kernel that flags every point) and the
// reference, as multiples of the wasm Green's. Anything but the wasm rows is timed on `--sample`
// points (marked *) and scaled to N: a point's cost does not depend on N.
// Blender 3.4's Mesh Deform from issue 19 beside. Then bind + first evaluation through
// latticework/node's ParallelCageEvaluator per thread count (a fresh pool, its start included).
import { availableParallelism, loadavg } from 'node:os';
import { performance } from 'node:perf_hooks';
import { parseArgs } from 'node:util';
import { CageBinding, CAGE_BYTES_PER_POINT, greenDeformReference, mvcDeformReference, type CageCoordinates, type Vec3 } from '../src/core/index.js';
import { cageEdges } from '../src/core/cage/mvcKernel.js';
import { MvcRobust } from '../src/core/cage/mvcPasses.js';
import { MvcKernels } from '../src/core/wasm/MvcKernels.js';
import { MvcTwin } from '../src/core/wasm/mvcTwin.js';
import { GreenKernels } from '../src/core/wasm/GreenKernels.js';
import { GreenTwin } from '../src/core/wasm/greenTwin.js';
import type { GreenKernel } from '../src/core/wasm/greenLayout.js';
import type { CageKernels } from '../src/core/cage/cageBinding.js';
import { ParallelCageEvaluator } from '../src/node/index.js';
import { icosphere } from '../test/core/cage/cages.js';
import { sphere } from './cliMeshes.js';

const { values } = parseArgs({ options: { sizes: { type: 'string' }, kinds: { type: 'string' }, threads: { type: 'string' }, sample: { type: 'string' }, 'thread-kinds': { type: 'string' } } });
const kinds = (values.kinds ?? 'mvc,green').split(',') as CageCoordinates[];
const threadKinds = (values['thread-kinds'] ?? 'mvc').split(',') as CageCoordinates[];
const sizes = (values.sizes ?? '100000,1000000').split(',').map(Number);
const sample = Number(values.sample ?? 100000);
const threadCounts = (values.threads ?? '1,2').split(',').map(Number);
const cage = icosphere(2);
const posed = cage.vertices.map((x, i) => x * (1 + 0.1 * Math.sin(i)));
// CPU ms of this process (user + system): on a shared machine the wall time also counts the other
// processes' turns; both are printed, wall (CPU).
const cpuMs = (): number => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
interface Timing { wall: number; cpu: number }
function time(work: () => void): Timing {
  const t = performance.now(), c = cpuMs();
  work();
  return { wall: performance.now() - t, cpu: cpuMs() - c };
}
const ms = (x: number) => (x < 100 ? x.toFixed(1) : x.toFixed(0));
const BLENDER: Record<number, string> = { 100000: '4600 / 18', 1000000: '16000 / 353' };

function grid(n: number): Float64Array {
  const side = Math.round(Math.sqrt(n));
  const s = sphere(side, side).positions, out = new Float64Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = 0.8 * s[i];
  return out;
}

/** Every `count / m`-th point: a sample spread over the whole grid. */
function spread(points: Float64Array, m: number): Float64Array {
  const count = points.length / 3, step = count / m, out = new Float64Array(3 * m);
  for (let k = 0; k < m; k++) out.set(points.subarray(3 * Math.floor(k * step), 3 * Math.floor(k * step) + 3), 3 * k);
  return out;
}

/** Bind + first evaluation, first one-vertex edit and the next one of the same vertex, scaled from the points timed to `count`. */
function bindAndEdits(kind: CageCoordinates, points: Float64Array, count: number, kernels: CageKernels = {}): Timing[] {
  const out = new Float64Array(points.length), scale = count / (points.length / 3);
  let binding: CageBinding | undefined;
  const bind = time(() => { binding = CageBinding.bind(cage, points, kind, posed, out, kernels); });
  const edited = posed.slice();
  const edit = () => time(() => { edited[3 * 7] += 0.01; binding!.edit(edited, out, [7]); });
  return [bind, edit(), edit()].map((t) => ({ wall: t.wall * scale, cpu: t.cpu * scale }));
}

/** A Green kernel that flags every point: the full pass is then the robust per-point JS path alone. */
const FLAG_ALL: GreenKernel = { run: (_cage, points, _T, _S, flag) => { flag.fill(1, 0, points.length / 3); }, dispose: () => {} };

function robustMs(points: Float64Array, count: number): Timing {
  const m = points.length / 3;
  const state = { cage, points, scalar: new Float64Array(m), code: new Int32Array(m), tol: 1e-10 };
  const robust = new MvcRobust(state, cageEdges(cage.vertices.length / 3, cage.triangles)), out = new Float64Array(points.length);
  const t = time(() => { for (let i = 0; i < m; i++) robust.full(i, posed, out); });
  return { wall: (t.wall * count) / m, cpu: (t.cpu * count) / m };
}

function referenceMs(kind: CageCoordinates, points: Float64Array, count: number): Timing {
  const m = Math.min(200, points.length / 3), deform = kind === 'mvc' ? mvcDeformReference : greenDeformReference;
  const t = time(() => { for (let i = 0; i < m; i++) deform(cage, posed, [points[3 * i], points[3 * i + 1], points[3 * i + 2]] as Vec3); });
  return { wall: (t.wall * count) / m, cpu: (t.cpu * count) / m };
}

console.log(`cage deform, ${cage.triangles.length / 3}-triangle cage (${cage.vertices.length / 3} vertices), one thread; node ${process.version}, ${availableParallelism()} cores, load ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
console.log(`binding memory: ${CAGE_BYTES_PER_POINT} bytes per point at most (no weight table; a dense one is ${cage.vertices.length / 3 * 4} B a point as float32)`);
console.log(`ms wall (CPU); × wasm: CPU time over the wasm's of the same coordinates; * timed on ${sample} points (the reference on 200) and scaled to N\n`);
console.log('| points | coordinates | path | bind + first evaluation ms | × wasm | first one-vertex edit ms | drag step (same vertex again) ms | Blender Mesh Deform bind / edit ms |');
console.log('|---:|---|---|---:|---:|---:|---:|---:|');
for (const n of sizes) {
  const points = grid(n), count = points.length / 3;
  const sampled = count > sample ? spread(points, sample) : points, star = count > sample ? '*' : '';
  let wasmCpu = NaN;
  const row = (kind: string, path: string, t: Timing[], mark: string) => {
    const [bind, first, again] = t;
    const ratio = Number.isNaN(wasmCpu) ? '–' : `${(bind.cpu / wasmCpu).toFixed(1)}×`;
    const edits = first ? `${ms(first.wall)} (${ms(first.cpu)})${mark} | ${ms(again.wall)} (${ms(again.cpu)})${mark}` : '– | –';
    console.log(`| ${count} | ${kind} | ${path} | ${ms(bind.wall)} (${ms(bind.cpu)})${mark} | ${ratio} | ${edits} | ${BLENDER[n] ?? '–'} |`);
  };
  for (const kind of kinds) {
    if (kind === 'mvc') {
      const wasm = bindAndEdits('mvc', points, count, { mvcKernel: MvcKernels.create() ?? undefined });
      wasmCpu = wasm[0].cpu;
      row('mvc', 'wasm SIMD (default)', wasm, '');
      row('mvc', 'plain-JS twin', bindAndEdits('mvc', sampled, count, { mvcKernel: new MvcTwin() }), star);
      row('mvc', 'robust JS (before)', [robustMs(sampled, count)], star);
      row('mvc', 'reference', [referenceMs('mvc', points, count)], '*');
    } else {
      const wasm = bindAndEdits('green', points, count, { greenKernel: GreenKernels.create() ?? undefined });
      wasmCpu = wasm[0].cpu;
      row('green', 'wasm SIMD (default)', wasm, '');
      row('green', 'plain-JS twin', bindAndEdits('green', sampled, count, { greenKernel: new GreenTwin() }), star);
      row('green', 'robust JS (before)', bindAndEdits('green', sampled, count, { greenKernel: FLAG_ALL }), star);
      row('green', 'reference', [referenceMs('green', points, count)], '*');
    }
  }
}

/** Wall ms (CPU ms of every thread of the process) of one awaited call. */
async function timedAsync(work: () => Promise<void>): Promise<string> {
  const t = performance.now(), c = cpuMs();
  await work();
  return `${(performance.now() - t).toFixed(0)} (${(cpuMs() - c).toFixed(0)})`;
}

console.log('\nbind + first evaluation on worker threads (ParallelCageEvaluator; CPU: every thread of the process). First call: the pool starts (from the sources, each worker also compiles the core through tsx); then one call on the warm pool\n');
console.log('| points | coordinates | threads | first call ms (CPU) | warm pool ms (CPU) | Blender Mesh Deform bind ms (2 threads) |');
console.log('|---:|---|---:|---:|---:|---:|');
for (const n of sizes) {
  const points = grid(n), count = points.length / 3, out = new Float64Array(points.length);
  for (const kind of threadKinds) {
    for (const threads of threadCounts) {
      const evaluator = new ParallelCageEvaluator({ threads });
      try {
        const first = await timedAsync(() => evaluator.evaluate(cage, kind, points, posed, out));
        const warm = await timedAsync(() => evaluator.evaluate(cage, kind, points, posed, out));
        console.log(`| ${count} | ${kind} | ${threads} | ${first} | ${warm} | ${BLENDER[n]?.split(' / ')[0] ?? '–'} |`);
      } finally {
        await evaluator.destroy();
      }
    }
  }
}
console.log(`\nload at the end: ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
