// ffd deform --lattice L IN... --out-dir DIR (issue 18 part 3): each input written as DIR/<its name>,
// the same bytes as one `ffd deform --out` per input, with --threads and --weights; the whole set or
// nothing on failure; the usage rules and bounds.
import { Document, NodeIO } from '@gltf-transform/core';
import { spawn } from 'node:child_process';
import { chmod, mkdir, readdir, readFile, stat, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Lattice, stringifyLattice } from '../../src/core/index.js';
import { OutputBatch } from '../../src/cli/outputBatch.js';
import { NODE_WRITE_FS, type WriteFs } from '../../src/cli/outputSet.js';
import { runCli, withTempDir } from './cliHarness.js';
import { gltfJson, triangleBin, writeGltf } from './gltfFixture.js';

const OBJ = ['o quad', 'v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 1 1 1', 'f 1 2 3', 'f 2 4 3', ''].join('\n');
const N = 40000; // above two worker chunks, so --threads 2 really splits this input

function bigPly(): string {
  const lines = ['ply', 'format ascii 1.0', `element vertex ${N}`, 'property float x', 'property float y', 'property float z', 'property float w', 'end_header'];
  for (let i = 0; i < N; i++) lines.push(`${((i * 37) % 101) / 101} ${((i * 53) % 97) / 97} ${((i * 71) % 89) / 89} ${(i % 5) / 4}`);
  return `${lines.join('\n')}\n`;
}

async function glb(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const prim = doc.createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0.5])).setBuffer(buffer))
    .setAttribute('_WEIGHT', doc.createAccessor().setType('SCALAR').setArray(new Float32Array([1, 0, 0.5])).setBuffer(buffer));
  doc.createScene().addChild(doc.createNode('n').setMesh(doc.createMesh('m').addPrimitive(prim)));
  return new NodeIO().writeBinary(doc);
}

function bentLattice(): string {
  const l = new Lattice({ frame: { origin: [-0.1, -0.1, -0.1], axes: [[1.2, 0, 0], [0, 1.2, 0], [0, 0, 1.2]] }, counts: [3, 3, 3], basis: 'bernstein' });
  for (let q = 0; q < l.count; q++) { const p = l.getPoint(q); l.setPoint(q, [p[0] + 0.1 * p[1], p[1] + 0.05 * Math.sin(q), p[2] + 0.2]); }
  return stringifyLattice(l);
}

async function setUp(dir: string): Promise<string[]> {
  await writeFile(join(dir, 'L.json'), bentLattice());
  await writeFile(join(dir, 'a.obj'), OBJ);
  await writeFile(join(dir, 'b.glb'), await glb());
  await writeFile(join(dir, 'c.ply'), bigPly());
  return ['a.obj', 'b.glb', 'c.ply'].map((name) => join(dir, name));
}

async function snapshot(dir: string): Promise<Record<string, string>> {
  const out: Record<string, string> = {};
  for (const name of (await readdir(dir)).sort()) {
    const path = join(dir, name);
    out[name] = (await stat(path)).isDirectory() ? 'dir' : (await readFile(path)).toString('base64');
  }
  return out;
}

describe('ffd deform --out-dir', () => {
  it('writes each input under its own name, byte for byte what --out writes, on 1 and 2 threads; makes DIR', () => withTempDir(async (dir) => {
    const inputs = await setUp(dir);
    for (const threads of ['1', '2']) {
      const outDir = join(dir, `out${threads}`, 'deep');
      const run = await runCli(['deform', '-l', join(dir, 'L.json'), ...inputs, '--out-dir', outDir, '--threads', threads]);
      expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
      expect((await readdir(outDir)).sort()).toEqual(['a.obj', 'b.glb', 'c.ply']);
    }
    for (const input of inputs) {
      const name = input.slice(dir.length + 1);
      expect((await runCli(['deform', '-l', join(dir, 'L.json'), input, '--out', join(dir, `single-${name}`)])).code).toBe(0);
      const single = await readFile(join(dir, `single-${name}`));
      expect(single.equals(await readFile(input))).toBe(false);
      expect((await readFile(join(dir, 'out1', 'deep', name))).equals(single)).toBe(true);
      expect((await readFile(join(dir, 'out2', 'deep', name))).equals(single)).toBe(true);
    }
  }));

  it('--weights NAME is read from each input (glTF attribute, PLY property): as one --out run per input', () => withTempDir(async (dir) => {
    const [, glbIn, plyIn] = await setUp(dir);
    const weights = ['--weights', '_WEIGHT'];
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), glbIn, '--weights', 'w', plyIn, '--out-dir', join(dir, 'out')]);
    // one NAME for every input: b.glb has no "w"
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(/b\.glb: mesh "m" primitive 0: no "w" vertex attribute/);
    await writeFile(plyIn, bigPly().replace('property float w', 'property float _WEIGHT'));
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), glbIn, plyIn, ...weights, '--out-dir', join(dir, 'out')])).stderr).toBe('');
    for (const input of [glbIn, plyIn]) {
      const name = input.slice(dir.length + 1);
      expect((await runCli(['deform', '-l', join(dir, 'L.json'), input, ...weights, '--out', join(dir, `single-${name}`)])).code).toBe(0);
      expect((await readFile(join(dir, 'out', name))).equals(await readFile(join(dir, `single-${name}`)))).toBe(true);
    }
    const obj = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'a.obj'), glbIn, ...weights, '--out-dir', join(dir, 'out2')]);
    expect(obj.stderr).toMatch(/a\.obj: --weights _WEIGHT: a \.obj file has no per-vertex attributes/);
  }));

  it('all or nothing: a bad later input or an unwritable later output leaves DIR as it was (or not there)', () => withTempDir(async (dir) => {
    const [objIn, glbIn, plyIn] = await setUp(dir);
    await writeFile(plyIn, 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n');
    const fresh = await runCli(['deform', '-l', join(dir, 'L.json'), objIn, glbIn, plyIn, '--out-dir', join(dir, 'new', 'out')]);
    expect(fresh.code).toBe(1);
    expect(fresh.stderr).toMatch(/^ffd: \S*c\.ply: PLY vertex element has no y, z properties\n$/);
    expect((await readdir(dir)).sort()).toEqual(['L.json', 'a.obj', 'b.glb', 'c.ply']); // new/ and new/out removed again
    expect(fresh.stderr.split('\n')).toHaveLength(2);

    // a .gltf among them: its .bin is part of the set, written with it or not at all
    const gltfIn = await writeGltf(dir, 't.gltf', gltfJson('t-data.bin'), { 't-data.bin': triangleBin() });
    const withGltf = await runCli(['deform', '-l', join(dir, 'L.json'), objIn, gltfIn, plyIn, '--out-dir', join(dir, 'g')]);
    expect(withGltf.code).toBe(1);
    expect((await readdir(dir)).includes('g')).toBe(false);
    await writeFile(plyIn, bigPly());
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), objIn, gltfIn, plyIn, '--out-dir', join(dir, 'g')])).stderr).toBe('');
    expect((await readdir(join(dir, 'g'))).sort()).toEqual(['a.obj', 'c.ply', 't.bin', 't.gltf']);
    const outDir = join(dir, 'out');
    await mkdir(outDir);
    await writeFile(join(outDir, 'a.obj'), 'old a');
    await writeFile(join(outDir, 'c.ply'), 'old c');
    await chmod(join(outDir, 'c.ply'), 0o444);
    const before = await snapshot(outDir);
    const readOnly = await runCli(['deform', '-l', join(dir, 'L.json'), objIn, glbIn, plyIn, '--out-dir', outDir]);
    expect(readOnly.stderr).toMatch(/c\.ply: cannot write: the file is read-only/);
    expect(await snapshot(outDir)).toEqual(before);
  }));

  it('never writes over an input: DIR the inputs\' own folder is refused, nothing written', () => withTempDir(async (dir) => {
    const inputs = await setUp(dir);
    const before = await snapshot(dir);
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), ...inputs, '--out-dir', dir]);
    expect(run.code).toBe(2);
    expect(run.stderr).toMatch(/a\.obj: is also an input of this command; ffd does not write over a file it read/);
    expect(await snapshot(dir)).toEqual(before);
  }));

  it('usage: --out with several inputs, --out with --out-dir, neither, one name twice, --weights-file, too many inputs', () => withTempDir(async (dir) => {
    const [objIn, glbIn] = await setUp(dir);
    await mkdir(join(dir, 'sub'));
    await writeFile(join(dir, 'sub', 'a.obj'), OBJ);
    await writeFile(join(dir, 'w.txt'), '0\n1\n0\n1\n');
    const l = ['deform', '-l', join(dir, 'L.json')];
    const cases: Array<[string[], RegExp]> = [
      [[objIn, glbIn, '--out', join(dir, 'x.obj')], /--out names one file but there are 2 inputs; use --out-dir DIR/],
      [[objIn, '--out', join(dir, 'x.obj'), '--out-dir', join(dir, 'o')], /--out and --out-dir: give one of them/],
      [[objIn], /give --out OUT \(one input\) or --out-dir DIR/],
      [[objIn, join(dir, 'sub', 'A.OBJ'), '--out-dir', join(dir, 'o')], /a\.obj and \S*A\.OBJ would both be written as \S*o\/A\.OBJ; --out-dir needs inputs of different names/],
      [[objIn, glbIn, '--weights-file', join(dir, 'w.txt'), '--out-dir', join(dir, 'o')], /--weights-file gives the weights of one input, and there are 2/],
      [[objIn, '--out-dir', ''], /--out-dir needs a folder name/],
      [[...Array.from({ length: 1001 }, (_, i) => join(dir, `m${i}.obj`)), '--out-dir', join(dir, 'o')], /1001 inputs; ffd deform takes at most 1000 at once/],
    ];
    for (const [args, message] of cases) {
      const run = await runCli([...l, ...args]);
      expect(run.code).toBe(2);
      expect(run.stderr).toMatch(message);
      expect(run.stderr.trim().split('\n')).toHaveLength(1);
    }
    expect((await readdir(dir)).includes('o')).toBe(false);
    const help = await runCli(['deform', '--help']);
    expect(help.stdout).toMatch(/--out-dir <dir>/);
  }));
});

describe('OutputBatch: a rename that fails after others puts every replaced file back', () => {
  it('the old files keep their bytes and inode, the new names are gone, no temporary or backup is left', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'a'), 'old a');
    await writeFile(join(dir, 'c'), 'old c');
    const inodes = [(await stat(join(dir, 'a'))).ino, (await stat(join(dir, 'c'))).ino];
    let renames = 0;
    const fs: WriteFs = {
      write: NODE_WRITE_FS.write,
      rename: async (from, to) => {
        if (++renames === 3) throw Object.assign(new Error('EIO: i/o error, rename'), { code: 'EIO' });
        return NODE_WRITE_FS.rename(from, to);
      },
    };
    const batch = new OutputBatch(fs);
    for (const name of ['a', 'b', 'c']) await batch.set.stage(join(dir, name), `new ${name}`);
    await expect(batch.commit()).rejects.toThrow(/EIO/);
    await batch.abort();
    expect((await readdir(dir)).sort()).toEqual(['a', 'c']);
    expect([await readFile(join(dir, 'a'), 'utf8'), await readFile(join(dir, 'c'), 'utf8')]).toEqual(['old a', 'old c']);
    expect([(await stat(join(dir, 'a'))).ino, (await stat(join(dir, 'c'))).ino]).toEqual(inodes);
    const ok = new OutputBatch();
    for (const name of ['a', 'b']) await ok.set.stage(join(dir, name), `new ${name}`);
    await ok.commit();
    expect((await readdir(dir)).sort()).toEqual(['a', 'b', 'c']);
    expect(await readFile(join(dir, 'a'), 'utf8')).toBe('new a');
  }));
});

describe('a signal while a set is renamed', () => {
  it('SIGTERM after one replacing rename: the old file is back, no temporary or link is left, the folder made is gone', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'a'), 'old a');
    const outputSet = new URL('../../src/cli/outputSet.ts', import.meta.url).pathname;
    const script = join(dir, 'stuck.mts');
    await writeFile(script, [
      "import { mkdirSync, rmdirSync } from 'node:fs';",
      `import { NODE_WRITE_FS, OutputSet } from ${JSON.stringify(outputSet)};`,
      'setInterval(() => undefined, 1000);',
      'let renames = 0;',
      'const set = new OutputSet({ write: NODE_WRITE_FS.write, rename: async (from, to) => {',
      '  if (++renames === 2) { process.stdout.write("ready\\n"); await new Promise(() => undefined); }',
      '  return NODE_WRITE_FS.rename(from, to);',
      '} }, { restoreReplaced: true });',
      `mkdirSync(${JSON.stringify(join(dir, 'made'))});`,
      `set.cleanUpOnSignal(() => rmdirSync(${JSON.stringify(join(dir, 'made'))}));`,
      `await set.stage(${JSON.stringify(join(dir, 'a'))}, 'new a');`,
      `await set.stage(${JSON.stringify(join(dir, 'made', 'b'))}, 'new b');`,
      'await set.commit();',
    ].join('\n'));
    const child = spawn(process.execPath, ['--import', 'tsx', script], { stdio: ['ignore', 'pipe', 'inherit'] });
    await new Promise<void>((resolve, reject) => {
      child.stdout!.on('data', (chunk: Buffer) => { if (chunk.toString().includes('ready')) resolve(); });
      child.on('exit', (code) => reject(new Error(`child exited early (${code})`)));
    });
    expect(await readFile(join(dir, 'a'), 'utf8')).toBe('new a'); // the first rename has happened
    const exited = new Promise((resolve) => child.on('exit', (_code, signal) => resolve(signal)));
    child.kill('SIGTERM');
    expect(await exited).toBe('SIGTERM');
    expect((await readdir(dir)).sort()).toEqual(['a', 'stuck.mts']);
    expect(await readFile(join(dir, 'a'), 'utf8')).toBe('old a');
  }), 30000);
});
