// Messages that quote a hostile value (a glTF image URI, an output name) stay one short line and
// come out at once: the real binary, killed after a few seconds if the formatter hangs.
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { MESSAGE_LIMIT } from '../../src/cli/messageLine.js';
import { gltfJson, LATTICE, triangleBin, writeGltf } from './gltfFixture.js';
import { withTempDir } from './cliHarness.js';

const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));

function ffd(args: string[], cwd: string): Promise<{ code: number | null; signal: string | null; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [bin, ...args], { cwd, timeout: 8000, maxBuffer: 1 << 24 }, (error, _stdout, stderr) => {
      resolve({ code: error ? (error as { code?: number }).code ?? null : 0, signal: (error as { signal?: string } | null)?.signal ?? null, stderr });
    });
  });
}

function expectOneShortLine(run: { code: number | null; signal: string | null; stderr: string }, code: number): void {
  expect(run.signal).toBeNull(); // not killed by the timeout
  expect(run.code).toBe(code);
  expect(run.stderr.endsWith('\n')).toBe(true);
  expect(run.stderr.slice(0, -1)).not.toMatch(/\n/);
  expect(run.stderr.length).toBeLessThanOrEqual(MESSAGE_LIMIT + 1);
}

describe.skipIf(!built)('hostile values quoted in messages (bin/ffd.js; needs npm run build:lib)', () => {
  it('a .gltf whose image URI is 150,000 spaces: one line, at once', () => withTempDir(async (dir) => {
    await writeGltf(dir, 'h.gltf', gltfJson('m.bin', ' '.repeat(150_000)), { 'm.bin': triangleBin() });
    const run = await ffd(['fit', 'h.gltf', '-o', 'h.json'], dir);
    expectOneShortLine(run, 1);
    expect(run.stderr).toMatch(/^ffd: h\.gltf: images\[0\]\.uri "/);
    expect(await readdir(dir)).not.toContain('h.json');
  }), 20_000);

  it('an output name of 100,000 spaces (about the most one argument may hold): one line, at once', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'in.obj'), 'v 0 0 0\nv 1 0 0\nv 0 1 0\n');
    await writeFile(join(dir, 'L.json'), LATTICE);
    const run = await ffd(['deform', '-l', 'L.json', 'in.obj', '-o', `${' '.repeat(100_000)}.obj`, '-t', '1'], dir);
    expectOneShortLine(run, 1);
    expect(run.stderr).toMatch(/cannot write: the file name is too long\n$/);
  }), 20_000);
});
