/**
 * Wasm SIMD drag kernels vs the plain-JS twin, for N points of an all-Bernstein lattice.
 *
 *   node --import tsx benchmark/dragKernels.bench.ts [N=1e6] [n=4 nodes per axis]
 *
 * Prints the best and the median of a few runs (after warm-up, so V8 has tiered both up) of this
 * process's CPU time (user + system, robust on a shared machine), with the wall-clock best beside
 * it. Cases: positions only; positions + J (writeOutputs = 0, every moved point of a step but the
 * last); positions + J + normals + detJ (writeOutputs = 1); the same two with each point's own M
 * (dragWithPointDuals, a cylinder's or a sphere's).
 */
import { DragKernels } from '../src/core/wasm/DragKernels.js';
import type { DragKernel } from '../src/core/wasm/dragLayout.js';
import { ReferenceDragKernels } from '../src/core/wasm/dragReference.js';

const N = Math.round(Number(process.argv[2] ?? 1e6));
const n = Math.round(Number(process.argv[3] ?? 4));
const M = [0.9, 0.05, -0.02, 0.03, 1.1, 0.01, -0.04, 0.02, 0.95] as const;

function fill(k: DragKernel): void {
  let s = 7;
  const rnd = () => (s = (s * 16807) % 2147483647) / 2147483647;
  for (const arr of [k.wx, k.wy, k.wz, k.dx, k.dy, k.dz, k.positions, k.restNormals]) {
    for (let i = 0; i < arr.length; i++) arr[i] = rnd() - 0.25;
  }
  for (let r = 0; r < 9; r++) for (let p = 0; p < k.stride; p++) k.J[r * k.stride + p] = (r % 4 === 0 ? 1 : 0) + 0.1 * (rnd() - 0.5);
  for (let e = 0; e < k.duals.length; e++) k.duals[e] = M[(e >> 2) % 9] + 0.1 * (rnd() - 0.5);
}

/** [best CPU ms, median CPU ms, best wall ms] */
function time(fn: () => void, reps: number): [number, number, number] {
  const cpu: number[] = [];
  let wall = Infinity;
  for (let i = 0; i < reps; i++) {
    const c0 = process.cpuUsage(), t0 = performance.now();
    fn();
    const t = performance.now() - t0, c = process.cpuUsage(c0);
    wall = Math.min(wall, t);
    cpu.push((c.user + c.system) / 1000);
  }
  cpu.sort((a, b) => a - b);
  return [cpu[0], cpu[cpu.length >> 1], wall];
}

if (!DragKernels.create()) throw new Error('WebAssembly SIMD is unavailable here');
const wasm = DragKernels.create()!.reserve(N, n, n, n, true, true);
const js = new ReferenceDragKernels().reserve(N, n, n, n, true, true);
fill(wasm); fill(js);

const cases: [string, (k: DragKernel, s: number) => void][] = [
  ['positions', (k, s) => k.dragPositions(N, 1, 2, 1, 0.01 * s, -0.02, 0.03)],
  ['positions + J', (k, s) => k.dragWithNormals(N, 1, 2, 1, 0.01 * s, -0.02, 0.03, ...M, 0)],
  ['positions + J + normals/detJ', (k, s) => k.dragWithNormals(N, 1, 2, 1, 0.01 * s, -0.02, 0.03, ...M, 1)],
  ['positions + J, per-point M', (k, s) => k.dragWithPointDuals(N, 1, 2, 1, 0.01 * s, -0.02, 0.03, 0)],
  ['positions + J + normals/detJ, per-point M', (k, s) => k.dragWithPointDuals(N, 1, 2, 1, 0.01 * s, -0.02, 0.03, 1)],
];

console.log(`N = ${N} points, ${n}×${n}×${n} nodes, ${process.version}\n`);
console.log('| case | wasm ms cpu best / median | JS ms cpu best / median | speedup (median) | wall best wasm / JS |');
console.log('|---|---|---|---|---|');
for (const [name, run] of cases) {
  for (let i = 0; i < 5; i++) { run(wasm, i); run(js, i); } // warm-up (tier-up)
  let s = 0;
  const [wb, wm, ww] = time(() => run(wasm, ++s), 15);
  const [jb, jm, jw] = time(() => run(js, ++s), 7);
  console.log(`| ${name} | ${wb.toFixed(2)} / ${wm.toFixed(2)} | ${jb.toFixed(2)} / ${jm.toFixed(2)} | ${(jm / wm).toFixed(1)}× | ${ww.toFixed(2)} / ${jw.toFixed(2)} |`);
}
