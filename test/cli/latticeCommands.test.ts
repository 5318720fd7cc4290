import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseLattice, stringifyLattice, worldToLocal, type Vec3 } from '../../src/core/index.js';
import { runCli, withTempDir } from './cliHarness.js';

const CLOUD = '0 0 0\n2 0 0\n0 1 0\n0 0 3\n1 1 1\n';

describe('ffd fit', () => {
  it('writes a valid rest lattice around the points with the requested options', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), CLOUD);
    const run = await runCli(['fit', join(dir, 'c.xyz'), '--counts', '5,3,4', '--basis', 'bspline,linear,catmull-rom',
      '--outside', 'extend', '--padding', '0.1', '--out', join(dir, 'L.json')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    const lattice = parseLattice(await readFile(join(dir, 'L.json'), 'utf8'));
    expect(lattice.counts).toEqual([5, 3, 4]);
    expect(lattice.basis).toEqual(['bspline', 'linear', 'catmull-rom']);
    expect(lattice.outside).toBe('extend');
    expect(lattice.isRest()).toBe(true);
    const points = CLOUD.trim().split('\n').map((l) => l.split(' ').map(Number) as Vec3);
    for (const p of points) {
      for (const s of worldToLocal(lattice.frame, p)) {
        expect(s).toBeGreaterThan(0);
        expect(s).toBeLessThan(1);
      }
    }
  }));

  it('defaults to 4x4x4 Bernstein and accepts one count for all axes and --oriented', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), CLOUD);
    expect((await runCli(['fit', join(dir, 'c.xyz'), '-o', join(dir, 'a.json')])).code).toBe(0);
    const a = parseLattice(await readFile(join(dir, 'a.json'), 'utf8'));
    expect(a.counts).toEqual([4, 4, 4]);
    expect(a.basis).toEqual(['bernstein', 'bernstein', 'bernstein']);
    expect((await runCli(['fit', join(dir, 'c.xyz'), '--counts', '6', '--oriented', '-o', join(dir, 'b.json')])).code).toBe(0);
    expect(parseLattice(await readFile(join(dir, 'b.json'), 'utf8')).counts).toEqual([6, 6, 6]);
  }));
});

describe('ffd resample', () => {
  it('changes the resolution keeping the deformation', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), CLOUD);
    expect((await runCli(['fit', join(dir, 'c.xyz'), '--counts', '3', '-o', join(dir, 'L.json')])).code).toBe(0);
    const lattice = parseLattice(await readFile(join(dir, 'L.json'), 'utf8'));
    const p = lattice.getPoint(13);
    lattice.setPoint(13, [p[0] + 0.4, p[1], p[2] - 0.3]);
    await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
    const run = await runCli(['resample', '--lattice', join(dir, 'L.json'), '--counts', '6,5,4', '--out', join(dir, 'L2.json')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    const finer = parseLattice(await readFile(join(dir, 'L2.json'), 'utf8'));
    expect(finer.counts).toEqual([6, 5, 4]);
    for (const q of [[0.5, 0.5, 0.5], [1, 0.2, 2], [0.1, 0.9, 0.3]] as Vec3[]) {
      const a = lattice.evaluate(q), b = finer.evaluate(q);
      for (let c = 0; c < 3; c++) expect(b[c]).toBeCloseTo(a[c], 9);
    }
    expect(a3(lattice.evaluate([0.5, 0.5, 0.5]))).not.toEqual([0.5, 0.5, 0.5]);
  }));
});

const a3 = (v: Vec3) => v.map((x) => Math.round(x * 1e9) / 1e9);
