// ffd bake --frames writes the whole sequence or nothing: a frame that cannot be written leaves no
// earlier frame behind and every existing frame file as it was.
import { chmod, readdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice, stringifyAnimation } from '../../src/core/index.js';
import { parseObj } from '../../src/io/index.js';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 0.25 0.25 1', 'f 1 3 2', 'f 2 3 4', ''].join('\n');

function animation(): string {
  const lattice = fitLattice(parseObj(OBJ).positions, { counts: [2, 2, 2], padding: 0.05 });
  const bent = lattice.clone();
  bent.setPoint(bent.count - 1, [2, 2, 2]);
  return stringifyAnimation(createAnimation({ lattice, interpolation: 'linear', fps: 24, keys: [
    { time: 0, points: lattice.points }, { time: 1, points: bent.points },
  ] }));
}

describe('ffd bake --frames: all or nothing', () => {
  it('a frame that cannot be written (read-only) leaves no new frame and the old frame files unchanged', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    await writeFile(join(dir, 'A.json'), animation());
    await writeFile(join(dir, 'f1.obj'), 'old frame 1');
    await writeFile(join(dir, 'f3.obj'), 'old frame 3');
    await chmod(join(dir, 'f3.obj'), 0o444);
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'tet.obj'), '--frames', '5', '-o', join(dir, 'f%d.obj')]);
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(/f3\.obj: cannot write: the file is read-only/);
    expect((await readdir(dir)).sort()).toEqual(['A.json', 'f1.obj', 'f3.obj', 'tet.obj']);
    expect(await readFile(join(dir, 'f1.obj'), 'utf8')).toBe('old frame 1');
    // the same run with f3 writable lands all five frames, f1 replaced
    await chmod(join(dir, 'f3.obj'), 0o644);
    expect((await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'tet.obj'), '--frames', '5', '-o', join(dir, 'f%d.obj')])).code).toBe(0);
    expect((await readdir(dir)).filter((f) => /^f\d/.test(f)).sort()).toEqual(['f0.obj', 'f1.obj', 'f2.obj', 'f3.obj', 'f4.obj']);
    expect(await readFile(join(dir, 'f1.obj'), 'utf8')).not.toBe('old frame 1');
  }));
});
