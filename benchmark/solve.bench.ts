/**
 * Direct manipulation and volume preservation (src/core/solve).
 *
 *   npm run bench:solve [-- --quick] [-- --sizes 100000,1000000]
 *
 * Solve rows: m constraints (one dragged, the rest pinned) on a 16×16×16 lattice. "setup" is the drag
 * start (rows of B, Gram matrix, factorisation), "step" one drag step with the cached factorisation;
 * the reference is a plain dense solve written beside it (B as an m×N matrix, BBᵀ by three nested loops,
 * Gauss–Jordan, Bᵀz), which redoes everything every step, as a solver without a session would.
 * Volume rows: one drag step plus one preserve-volume correction (gradient, projection, exact line
 * search) on a closed sphere of V vertices: VolumeKeeper ("fast": the gradient scatter in the wasm
 * kernel over cached basis weights, the line search in one pass) beside ReferenceVolumeKeeper ("plain":
 * the code before, scatter in plain JS re-evaluating the bases, 8 triple products a triangle), and one
 * full float64 deformation of the same mesh (FfdBinding.evaluate) for scale. Per correction at 1M
 * vertices and 4³ nodes a vertex the floor is two full evaluations (the mesh, and the direction) plus
 * the scatter (192 multiply-adds and 128 bytes a vertex) and two passes over the 2M triangles.
 * Times: median CPU time of this process (user + system), as benchmark/run.ts measures.
 */
import { parseArgs } from 'node:util';
import { AxisBasis, DirectManipulation, FfdBinding, fitLattice, Lattice, meshClosure, signedVolume, VolumeKeeper, type BasisKind, type Vec3 } from '../src/core/index.js';
import { ReferenceVolumeKeeper } from '../src/core/solve/volumeKeeperReference.js';

const { values } = parseArgs({ options: { quick: { type: 'boolean' }, sizes: { type: 'string' } } });
const repeats = values.quick ? 3 : 7;
const sizes = (values.sizes ?? '100000,1000000').split(',').map(Number);

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** Median CPU ms of one call of `run`, each sample averaging `inner` calls (sub-ms cases). */
function time(run: () => void, inner = 1, n = repeats): number {
  for (let w = 0; w < 3; w++) run(); // warm-up: let V8 tier the code up before measuring
  const cpu: number[] = [];
  for (let r = 0; r < n; r++) {
    const c0 = process.cpuUsage();
    for (let i = 0; i < inner; i++) run();
    const c = process.cpuUsage(c0);
    cpu.push((c.user + c.system) / 1000 / inner);
  }
  return median(cpu);
}

let seed = 12345;
const random = (): number => ((seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff);

function lattice16(basis: BasisKind): Lattice {
  const l = new Lattice({ frame: { origin: [-1, -1, -1], axes: [[2, 0, 0], [0, 2, 0], [0, 0, 2]] }, counts: [16, 16, 16], basis, outside: 'keep' });
  const p = Float64Array.from(l.points);
  for (let i = 0; i < p.length; i++) p[i] += 0.02 * Math.sin(7 * i);
  l.setPoints(p);
  return l;
}

/** The plain dense minimum-norm solve: ΔP = Bᵀ (BBᵀ)⁻¹ ΔX with explicit matrices. */
function plainSolve(l: Lattice, points: Vec3[], dX: number[][]): Float64Array {
  const [nx, ny, nz] = l.counts, N = l.count, m = points.length;
  const axes = [new AxisBasis(l.basis[0], nx), new AxisBasis(l.basis[1], ny), new AxisBasis(l.basis[2], nz)];
  const B = points.map((p) => {
    const local = [0, 1, 2].map((a) => (p[a] - l.frame.origin[a]) / l.frame.axes[a][a]);
    const rows = axes.map((basis, a) => {
      const idx = new Int32Array(basis.m), w = new Float64Array(basis.m), row = new Float64Array(basis.n);
      basis.eval(local[a], idx, w, null);
      for (let e = 0; e < basis.m; e++) row[idx[e]] += w[e];
      return row;
    });
    const full = new Float64Array(N);
    for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) full[(i * ny + j) * nz + k] = rows[0][i] * rows[1][j] * rows[2][k];
    return full;
  });
  const G = B.map((a) => B.map((b) => { let s = 0; for (let q = 0; q < N; q++) s += a[q] * b[q]; return s; }));
  const aug = G.map((row, i) => [...row, ...dX[i]]);
  for (let c = 0; c < m; c++) {
    let piv = c;
    for (let r = c + 1; r < m; r++) if (Math.abs(aug[r][c]) > Math.abs(aug[piv][c])) piv = r;
    [aug[c], aug[piv]] = [aug[piv], aug[c]];
    const d = aug[c][c];
    for (let k = 0; k < m + 3; k++) aug[c][k] /= d;
    for (let r = 0; r < m; r++) if (r !== c) { const f = aug[r][c]; for (let k = 0; k < m + 3; k++) aug[r][k] -= f * aug[c][k]; }
  }
  const dP = new Float64Array(3 * N);
  for (let c = 0; c < m; c++) for (let q = 0; q < N; q++) for (let d = 0; d < 3; d++) dP[3 * q + d] += B[c][q] * aug[c][m + d];
  return dP;
}

console.log(`latticework solve bench — node ${process.version}, one thread, median of ${repeats} samples of CPU time`);
console.log(`| case                         | constraints | fast ms | plain ms | ratio | what`);
console.log(`|------------------------------|-------------|---------|----------|-------|------`);
for (const basis of ['bernstein', 'bspline'] as BasisKind[]) {
  for (const m of [1, 8, 32]) {
    const l = lattice16(basis);
    const points: Vec3[] = Array.from({ length: m }, () => [random() * 1.6 - 0.8, random() * 1.6 - 0.8, random() * 1.6 - 0.8]);
    const constraints = points.map((p, i) => ({ point: p, pinned: i > 0 }));
    const start = Float64Array.from(l.points);
    let session = new DirectManipulation(l, constraints);
    const target = session.startPosition(0).map((v) => v + 0.05);
    const dX = points.map((_, i) => (i === 0 ? [0.05, 0.05, 0.05] : [0, 0, 0]));
    const inner = basis === 'bernstein' ? 5 : 50;
    const setup = time(() => { l.setPoints(start); session = new DirectManipulation(l, constraints); }, inner);
    const step = time(() => session.solve(target), inner * 4);
    const plain = time(() => plainSolve(l, points, dX), m <= 8 ? 5 : 1);
    const row = (name: string, ms: number, what: string) =>
      console.log(`| ${name.padEnd(28)} | ${String(m).padStart(11)} | ${ms.toFixed(3).padStart(7)} | ${plain.toFixed(3).padStart(8)} | ${('×' + (plain / ms).toFixed(0)).padStart(5)} | ${what}`);
    row(`solve-setup-${basis}-16`, setup, `${basis} 16³, drag start: rows, Gram, factorisation`);
    row(`solve-step-${basis}-16`, step, `${basis} 16³, one drag step (cached factorisation)`);
    row(`solve-setup+step-${basis}-16`, setup + step, `${basis} 16³, a one-step drag`);
  }
}

/** A closed UV sphere with about `n` vertices (poles shared, so it is closed by index). */
function uvSphere(n: number): { positions: Float64Array; index: Uint32Array } {
  const rings = Math.max(2, Math.round(Math.sqrt(n / 2))), cols = Math.max(3, Math.round((n - 2) / (rings - 1)));
  const V = 2 + (rings - 1) * cols, positions = new Float64Array(3 * V), index: number[] = [];
  positions.set([0, 1, 0], 0); positions.set([0, -1, 0], 3);
  for (let r = 1; r < rings; r++) for (let c = 0; c < cols; c++) {
    const th = (Math.PI * r) / rings, ph = (2 * Math.PI * c) / cols, v = 2 + (r - 1) * cols + c;
    positions.set([Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)], 3 * v);
  }
  const at = (r: number, c: number) => (r === 0 ? 0 : r === rings ? 1 : 2 + (r - 1) * cols + (c % cols));
  for (let r = 0; r < rings; r++) for (let c = 0; c < cols; c++) {
    const a = at(r, c), b = at(r, c + 1), d = at(r + 1, c), e = at(r + 1, c + 1);
    if (r > 0) index.push(a, b, d);
    if (r < rings - 1) index.push(b, e, d);
  }
  return { positions, index: Uint32Array.from(index) };
}

console.log('');
console.log(`| case                         | vertices | fast ms | plain ms | ratio | full deform ms | what`);
console.log(`|------------------------------|----------|---------|----------|-------|----------------|------`);
for (const n of sizes) {
  const sphere = uvSphere(n);
  {
    const V = sphere.positions.length / 3;
    const closure = time(() => meshClosure(sphere.positions, sphere.index), 1, values.quick ? 1 : 3);
    const volume = time(() => signedVolume(sphere.positions, sphere.index), 1, values.quick ? 3 : 5);
    console.log(`| ${'mesh-closure'.padEnd(28)} | ${String(V).padStart(8)} | ${closure.toFixed(1).padStart(7)} | ${'—'.padStart(8)} | ${'—'.padStart(5)} | ${'—'.padStart(14)} | closedness check (weld + edge adjacency), once per model (VolumeKeeper's constructor)`);
    console.log(`| ${'signed-volume'.padEnd(28)} | ${String(V).padStart(8)} | ${volume.toFixed(1).padStart(7)} | ${'—'.padStart(8)} | ${'—'.padStart(5)} | ${'—'.padStart(14)} | the volume readout, per frame`);
  }
  for (const [basis, count] of [['bernstein', 4], ['bspline', 8]] as [BasisKind, number][]) {
    const l = fitLattice(sphere.positions, { counts: [count, count, count], basis, padding: 0.05 });
    const keeper = new VolumeKeeper(l, sphere.positions, sphere.index);
    const reference = new ReferenceVolumeKeeper(l, sphere.positions, sphere.index);
    const top: Vec3 = [0, 1, 0], bottom: Vec3 = [0, -1, 0];
    const session = new DirectManipulation(l, [{ point: top }, { point: bottom, pinned: true }]);
    let k = 0;
    const samples = values.quick ? 3 : 5;
    const correct = time(() => { session.solve([0, 0.9 - 0.01 * (k++ % 10), 0]); keeper.correct(l, session.system); }, 1, samples);
    const plain = time(() => { session.solve([0, 0.9 - 0.01 * (k++ % 10), 0]); reference.correct(l, session.system); }, 1, samples);
    const binding = FfdBinding.bind(l, sphere.positions);
    const out = { positions: new Float64Array(sphere.positions.length) };
    const full = time(() => binding.evaluate(l, out), 1, samples);
    const V = sphere.positions.length / 3;
    console.log(`| ${`volume-correct-${basis}-${count}`.padEnd(28)} | ${String(V).padStart(8)} | ${correct.toFixed(1).padStart(7)} | ${plain.toFixed(1).padStart(8)} | ${('×' + (plain / correct).toFixed(1)).padStart(5)} | ${full.toFixed(1).padStart(14)} | ${basis} ${count}³, one drag step + one correction (fast = ${(correct / full).toFixed(1)} full deformations)`);
  }
}
