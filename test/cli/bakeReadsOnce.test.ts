// ffd bake --frames reads its input once: re-reading it per frame read back a frame that had been
// written over it (input frame_0000.obj, pattern frame_%04d.obj), and deformed that again.
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { createAnimation, fitLattice, stringifyAnimation } from '../../src/core/index.js';
import { parseObj } from '../../src/io/index.js';
import { runCli, withTempDir } from './cliHarness.js';

const reads = vi.hoisted(() => [] as string[]);
vi.mock('../../src/cli/chunkedRead.js', async (original) => {
  const module = await original<typeof import('../../src/cli/chunkedRead.js')>();
  return { ...module, readWholeFile: (path: string) => { reads.push(path); return module.readWholeFile(path); } };
});

const OBJ = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 0 0 1', 'f 1 2 3', 'f 1 3 4', ''].join('\n');

describe('ffd bake --frames', () => {
  it('reads the input file once for all frames', () => withTempDir(async (dir) => {
    const lattice = fitLattice(parseObj(OBJ).positions, { counts: [2, 2, 2], padding: 0.1 });
    const moved = lattice.clone();
    moved.points[0] += 0.2;
    await writeFile(join(dir, 'A.json'), stringifyAnimation(createAnimation({ lattice, keys: [{ time: 0, points: lattice.points }, { time: 1, points: moved.points }] })));
    await writeFile(join(dir, 'in.obj'), OBJ);
    reads.length = 0;
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'in.obj'), '--frames', '4', '-o', join(dir, 'f%d.obj')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    expect(reads.filter((path) => path === join(dir, 'in.obj'))).toHaveLength(1);
    expect(await readFile(join(dir, 'f0.obj'), 'latin1')).toBe(OBJ);
  }));
});
