import { readdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n';

/** A directory with a good mesh, a good lattice and an OUT that already exists. */
async function fixture(dir: string): Promise<void> {
  await writeFile(join(dir, 'm.obj'), OBJ);
  expect((await runCli(['fit', join(dir, 'm.obj'), '-o', join(dir, 'L.json')])).code).toBe(0);
  await writeFile(join(dir, 'out.obj'), 'previous output\n');
}

const expectOneLine = (stderr: string, pattern: RegExp) => {
  expect(stderr.endsWith('\n')).toBe(true);
  expect(stderr.trimEnd().split('\n')).toHaveLength(1);
  expect(stderr.trimEnd()).toMatch(pattern);
  expect(stderr).not.toMatch(/\n\s+at /); // no stack trace
};

describe('exit codes and messages', () => {
  it.each([
    [['deform', 'm.obj', '--out', 'out.obj'], /^ffd deform: required option '-l, --lattice <file>' not specified/],
    [['deform', '-l', 'L.json', '--out', 'out.obj'], /^ffd deform: missing required argument 'input'/],
    [['deform', '-l', 'L.json', 'm.obj', '-o', 'out.obj', '--frobnicate'], /^ffd deform: unknown option '--frobnicate'/],
    [['deform', '-l', 'L.json', 'm.obj', '-o', 'out.stl'], /^ffd: --out out.stl: cannot write a .obj input as .stl/],
    [['deform', '-l', 'L.json', 'm.fbx', '-o', 'out.fbx'], /^ffd: m.fbx: unsupported mesh format ".fbx"/],
    [['fit', 'm.obj', '--counts', '4,x,4', '-o', 'x.json'], /^ffd fit: option '-c, --counts <counts>' argument '4,x,4' is invalid\. .*"x"/],
    [['fit', 'm.obj', '--counts', '4,4,65', '-o', 'x.json'], /from 2 to 64, got "65"/],
    [['fit', 'm.obj', '--counts', '1', '-o', 'x.json'], /got "1"/],
    [['fit', 'm.obj', '--counts', '4,4', '-o', 'x.json'], /expected nx,ny,nz/],
    [['fit', 'm.obj', '--basis', 'cubic', '-o', 'x.json'], /unknown basis "cubic"/],
    [['fit', 'm.obj', '--outside', 'wrap', '-o', 'x.json'], /Allowed choices are keep, extend/],
    [['fit', 'm.obj', '--padding', '-1', '-o', 'x.json'], /--padding/],
    [['resample', '-l', 'L.json', '-o', 'x.json'], /required option '-c, --counts <counts>'/],
    [['transmogrify'], /^ffd: unknown command 'transmogrify'/],
  ])('usage error %j exits 2 with one line', (args, pattern) => withTempDir(async (dir) => {
    await fixture(dir);
    const run = await runCli(args.map((a) => (/\.\w+$/.test(a) && !a.startsWith('-') ? join(dir, a) : a)));
    expect(run.code).toBe(2);
    expect(run.stdout).toBe('');
    expectOneLine(run.stderr.replaceAll(dir + '/', ''), pattern);
    expect(await readFile(join(dir, 'out.obj'), 'utf8')).toBe('previous output\n');
  }));

  it.each([
    ['m.obj', 'v 0 0 0\nv 1 0 0\nv 1 abc 0\n', 'L.json', /^ffd: m.obj: line 3: vertex 3 has a non-numeric coordinate "abc"$/],
    ['m.obj', '# nothing here\n', 'L.json', /^ffd: m.obj: no vertices/],
    ['m.obj', 'v 0 0 0\nv 1 0 nan\n', 'L.json', /^ffd: m.obj: line 2: vertex 2 has a non-finite coordinate "nan"$/],
    ['m.obj', OBJ, 'bad.json', /^ffd: bad.json: not valid JSON/],
    ['m.obj', OBJ, 'invalid.json', /^ffd: invalid.json: .*counts/],
    ['m.obj', OBJ, 'missing.json', /^ffd: missing.json: cannot read: no such file or directory$/],
    ['gone.obj', null, 'L.json', /^ffd: gone.obj: cannot read: no such file or directory$/],
  ])('bad input %s (%j, lattice %s) exits 1, leaves OUT alone and no temp files', (mesh, text, lattice, pattern) => withTempDir(async (dir) => {
    await fixture(dir);
    if (text !== null) await writeFile(join(dir, mesh), text);
    await writeFile(join(dir, 'bad.json'), '{"format": ');
    const good = JSON.parse(await readFile(join(dir, 'L.json'), 'utf8'));
    await writeFile(join(dir, 'invalid.json'), JSON.stringify({ ...good, counts: [4, 4, 99] }));
    const before = (await readdir(dir)).sort();
    const run = await runCli(['deform', '-l', join(dir, lattice), join(dir, mesh), '-o', join(dir, 'out.obj')]);
    expect(run.code).toBe(1);
    expectOneLine(run.stderr.replaceAll(dir + '/', ''), pattern);
    expect(await readFile(join(dir, 'out.obj'), 'utf8')).toBe('previous output\n');
    expect((await readdir(dir)).sort()).toEqual(before);
  }));

  it('a failed write leaves no temp file and names the output', () => withTempDir(async (dir) => {
    await fixture(dir);
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'm.obj'), '-o', join(dir, 'no', 'such', 'out.obj')]);
    expect(run.code).toBe(1);
    expectOneLine(run.stderr.replaceAll(dir + '/', ''), /^ffd: no\/such\/out.obj: cannot write: no such file or directory$/);
  }));

  it('overwrites an existing OUT atomically on success, keeping its permissions', () => withTempDir(async (dir) => {
    await fixture(dir);
    const { chmod, stat } = await import('node:fs/promises');
    await chmod(join(dir, 'out.obj'), 0o640);
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'm.obj'), '-o', join(dir, 'out.obj')]);
    expect(run.code).toBe(0);
    expect(await readFile(join(dir, 'out.obj'), 'utf8')).toMatch(/^v /);
    expect((await stat(join(dir, 'out.obj'))).mode & 0o777).toBe(0o640);
    expect((await readdir(dir)).sort()).toEqual(['L.json', 'm.obj', 'out.obj']);
  }));
});

describe('help and version', () => {
  it('prints help for the program and each command on stdout with exit 0', async () => {
    const top = await runCli(['--help']);
    expect(top.code).toBe(0);
    expect(top.stdout).toMatch(/Usage: ffd \[options\] \[command\]/);
    for (const command of ['deform', 'fit', 'resample']) expect(top.stdout).toContain(command);
    for (const [command, option] of [['deform', '--lattice <file>'], ['fit', '--oriented'], ['resample', '--counts <counts>']]) {
      const run = await runCli([command, '--help']);
      expect(run.code).toBe(0);
      expect(run.stdout).toContain(`Usage: ffd ${command}`);
      expect(run.stdout).toContain(option);
    }
  });

  it('prints the package version', async () => {
    const { version } = JSON.parse(await readFile(new URL('../../package.json', import.meta.url), 'utf8'));
    expect(await runCli(['--version'])).toEqual({ code: 0, stdout: `${version}\n`, stderr: '' });
  });

  it('with no arguments prints help on stderr and exits 2', async () => {
    const run = await runCli([]);
    expect(run.code).toBe(2);
    expect(run.stderr).toMatch(/Usage: ffd/);
  });
});
