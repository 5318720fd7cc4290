// Every output lands whole: injected write failures (the WriteFs seam), signals to a real child
// process, permission bits, long names, leftovers of a killed run, --out checks.
import { NodeIO } from '@gltf-transform/core';
import { spawn } from 'node:child_process';
import { chmod, lstat, readdir, readFile, readlink, stat, symlink, writeFile } from 'node:fs/promises';
import type { FileHandle } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { writeFileAtomic } from '../../src/cli/atomicWrite.js';
import { loadMesh } from '../../src/cli/meshFiles.js';
import { NODE_WRITE_FS, type WriteFs } from '../../src/cli/outputSet.js';
import { gltfJson, LATTICE, triangleBin, writeGltf } from './gltfFixture.js';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n';
const enospc = (): Error => Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' });

/** A disk that fills up during the `failAt`-th file written (half of it lands first). */
function fullDisk(failAt: number): WriteFs {
  let files = 0;
  return {
    write: async (handle: FileHandle, data: Uint8Array) => {
      if (++files < failAt) return NODE_WRITE_FS.write(handle, data, '');
      await handle.write(data.subarray(0, data.length >> 1));
      throw enospc();
    },
    rename: NODE_WRITE_FS.rename,
  };
}

/** Renames fail from the `failAt`-th on. */
function failingRename(failAt: number): WriteFs {
  let renames = 0;
  return {
    write: NODE_WRITE_FS.write,
    rename: async (from, to) => {
      if (++renames >= failAt) throw Object.assign(new Error('EIO: i/o error, rename'), { code: 'EIO' });
      return NODE_WRITE_FS.rename(from, to);
    },
  };
}

/** Any change will do: every coordinate moves by 0.5. */
function moveAll(positions: Float64Array): void {
  for (let i = 0; i < positions.length; i++) positions[i] += 0.5;
}

async function snapshot(dir: string): Promise<Record<string, string>> {
  const out: Record<string, string> = {};
  for (const name of (await readdir(dir)).sort()) out[name] = (await readFile(join(dir, name))).toString('base64');
  return out;
}

describe('a failed write leaves the old output as it was', () => {
  it('single files: a full disk or a failed rename leaves the old file and no temporary', () => withTempDir(async (dir) => {
    const out = join(dir, 'out.obj');
    await writeFile(out, 'old');
    const before = await snapshot(dir);
    await expect(writeFileAtomic(out, 'x'.repeat(100000), fullDisk(1))).rejects.toThrow(/ENOSPC/);
    await expect(writeFileAtomic(out, 'new', failingRename(1))).rejects.toThrow(/EIO/);
    expect(await snapshot(dir)).toEqual(before);
  }));

  it('.gltf sets: at every failure point the old .gltf, its .bin and the folder are unchanged', () => withTempDir(async (dir) => {
    const input = await writeGltf(join(dir, 'in'), 'm.gltf', gltfJson('m.bin'), { 'm.bin': triangleBin() });
    await writeFile(join(dir, 'L.json'), LATTICE);
    const out = join(dir, 'in', 'o.gltf');
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), input, '-o', out])).code).toBe(0);
    const before = await snapshot(join(dir, 'in'));
    const cases: [string, WriteFs][] = [
      ['disk full writing the .bin', fullDisk(1)], ['disk full writing the .gltf', fullDisk(2)],
      ['renaming the .bin', failingRename(1)], ['renaming the .gltf', failingRename(2)],
    ];
    for (const [what, fs] of cases) {
      const mesh = await loadMesh(out, 'gltf');
      moveAll(mesh.document.positions);
      await expect(mesh.write(out, 'gltf', fs), what).rejects.toThrow(/cannot write/);
      expect(await snapshot(join(dir, 'in')), what).toEqual(before);
      await new NodeIO().read(out);
    }
    // and with no failure the new set is complete
    const mesh = await loadMesh(out, 'gltf');
    moveAll(mesh.document.positions);
    await mesh.write(out, 'gltf');
    const doc = await new NodeIO().read(out);
    expect(Array.from(doc.getRoot().listAccessors()[0].getArray()!)).not.toEqual(Array.from(new Float32Array(triangleBin().buffer)));
  }));
});

/** A child process that stages a 4 MB file, writes half of it and waits, reporting "ready". */
async function startStuckWriter(dir: string): Promise<ReturnType<typeof spawn>> {
  const script = join(dir, 'stuck.mts');
  const outputSet = new URL('../../src/cli/outputSet.ts', import.meta.url).pathname;
  await writeFile(script, [
    `import { OutputSet } from ${JSON.stringify(outputSet)};`,
    'setInterval(() => undefined, 1000);',
    'const set = new OutputSet({',
    '  write: async (handle, data) => { await handle.write(data.subarray(0, data.length >> 1)); process.stdout.write("ready\\n"); await new Promise(() => undefined); },',
    '  rename: async () => undefined,',
    '});',
    `await set.stage(${JSON.stringify(join(dir, 'out.obj'))}, new Uint8Array(4 << 20));`,
  ].join('\n'));
  const child = spawn(process.execPath, ['--import', 'tsx', script], { stdio: ['ignore', 'pipe', 'inherit'] });
  await new Promise<void>((resolve, reject) => {
    child.stdout!.on('data', (chunk: Buffer) => { if (chunk.toString().includes('ready')) resolve(); });
    child.on('exit', (code) => reject(new Error(`child exited early (${code})`)));
  });
  return child;
}

function exitOf(child: ReturnType<typeof spawn>): Promise<NodeJS.Signals | null> {
  return new Promise((resolve) => child.on('exit', (_code, signal) => resolve(signal)));
}

const temporaries = async (dir: string): Promise<string[]> => (await readdir(dir)).filter((f) => f.endsWith('.tmp'));

describe('signals', () => {
  for (const signal of ['SIGTERM', 'SIGINT'] as const) {
    it(`${signal} during a write removes the temporary file and ends the process by that signal`, () => withTempDir(async (dir) => {
      const child = await startStuckWriter(dir);
      expect(await temporaries(dir)).toHaveLength(1);
      const exited = exitOf(child);
      child.kill(signal);
      expect(await exited).toBe(signal);
      expect(await temporaries(dir)).toEqual([]);
    }), 30000);
  }

  it('a kill -9 leftover does not trip the next run into that folder', () => withTempDir(async (dir) => {
    const child = await startStuckWriter(dir);
    const exited = exitOf(child);
    child.kill('SIGKILL');
    await exited;
    const [leftover] = await temporaries(dir);
    expect(leftover).toBeDefined();
    await writeFile(join(dir, 'in.obj'), OBJ);
    await writeFile(join(dir, 'L.json'), LATTICE);
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.obj'), '-o', join(dir, 'out.obj')])).code).toBe(0);
    expect(await readFile(join(dir, 'out.obj'), 'utf8')).not.toBe(OBJ);
  }), 30000);
});

describe('what OUT may be', () => {
  async function setup(dir: string): Promise<(out: string) => Promise<{ code: number; stderr: string }>> {
    await writeFile(join(dir, 'in.obj'), OBJ);
    await writeFile(join(dir, 'L.json'), LATTICE);
    return (out) => runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.obj'), '-o', out]);
  }

  it('an existing OUT keeps its exact permission bits, whatever the umask', () => withTempDir(async (dir) => {
    const deform = await setup(dir);
    const previous = process.umask(0o077);
    try {
      for (const mode of [0o666, 0o640, 0o600, 0o755]) {
        const out = join(dir, `m${mode.toString(8)}.obj`);
        await writeFile(out, 'old');
        await chmod(out, mode);
        expect((await deform(out)).code).toBe(0);
        expect((await stat(out)).mode & 0o7777).toBe(mode);
      }
    } finally {
      process.umask(previous);
    }
  }));

  it('a read-only OUT is refused and left alone; a symlinked OUT replaces the file it points to', () => withTempDir(async (dir) => {
    const deform = await setup(dir);
    const readOnly = join(dir, 'ro.obj');
    await writeFile(readOnly, 'old');
    await chmod(readOnly, 0o444);
    const refused = await deform(readOnly);
    expect(refused.code).toBe(1);
    expect(refused.stderr).toMatch(/ro\.obj: cannot write: .*read-only/);
    expect(await readFile(readOnly, 'utf8')).toBe('old');

    await writeFile(join(dir, 'real.obj'), 'old');
    await symlink('real.obj', join(dir, 'link.obj'));
    expect((await deform(join(dir, 'link.obj'))).code).toBe(0);
    expect((await lstat(join(dir, 'link.obj'))).isSymbolicLink()).toBe(true);
    expect(await readlink(join(dir, 'link.obj'))).toBe('real.obj');
    expect(await readFile(join(dir, 'real.obj'), 'utf8')).toContain('v ');

    await symlink('missing.obj', join(dir, 'dangling.obj'));
    const dangling = await deform(join(dir, 'dangling.obj'));
    expect(dangling.code).toBe(1);
    expect(dangling.stderr).toContain('symbolic link');
  }));

  it('a legal output name of 255 bytes works, for single files and .gltf sets', () => withTempDir(async (dir) => {
    const deform = await setup(dir);
    const name = `${'é'.repeat(100)}${'x'.repeat(51)}.obj`;
    expect(Buffer.byteLength(name)).toBe(255);
    expect((await deform(join(dir, name))).code).toBe(0);
    expect(await readdir(dir)).toContain(name);

    const input = await writeGltf(dir, 'm.gltf', gltfJson('m.bin'), { 'm.bin': triangleBin() });
    const gltfName = `${'g'.repeat(250)}.gltf`;
    for (let run = 0; run < 2; run++) {
      const ran = await runCli(['deform', '-l', join(dir, 'L.json'), input, '-o', join(dir, gltfName)]);
      expect(ran.stderr).toBe('');
      expect(ran.code).toBe(0);
    }
    await new NodeIO().read(join(dir, gltfName));
  }));

  it('fit and resample refuse an --out that is not .json, leaving the file alone', () => withTempDir(async (dir) => {
    await setup(dir);
    const fit = await runCli(['fit', join(dir, 'in.obj'), '--out', join(dir, 'in.obj')]);
    expect(fit.code).toBe(2);
    expect(fit.stderr).toContain('must end in .json');
    expect(await readFile(join(dir, 'in.obj'), 'utf8')).toBe(OBJ);
    const resample = await runCli(['resample', '-l', join(dir, 'L.json'), '-c', '3', '--out', join(dir, 'in.obj')]);
    expect(resample.code).toBe(2);
    expect(await readFile(join(dir, 'in.obj'), 'utf8')).toBe(OBJ);
    expect((await runCli(['fit', join(dir, 'in.obj'), '--out', join(dir, 'fit.JSON')])).code).toBe(0);
  }));
});
