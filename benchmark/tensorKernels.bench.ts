/**
 * Wasm SIMD tensor kernels vs the plain-JS reference, on one group of P points.
 *
 *   node --import tsx benchmark/tensorKernels.bench.ts [P=1e6]
 *
 * Prints the best of a few runs (after warm-up, so V8 has tiered the wasm up to TurboFan) and the
 * multiply-add rate, counting every multiply-add of the three-level contraction. Times are this
 * process's CPU time (user + system), which a busy shared machine disturbs far less than wall
 * time; the wall-clock best is printed beside it.
 */
import { TensorKernels } from '../src/core/wasm/TensorKernels.js';
import { ReferenceTensorKernels } from '../src/core/wasm/contractReference.js';
import type { TensorContractor } from '../src/core/wasm/tensorLayout.js';

const P = Math.round(Number(process.argv[2] ?? 1e6));

function fill(k: TensorContractor, seed: number): void {
  let s = seed;
  const rnd = () => ((s = (s * 16807) % 2147483647) / 2147483647) - 0.5;
  for (const arr of [k.wx, k.wy, k.wz, k.dx, k.dy, k.dz, k.block]) {
    for (let i = 0; i < arr.length; i++) arr[i] = rnd();
  }
}

/** [best CPU ms, best wall ms] */
function best(fn: () => void, reps: number): [number, number] {
  let cpu = Infinity, wall = Infinity;
  for (let i = 0; i < reps; i++) {
    const c0 = process.cpuUsage(), t0 = performance.now();
    fn();
    const t = performance.now() - t0, c = process.cpuUsage(c0);
    wall = Math.min(wall, t);
    cpu = Math.min(cpu, (c.user + c.system) / 1000);
  }
  return [cpu, wall];
}

if (!TensorKernels.create()) throw new Error("WebAssembly SIMD is unavailable here");

console.log(`P = ${P} points, ${process.version}`);
console.log('case                   wasm ms(cpu)  JS ms(cpu)  speedup  wasm GMAC/s  JS GMAC/s   wall ms wasm / JS');
for (const m of [4, 10]) {
  for (const derivatives of [false, true]) {
    const js = new ReferenceTensorKernels();
    const k = TensorKernels.create()!;
    k.reserve(P, m, m, m, derivatives); js.reserve(P, m, m, m, derivatives);
    fill(k, 7); fill(js, 7);
    const run = (t: TensorContractor) => () =>
      derivatives ? t.contractWithDerivatives(P, m, m, m) : t.contract(P, m, m, m);
    const macs = P * (derivatives ? 6 * m * m * m + 9 * m * m + 12 * m : 3 * (m * m * m + m * m + m));
    // warm-up: a small group a few times, then the timed runs
    const small = Math.min(P, 4096);
    for (let i = 0; i < 20; i++) {
      if (derivatives) { k.contractWithDerivatives(small, m, m, m); js.contractWithDerivatives(small, m, m, m); }
      else { k.contract(small, m, m, m); js.contract(small, m, m, m); }
    }
    const reps = m >= 10 ? 2 : 5;
    const [tw, ww] = best(run(k), reps + 1);
    const [tj, wj] = best(run(js), reps);
    // agreement check on the first points
    let err = 0;
    const rows = derivatives ? 12 : 3;
    for (let c = 0; c < rows; c++) for (let p = 0; p < Math.min(P, 1000); p++) {
      err = Math.max(err, Math.abs(k.out[c * k.stride + p] - js.out[c * js.stride + p]));
    }
    const name = `${m}x${m}x${m}${derivatives ? ' +derivatives' : ''}`.padEnd(22);
    console.log(`${name} ${tw.toFixed(1).padStart(12)} ${tj.toFixed(1).padStart(11)} ${(tj / tw).toFixed(2).padStart(7)}x`
      + ` ${(macs / tw / 1e6).toFixed(2).padStart(12)} ${(macs / tj / 1e6).toFixed(2).padStart(10)}`
      + `   ${ww.toFixed(1)} / ${wj.toFixed(1)}   (max |Δ| ${err.toExponential(1)})`);
  }
}
