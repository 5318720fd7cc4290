// npm run bench:io [-- --vertices 1000000,10000000] [-- --plain 10000000] [-- --flat 5700000] [-- --keep DIR]
// Peak memory of `ffd deform` on big generated OBJ files (smooth: a grid with shared vertices
// and `f v//vn`; flat-shaded: one `vn` per triangle), in a child process each, so the peak RSS
// (getrusage maxrss) is that run's alone. Also checks that a PLY header claiming 2^31 vertices
// fails fast with a message. Prints one row per file: size, time, peak RSS, RSS per million vertices.
import { spawnSync } from 'node:child_process';
import { createWriteStream } from 'node:fs';
import { mkdtemp, rm, stat, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';

const { values } = parseArgs({ options: { vertices: { type: 'string' }, plain: { type: 'string' }, flat: { type: 'string' }, keep: { type: 'string' } } });
const smoothSizes = (values.vertices ?? '1000000').split(',').filter(Boolean).map(Number).filter((n) => n > 0);
const flatSizes = (values.flat ?? '').split(',').filter(Boolean).map(Number);
const plainSizes = (values.plain ?? '').split(',').filter(Boolean).map(Number);

/** Writes text in big chunks, waiting for the stream to drain. */
async function writeChunks(path: string, produce: (emit: (text: string) => Promise<void>) => Promise<void>): Promise<void> {
  const out = createWriteStream(path);
  let buffer = '';
  const emit = async (text: string): Promise<void> => {
    buffer += text;
    if (buffer.length < 1 << 22) return;
    if (!out.write(buffer)) await new Promise<void>((resolve) => out.once('drain', () => resolve()));
    buffer = '';
  };
  await produce(emit);
  out.write(buffer);
  await new Promise<void>((resolve, reject) => out.end((error?: Error | null) => (error ? reject(error) : resolve())));
}

/** A side×side grid: n vertices, 2(side−1)² triangles, smooth normals shared with the vertices (or none). */
async function gridObj(path: string, vertices: number, normals: boolean): Promise<number> {
  const side = Math.ceil(Math.sqrt(vertices));
  const corner = (i: number): string => (normals ? `${i}//${i}` : `${i}`);
  await writeChunks(path, async (emit) => {
    for (let i = 0; i < side * side; i++) await emit(`v ${(i % side) / side} ${Math.floor(i / side) / side} ${Math.sin(i) * 0.01}\n`);
    if (normals) for (let i = 0; i < side * side; i++) await emit(`vn 0 0 1\n`);
    for (let y = 0; y + 1 < side; y++) {
      for (let x = 0; x + 1 < side; x++) {
        const a = y * side + x + 1, b = a + 1, c = a + side, d = c + 1;
        await emit(`f ${corner(a)} ${corner(b)} ${corner(d)}\nf ${corner(a)} ${corner(d)} ${corner(c)}\n`);
      }
    }
  });
  return side * side;
}
const smoothObj = (path: string, n: number): Promise<number> => gridObj(path, n, true);
const plainObj = (path: string, n: number): Promise<number> => gridObj(path, n, false);

/** Flat-shaded: every triangle has three own vertices and one own normal (as many exporters write). */
async function flatObj(path: string, triangles: number): Promise<number> {
  await writeChunks(path, async (emit) => {
    for (let t = 0; t < triangles; t++) {
      const x = (t % 1000) / 1000, y = Math.floor(t / 1000) / 1000;
      await emit(`v ${x} ${y} 0\nv ${x + 0.001} ${y} 0\nv ${x} ${y + 0.001} 0.0001\nvn 0 0 1\n`);
    }
    for (let t = 0; t < triangles; t++) await emit(`f ${3 * t + 1}//${t + 1} ${3 * t + 2}//${t + 1} ${3 * t + 3}//${t + 1}\n`);
  });
  return 3 * triangles;
}

const RUNNER = `
import { main } from ${JSON.stringify(new URL('../src/cli/main.ts', import.meta.url).pathname)};
const started = performance.now();
const code = await main(process.argv.slice(2));
console.log(JSON.stringify({ code, ms: performance.now() - started, maxRssKiB: process.resourceUsage().maxRSS }));
`;

async function measure(runner: string, args: string[]): Promise<{ code: number; ms: number; maxRssKiB: number; stderr: string }> {
  const child = spawnSync(process.execPath, ['--max-old-space-size=16384', '--import', 'tsx', runner, ...args], { encoding: 'utf8', maxBuffer: 1 << 26 });
  const last = child.stdout.trim().split('\n').pop() || '';
  if (!last.startsWith('{')) throw new Error(`runner failed (${child.status ?? child.signal}): ${child.stderr}`);
  return { ...JSON.parse(last), stderr: child.stderr.trim() };
}

const dir = values.keep ?? await mkdtemp(join(tmpdir(), 'ffd-bench-io-'));
try {
  const runner = join(dir, 'runner.mts');
  await writeFile(runner, RUNNER);
  await writeFile(join(dir, 'L.json'), JSON.stringify({
    format: 'latticework/lattice', version: 1, origin: [-0.1, -0.1, -0.5], axes: [[1.2, 0, 0], [0, 1.2, 0], [0, 0, 1]],
    counts: [2, 2, 2], basis: 'bernstein', outside: 'keep',
    points: [[-0.1, -0.1, -0.5], [-0.1, -0.1, 0.5], [-0.1, 1.1, -0.5], [-0.1, 1.1, 0.5], [1.1, -0.1, -0.5], [1.1, -0.1, 0.5], [1.1, 1.1, -0.5], [1.3, 1.3, 0.7]],
  }));
  const cases: [string, (path: string, n: number) => Promise<number>, number][] = [
    ...smoothSizes.map((n) => ['smooth', smoothObj, n] as [string, typeof smoothObj, number]),
    ...plainSizes.map((n) => ['plain', plainObj, n] as [string, typeof plainObj, number]),
    ...flatSizes.map((n) => ['flat', flatObj, n] as [string, typeof flatObj, number]),
  ];
  console.log('| file | vertices | size MB | exit | seconds | peak RSS MB | RSS MB per M vertices |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const [kind, make, n] of cases) {
    const path = join(dir, `${kind}-${n}.obj`);
    const vertices = await make(path, n);
    const size = (await stat(path)).size;
    const run = await measure(runner, ['deform', '-l', join(dir, 'L.json'), path, '-o', join(dir, 'out.obj')]);
    const rssMb = run.maxRssKiB / 1024;
    console.log(`| ${kind} OBJ${kind === 'flat' ? ` (${n} triangles)` : kind === 'plain' ? ' (faces, no normals)' : ''} | ${vertices} | ${(size / 1e6).toFixed(0)} | ${run.code} | ${(run.ms / 1000).toFixed(1)} | ${rssMb.toFixed(0)} | ${(rssMb / (vertices / 1e6)).toFixed(0)} |`);
    if (run.code !== 0) console.log(`  stderr: ${run.stderr}`);
    await rm(path, { force: true });
    await rm(join(dir, 'out.obj'), { force: true });
  }
  const ply = join(dir, 'claims.ply');
  await writeFile(ply, 'ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n');
  const claim = await measure(runner, ['fit', ply, '-o', join(dir, 'f.json')]);
  console.log(`\nPLY claiming 2^31 vertices: exit ${claim.code} in ${claim.ms.toFixed(0)} ms, peak RSS ${(claim.maxRssKiB / 1024).toFixed(0)} MB: ${claim.stderr}`);
} finally {
  if (!values.keep) await rm(dir, { recursive: true, force: true });
}
