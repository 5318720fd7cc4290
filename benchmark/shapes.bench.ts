// npm run bench:shapes [-- --sizes 1000000] [-- --quick]
// Cylindrical and spherical lattices beside the box: full evaluation (positions, + normals), one
// control point dragged, and the bind (local coordinates, computed once), on one thread. Every
// row of a shape prints its ratio to the box's same row of this run ("× box": the machines are
// shared, so compare within a run). The -f64 drag rows are the plain JS beside the float32
// targets' SIMD kernel: a box's float64 drag runs the kernels' JS twin in place, a shape's the
// local-support path.
import { parseArgs } from 'node:util';
import { FfdBinding, fitLattice, type DeformTarget, type Lattice } from '../src/core/index.js';
import { displaceAll, makePoints } from './pointCloud.js';

const { values } = parseArgs({ options: { sizes: { type: 'string' }, quick: { type: 'boolean' } } });
const sizes = (values.sizes ?? '1000000').split(',').map(Number);
const repeats = values.quick ? 2 : 5;

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** Median CPU time per run in ms (the machines are shared: CPU time leaves out waiting for a core). */
function time(run: () => void, n = repeats): number {
  run();
  const cpu: number[] = [];
  for (let r = 0; r < n; r++) {
    const c0 = process.cpuUsage();
    run();
    const c = process.cpuUsage(c0);
    cpu.push((c.user + c.system) / 1000);
  }
  return median(cpu);
}

/** The box's ms per case (the row name without the shape), for the ratio column. */
const boxMs = new Map<string, number>();

function row(shape: string, kind: string, points: number, ms: number, note: string): void {
  if (shape === 'box') boxMs.set(kind, ms);
  const box = boxMs.get(kind), ratio = box ? `${(ms / box).toFixed(2)}×` : '';
  const name = kind.replace('*', shape);
  console.log(`| ${name.padEnd(28)} | ${String(points).padStart(8)} | ${ms.toFixed(2).padStart(9)} | ${(points / ms / 1000).toFixed(2).padStart(7)} | ${ratio.padStart(6)} | ${note}`);
}

console.log(`latticework shapes bench — node ${process.version}, one thread, median of ${repeats} runs of CPU time, Float32Array output`);
console.log(`| ${'case'.padEnd(28)} | ${'points'.padStart(8)} | ${'ms'.padStart(9)} | ${'Mpts/s'.padStart(7)} | ${'× box'.padStart(6)} | what`);
console.log(`|${'-'.repeat(30)}|${'-'.repeat(10)}|${'-'.repeat(11)}|${'-'.repeat(9)}|${'-'.repeat(8)}|------`);
for (const n of sizes) {
  const { positions, normals } = makePoints(n);
  const lattices: Array<[string, Lattice, string]> = [
    ['box', fitLattice(positions, { counts: [4, 4, 4] }), 'box, Bernstein 4³'],
    ['cylinder', fitLattice(positions, { shape: 'cylinder', counts: [4, 8, 4] }), 'cylinder 4×8×4: Bernstein s, u; periodic B-spline θ'],
    ['sphere', fitLattice(positions, { shape: 'sphere', counts: [4, 8, 4] }), 'sphere 4×8×4: Bernstein r, polar; periodic B-spline azimuth'],
  ];
  for (const [name, l, what] of lattices) {
    displaceAll(l);
    let b: FfdBinding | undefined;
    const bindMs = time(() => { b?.dispose(); b = FfdBinding.bind(l, positions, normals); }, 3);
    const binding = b!;
    const pos: DeformTarget = { positions: new Float32Array(3 * n) };
    row(name, 'full-*', n, time(() => binding.evaluate(l, pos)), `${what}, every point displaced`);
    const withNormals: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    row(name, 'full-*-normals', n, time(() => binding.evaluate(l, withNormals)), `${what}, + exact normals`);
    const q = l.index(1, 2, 1);
    let step = 0;
    /** One drag step of control point q into `target` (evaluated in full first, as the editor does on bind). */
    const drag = (target: DeformTarget) => {
      binding.evaluate(l, target);
      return time(() => {
        const p = l.getPoint(q);
        l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
        step++;
        binding.update(l, [q], target);
      }, 10);
    };
    row(name, 'drag-*', n, drag(pos), `${what}, 1 point moved`);
    row(name, 'drag-*-normals', n, drag(withNormals), `${what}, 1 point moved, + exact normals`);
    const f64: DeformTarget = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n) };
    row(name, 'drag-*-normals-f64', n, drag(f64), `${what}, 1 point moved, + exact normals, Float64Array output (plain JS)`);
    row(name, 'bind-*', n, bindMs, `${what}: local coordinates (once per bind)`);
    binding.dispose();
  }
}
