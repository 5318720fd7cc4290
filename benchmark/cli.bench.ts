// npm run bench:cli [-- --side 1000] [-- --runs 5] [-- --formats obj,ply] [-- --profile] [-- --keep DIR] [-- --before DIR]
// Whole-process wall time of `node bin/ffd.js deform --lattice L.json IN --out OUT` (the compiled CLI in
// dist/: run `npm run build:lib` first) on a side×side-vertex UV sphere (1000: 1M vertices, 2M triangles)
// as OBJ, binary PLY, ASCII PLY, binary STL and GLB, with `--threads 1` and the default, beside a floor:
// a node process that reads the same bytes with ffd's reader and writes them with ffd's atomic write
// (temporary, fsync, rename): the disk, memory and start-up limit of the machine. The rows of one format
// take turns run by run, so they see the same load on a shared machine. --profile adds, per format, the
// ms of each phase of one in-process --threads 1 run (benchmark/cliPhases.ts). --before DIR adds the rows
// of another built checkout's bin/ffd.js (e.g. the commit before a change), taking turns with these.
import { spawnSync } from 'node:child_process';
import { mkdir, mkdtemp, readFile, rm, stat, writeFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { loadavg, tmpdir, availableParallelism } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { performance } from 'node:perf_hooks';
import { CLI_FORMATS, writeCliMeshes, type CliFormat } from './cliMeshes.js';

const { values } = parseArgs({ options: {
  side: { type: 'string' }, runs: { type: 'string' }, formats: { type: 'string' }, profile: { type: 'boolean' }, keep: { type: 'string' }, before: { type: 'string' },
} });
const side = Number(values.side ?? 1000);
const runs = Number(values.runs ?? 5);
const formats = (values.formats?.split(',') ?? [...CLI_FORMATS]) as CliFormat[];
const root = fileURLToPath(new URL('..', import.meta.url));
const bin = join(root, 'bin/ffd.js');
if (!existsSync(join(root, 'dist/cli/main.js'))) throw new Error('dist/cli/main.js is missing: run `npm run build:lib` first');

// The floor: ffd's own reader and atomic writer, nothing in between.
const FLOOR = `
const { readWholeFile } = await import(${JSON.stringify(join(root, 'dist/cli/chunkedRead.js'))});
const { writeFileAtomic } = await import(${JSON.stringify(join(root, 'dist/cli/atomicWrite.js'))});
const [input, out] = process.argv.slice(2);
await writeFileAtomic(out, await readWholeFile(input));
`;

const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const load = (): string => loadavg().map((x) => x.toFixed(2)).join(' ');

function timed(args: string[]): number {
  const started = performance.now();
  const child = spawnSync(process.execPath, args, { encoding: 'utf8', maxBuffer: 1 << 24 });
  const ms = performance.now() - started;
  if (child.status !== 0) throw new Error(`${args.join(' ')} failed (${child.status ?? child.signal}): ${child.stderr}`);
  return ms;
}

interface Row { name: string; args: string[]; out?: string; ms: number[] }

const dir = values.keep ?? await mkdtemp(join(tmpdir(), 'ffd-bench-cli-'));
await mkdir(dir, { recursive: true });
try {
  const haveMeshes = values.keep && formats.every((f) => existsSync(join(dir, `sphere.${f}`))) && existsSync(join(dir, 'L.json'));
  if (!haveMeshes) await writeCliMeshes(dir, side, side);
  const floor = join(dir, 'floor.mjs');
  await writeFile(floor, FLOOR);
  const lattice = join(dir, 'L.json');
  console.log(`ffd deform, ${side * side} vertices, ${2 * (side - 1) * side} triangles; ${runs} runs per row; node ${process.version}, ${availableParallelism()} cores`);
  console.log(`load average before: ${load()}\n`);

  const startup: Row[] = [
    { name: 'node -e 0', args: ['-e', '0'], ms: [] },
    { name: 'ffd --version', args: [bin, '--version'], ms: [] },
  ];
  for (let r = 0; r < runs; r++) for (const row of startup) row.ms.push(timed(row.args));
  console.log('| start-up | median ms | best ms |\n| --- | ---: | ---: |');
  for (const row of startup) console.log(`| ${row.name} | ${median(row.ms).toFixed(0)} | ${Math.min(...row.ms).toFixed(0)} |`);

  // × --threads 1: the default's median over --threads 1's of the same checkout (goal: never above 1)
  console.log('\n| input | MB | run | median s | best s | × floor | × --threads 1 |\n| --- | ---: | --- | ---: | ---: | ---: | ---: |');
  for (const format of formats) {
    const input = join(dir, `sphere.${format}`);
    const ext = format === 'ascii.ply' ? 'ply' : format;
    const rows: Row[] = [
      { name: 'floor (read + write the bytes)', args: [floor, input, join(dir, `floor.${ext}`)], ms: [] },
      { name: '--threads 1', args: [bin, 'deform', '--lattice', lattice, input, '--out', join(dir, `t1.${ext}`), '--threads', '1'], out: join(dir, `t1.${ext}`), ms: [] },
      { name: 'default threads', args: [bin, 'deform', '--lattice', lattice, input, '--out', join(dir, `tN.${ext}`)], out: join(dir, `tN.${ext}`), ms: [] },
    ];
    if (values.before) {
      const old = join(values.before, 'bin/ffd.js');
      rows.push(
        { name: 'before: --threads 1', args: [old, 'deform', '--lattice', lattice, input, '--out', join(dir, `b1.${ext}`), '--threads', '1'], out: join(dir, `b1.${ext}`), ms: [] },
        { name: 'before: default threads', args: [old, 'deform', '--lattice', lattice, input, '--out', join(dir, `bN.${ext}`)], out: join(dir, `bN.${ext}`), ms: [] },
      );
    }
    for (const row of rows) timed(row.args); // untimed: page cache, first write of each output
    for (let r = 0; r < runs; r++) for (const row of rows) row.ms.push(timed(row.args));
    const [one, many] = [await readFile(rows[1].out!), await readFile(rows[2].out!)];
    if (!one.equals(many)) throw new Error(`${format}: --threads 1 and the default wrote different bytes`);
    for (const row of rows.slice(3)) if (!(await readFile(row.out!)).equals(one)) throw new Error(`${format}: ${row.name} wrote different bytes`);
    const mb = (await stat(input)).size / 1e6;
    const base = median(rows[0].ms);
    rows.forEach((row, r) => {
      const one = r === 2 ? rows[1] : r === 4 ? rows[3] : undefined;
      const versusOne = one ? (median(row.ms) / median(one.ms)).toFixed(2) : '';
      console.log(`| ${format} | ${mb.toFixed(0)} | ${row.name} | ${(median(row.ms) / 1000).toFixed(2)} | ${(Math.min(...row.ms) / 1000).toFixed(2)} | ${(median(row.ms) / base).toFixed(1)} | ${versusOne} |`);
    });
  }
  console.log(`\nload average after: ${load()}`);

  if (values.profile) {
    const phases = join(root, 'benchmark/cliPhases.ts');
    console.log('\nPhases of one in-process --threads 1 run (median ms of the runs; `deform` is bind + evaluate again, for real):');
    let header = false;
    for (const format of formats) {
      const ext = format === 'ascii.ply' ? 'ply' : format;
      const samples: Record<string, number>[] = [];
      for (let r = 0; r < runs; r++) {
        const child = spawnSync(process.execPath, ['--import', 'tsx', phases, lattice, join(dir, `sphere.${format}`), join(dir, `p.${ext}`)], { encoding: 'utf8', cwd: root });
        if (child.status !== 0) throw new Error(`phases ${format}: ${child.stderr}`);
        samples.push(JSON.parse(child.stdout.trim().split('\n').pop()!));
      }
      const names = ['import', 'lattice', 'read', 'parse', 'read+parse', 'bind', 'evaluate', 'deform', 'format', 'write', 'format+write', 'total'];
      if (!header) {
        console.log(`| input | ${names.join(' | ')} |\n| --- |${names.map(() => ' ---: |').join('')}`);
        header = true;
      }
      console.log(`| ${format} | ${names.map((n) => (n in samples[0] ? median(samples.map((s) => s[n])).toFixed(0) : '')).join(' | ')} |`);
    }
  }
} finally {
  if (!values.keep) await rm(dir, { recursive: true, force: true });
}
