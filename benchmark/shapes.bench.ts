// npm run bench:shapes [-- --sizes 1000000] [-- --quick]
// Cylindrical and spherical lattices beside the box: full evaluation (positions, + normals), one
// control point dragged, and the bind (local coordinates, computed once), on one thread.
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

function row(name: string, points: number, ms: number, note: string): void {
  console.log(`| ${name.padEnd(28)} | ${String(points).padStart(8)} | ${ms.toFixed(2).padStart(9)} | ${(points / ms / 1000).toFixed(2).padStart(7)} | ${note}`);
}

console.log(`latticework shapes bench — node ${process.version}, one thread, median of ${repeats} runs of CPU time, Float32Array output`);
console.log(`| ${'case'.padEnd(28)} | ${'points'.padStart(8)} | ${'ms'.padStart(9)} | ${'Mpts/s'.padStart(7)} | what`);
console.log(`|${'-'.repeat(30)}|${'-'.repeat(10)}|${'-'.repeat(11)}|${'-'.repeat(9)}|------`);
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
    row(`full-${name}`, n, time(() => binding.evaluate(l, pos)), `${what}, every point displaced`);
    const withNormals: DeformTarget = { positions: new Float32Array(3 * n), normals: new Float32Array(3 * n) };
    row(`full-${name}-normals`, n, time(() => binding.evaluate(l, withNormals)), `${what}, + exact normals`);
    const q = l.index(1, 2, 1);
    let step = 0;
    binding.evaluate(l, pos);
    row(`drag-${name}`, n, time(() => {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
      step++;
      binding.update(l, [q], pos);
    }, 10), `${what}, 1 point moved`);
    binding.evaluate(l, withNormals);
    row(`drag-${name}-normals`, n, time(() => {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.01 * Math.sin(step), p[1] + 0.01, p[2]]);
      step++;
      binding.update(l, [q], withNormals);
    }, 10), `${what}, 1 point moved, + exact normals`);
    row(`bind-${name}`, n, bindMs, `${what}: local coordinates (once per bind)`);
    binding.dispose();
  }
}
