// No command writes over a file it read (docs/cli.md, "What OUT may be"): every read is recorded by
// its real path and every output checked against them, so `./a/../P.json` and symbolic links count.
// The one exception is the file a command is asked to update in place: the lattice of `resample`
// and `match`, the input of `deform`.
import { mkdir, readdir, readFile, symlink, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice, stringifyAnimation } from '../../src/core/index.js';
import { parseObj } from '../../src/io/index.js';
import { gltfJson, LATTICE, triangleBin, writeGltf } from './gltfFixture.js';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0.25 0.25 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 1 3 4\n';
const PAIRS = '0.2 0.2 0.2 0.25 0.2 0.2\n';

/** The files of `dir` (and one level below) and their bytes. */
async function snapshot(dir: string): Promise<Record<string, string>> {
  const out: Record<string, string> = {};
  for (const entry of await readdir(dir, { withFileTypes: true, recursive: true })) {
    if (entry.isFile() || entry.isSymbolicLink()) {
      const path = join(entry.parentPath, entry.name);
      out[path.slice(dir.length + 1)] = await readFile(path, 'base64').catch(() => '(dangling)');
    }
  }
  return out;
}

async function expectRefused(dir: string, args: string[], message: RegExp): Promise<void> {
  const before = await snapshot(dir);
  const run = await runCli(args);
  expect(run.stderr.replaceAll(dir + '/', '')).toMatch(message);
  expect(run.stderr.trimEnd().split('\n')).toHaveLength(1);
  expect(run.code).toBe(2);
  expect(await snapshot(dir)).toEqual(before);
}

const READ = /does not write over a file it read/;

describe('no command writes over a file it read', () => {
  it('ffd match: not the pairs file, not the --preserve-volume mesh, not by another name or a link', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'L.json'), LATTICE);
    await writeFile(join(dir, 'closed.obj'), OBJ);
    await writeFile(join(dir, 'mesh.obj'), OBJ);
    await mkdir(join(dir, 'sub'));
    for (const name of ['P.txt', 'P.json']) await writeFile(join(dir, name), PAIRS);
    await symlink('P.json', join(dir, 'link.json'));
    const match = (pairs: string, out: string, ...more: string[]) => ['match', '-l', join(dir, 'L.json'), '-p', join(dir, pairs), ...more, '-o', out];
    await expectRefused(dir, match('P.txt', join(dir, 'P.txt')), /^ffd: --out \S*P\.txt: ffd match writes a lattice file; the name must end in \.json or \.prm\n$/);
    await expectRefused(dir, match('P.txt', join(dir, 'mesh.obj')), /must end in \.json or \.prm/);
    await expectRefused(dir, match('P.txt', join(dir, 'closed.obj'), '--preserve-volume', join(dir, 'closed.obj')), /must end in \.json or \.prm/);
    await expectRefused(dir, match('P.json', join(dir, 'P.json')), READ);
    await expectRefused(dir, match('P.json', `${dir}/sub/../P.json`), READ);
    await expectRefused(dir, match('P.json', join(dir, 'link.json')), /^ffd: link\.json: is the same file as the input P\.json; ffd does not write over a file it read/);
    expect(await readFile(join(dir, 'P.json'), 'utf8')).toBe(PAIRS);
  }));

  it('ffd match and ffd resample still update their lattice in place, by any name', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'L.json'), LATTICE);
    await writeFile(join(dir, 'P.txt'), PAIRS);
    await symlink('L.json', join(dir, 'link.json'));
    const matched = await runCli(['match', '-l', join(dir, 'L.json'), '-p', join(dir, 'P.txt'), '-o', `${dir}/./L.json`]);
    expect(matched.stderr).toBe('');
    expect(matched.code).toBe(0);
    expect(await readFile(join(dir, 'L.json'), 'utf8')).not.toBe(LATTICE);
    const resampled = await runCli(['resample', '-l', join(dir, 'link.json'), '-c', '5', '-o', join(dir, 'L.json')]);
    expect(resampled).toEqual({ code: 0, stdout: '', stderr: '' });
    expect(JSON.parse(await readFile(join(dir, 'L.json'), 'utf8')).counts).toEqual([5, 5, 5]);
  }));

  it('ffd fit: not a file the glTF references, even one named .json', () => withTempDir(async (dir) => {
    const input = await writeGltf(dir, 'm.gltf', gltfJson('data.json'), { 'data.json': triangleBin() });
    await expectRefused(dir, ['fit', input, '-o', join(dir, 'data.json')], /^ffd: data\.json: is the same file as the input data\.json \(referenced by m\.gltf\); ffd does not write over a file it read \(choose another output name\)\n$/);
  }));

  it('ffd deform: not its lattice; its input only when asked to (OUT = IN)', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'lattice.obj'), LATTICE); // a lattice file with an odd name
    await writeFile(join(dir, 'in.obj'), OBJ);
    await expectRefused(dir, ['deform', '-l', join(dir, 'lattice.obj'), join(dir, 'in.obj'), '-o', join(dir, 'lattice.obj')], READ);
    const inPlace = await runCli(['deform', '-l', join(dir, 'lattice.obj'), join(dir, 'in.obj'), '-o', join(dir, 'in.obj')]);
    expect(inPlace).toEqual({ code: 0, stdout: '', stderr: '' });
  }));

  it('ffd bake: no frame replaces the input mesh', () => withTempDir(async (dir) => {
    const lattice = fitLattice(parseObj(OBJ).positions, { counts: [2, 2, 2] });
    const bent = lattice.clone();
    bent.setPoint(7, bent.getPoint(7).map((v) => v + 0.3) as [number, number, number]);
    await writeFile(join(dir, 'A.json'), stringifyAnimation(createAnimation({ lattice, keys: [{ time: 0, points: lattice.points }, { time: 1, points: bent.points }] })));
    await writeFile(join(dir, 'f_0000.obj'), OBJ);
    await expectRefused(dir, ['bake', '-a', join(dir, 'A.json'), join(dir, 'f_0000.obj'), '--frames', '2', '-o', join(dir, 'f_%04d.obj')], /^ffd: --out \S*f_%04d\.obj: frame 0 \(\S*f_0000\.obj\) is \S*f_0000\.obj, which this command reads; write the frames elsewhere\n$/);
  }));
});
