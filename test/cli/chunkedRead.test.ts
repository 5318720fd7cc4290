// The chunked whole-file reader: same bytes as readFile, devices streamed, files beyond what a
// byte array holds refused by size (a sparse file, so nothing big is written to disk).
import { constants } from 'node:buffer';
import { readFile, truncate, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readWholeFile } from '../../src/cli/chunkedRead.js';
import { runCli, withTempDir } from './cliHarness.js';

describe('readWholeFile', () => {
  it('reads a file exactly and a character device through readFile', () => withTempDir(async (dir) => {
    const bytes = Uint8Array.from({ length: 100003 }, (_, i) => (i * 31) & 255);
    await writeFile(join(dir, 'a.bin'), bytes);
    expect(new Uint8Array(await readWholeFile(join(dir, 'a.bin')))).toEqual(new Uint8Array(await readFile(join(dir, 'a.bin'))));
    expect((await readWholeFile('/dev/null')).length).toBe(0);
  }));

  it('a file larger than a byte array can hold is refused with its size, naming the file', () => withTempDir(async (dir) => {
    const path = join(dir, 'huge.obj');
    await writeFile(path, '');
    await truncate(path, constants.MAX_LENGTH + 1);
    await expect(readWholeFile(path)).rejects.toThrow(`is ${constants.MAX_LENGTH + 1} bytes`);
    const run = await runCli(['fit', path, '-o', join(dir, 'f.json')]);
    expect(run.code).toBe(1);
    expect(run.stderr).toBe(`ffd: ${path}: cannot read: is ${constants.MAX_LENGTH + 1} bytes; the largest file ffd can hold in memory is ${constants.MAX_LENGTH} bytes\n`);
  }));
});
