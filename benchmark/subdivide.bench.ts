// Subdivision benchmark (not a test): the editor's teapot (body + lid, TeapotGeometry as builtinModels
// builds it) Loop-subdivided to levels 1..3 by latticework's welded, indexed Loop subdivision and, in the
// same run, by the path it replaced (three-subdivide's LoopSubdivision.modify + mergeVertices).
//   npm run bench:subdivide                 (levels 1..3, best of 5 for ours, 1 run of three-subdivide)
//   npm run bench:subdivide -- --runs 9 --model sphere --skip-old
import os from 'node:os';
import * as THREE from 'three';
import { LoopSubdivision } from 'three-subdivide';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { BUILTIN_MODELS, createBuiltinModel, type BuiltinModelName } from '../src/app/assets/builtinModels.js';
import { subdivideGeometry } from '../src/app/assets/subdivide.js';

function option(name: string, fallback: string): string {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : fallback;
}

/** What src/app/assets/subdivide.ts did before: three-subdivide's soup, welded, normals recomputed. */
function threeSubdivide(geometry: THREE.BufferGeometry, level: number): THREE.BufferGeometry {
  const soup = LoopSubdivision.modify(geometry, level, { split: true, uvSmooth: false, preserveEdges: false });
  soup.deleteAttribute('normal');
  const result = mergeVertices(soup, 1e-6);
  soup.dispose();
  result.computeVertexNormals();
  return result;
}

/** Best wall time and best CPU time (user + system, this process) over `runs`; CPU time shows less of a busy machine. */
function time(run: () => THREE.BufferGeometry[], runs: number): { ms: number; cpuMs: number; firstMs: number; vertices: number; triangles: number } {
  let best = Infinity, bestCpu = Infinity, first = NaN, vertices = 0, triangles = 0;
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    const c0 = process.cpuUsage();
    const out = run();
    const c1 = process.cpuUsage(c0);
    const ms = performance.now() - t0;
    if (r === 0) first = ms;
    best = Math.min(best, ms);
    bestCpu = Math.min(bestCpu, (c1.user + c1.system) / 1000);
    vertices = out.reduce((s, g) => s + g.getAttribute('position').count, 0);
    triangles = out.reduce((s, g) => s + (g.index ? g.index.count : g.getAttribute('position').count) / 3, 0);
    for (const g of out) g.dispose();
  }
  return { ms: best, cpuMs: bestCpu, firstMs: first, vertices, triangles };
}

const model = option('model', 'teapot') as BuiltinModelName;
if (!BUILTIN_MODELS.includes(model)) throw new Error(`--model: one of ${BUILTIN_MODELS.join(', ')}`);
const runs = Number(option('runs', '5'));
const skipOld = process.argv.includes('--skip-old');
const parts = (createBuiltinModel(model).children as THREE.Mesh[]).map((m) => m.geometry);
const inputVertices = parts.reduce((s, g) => s + g.getAttribute('position').count, 0);
console.log(`${model}: ${parts.length} mesh(es), ${inputVertices} input vertices; node ${process.version}; ours best of ${runs}; `
  + `load average ${os.loadavg()[0].toFixed(1)} on ${os.cpus().length} CPUs`);
console.log('level | ours ms (first run, cold) | ours CPU ms | vertices | triangles | three-subdivide ms | CPU ms | vertices | ratio (old / ours, wall)');
for (const level of [1, 2, 3]) {
  const ours = time(() => parts.map((g) => subdivideGeometry(g, level)), runs);
  const old = skipOld ? null : time(() => parts.map((g) => threeSubdivide(g, level)), 1);
  console.log([
    level, `${ours.ms.toFixed(0)} (${ours.firstMs.toFixed(0)})`, ours.cpuMs.toFixed(0), ours.vertices, ours.triangles,
    old ? old.ms.toFixed(0) : '-', old ? old.cpuMs.toFixed(0) : '-', old ? old.vertices : '-',
    old ? `${(old.ms / ours.ms).toFixed(1)}x` : '-',
  ].join(' | '));
}
