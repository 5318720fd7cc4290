import { existsSync } from 'node:fs';
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Lattice, parseLattice, parsePrm, stringifyLattice, stringifyPrm, type Vec3 } from '../../src/core/index.js';
import { casePoints, PYGEM_CASES } from '../core/prm/prmCases.js';
import { renderPrm } from '../core/prm/prmStyles.js';
import { pygemDeform } from '../core/prm/pygemReference.js';
import { runCli, withTempDir } from './cliHarness.js';

const CASE = PYGEM_CASES.find((c) => c.name === 'rotated-xyz')!.params;
const points = (text: string): Vec3[] => text.trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number) as Vec3);

describe('ffd convert', () => {
  it('converts a PyGeM .prm to lattice JSON and back, unchanged', () => withTempDir(async (dir) => {
    for (const { name, params } of PYGEM_CASES) {
      const prm = join(dir, `${name}.prm`), json = join(dir, `${name}.json`), back = join(dir, `${name}.back.prm`);
      await writeFile(prm, renderPrm(params, 'pygem1-tabs'));
      expect(await runCli(['convert', '--lattice', prm, '--out', json])).toEqual({ code: 0, stdout: '', stderr: '' });
      const lattice = parsePrm(await readFile(prm, 'utf8'));
      expect(await readFile(json, 'utf8')).toBe(stringifyLattice(lattice));
      expect(await runCli(['convert', '-l', json, '-o', back])).toEqual({ code: 0, stdout: '', stderr: '' });
      // through JSON and back: the file the writer makes of the .prm's own lattice, numbers as typed
      expect(await readFile(back, 'utf8')).toBe(stringifyPrm(lattice));
      const again = parsePrm(await readFile(back, 'utf8'));
      for (const p of casePoints(params, 11).inside) {
        const expected = pygemDeform(params, p);
        expect(Math.max(...again.evaluate(p).map((x, c) => Math.abs(x - expected[c])))).toBeLessThan(1e-9);
      }
    }
  }));

  it('refuses a lattice a .prm cannot hold, naming what would be lost, and writes nothing', () => withTempDir(async (dir) => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 3, 3], basis: 'bspline', outside: 'extend' });
    await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
    const run = await runCli(['convert', '--lattice', join(dir, 'L.json'), '--out', join(dir, 'L.prm')]);
    expect(run).toEqual({ code: 1, stdout: '', stderr: `ffd: ${join(dir, 'L.prm')}: a PyGeM .prm cannot hold this lattice: it would lose its basis (bspline on x, bspline on y, bspline on z; PyGeM's FFD is Bernstein), its outside mode "extend" (PyGeM leaves points outside the box where they are)\n` });
    expect(existsSync(join(dir, 'L.prm'))).toBe(false);
  }));

  it('names the file, line and key of a bad .prm', () => withTempDir(async (dir) => {
    const prm = join(dir, 'box.prm');
    await writeFile(prm, renderPrm(CASE, 'pygem2').replace('box length y: 1.5', 'box length y: abc'));
    const line = renderPrm(CASE, 'pygem2').split('\n').findIndex((l) => l.startsWith('box length y')) + 1;
    const run = await runCli(['convert', '--lattice', prm, '--out', join(dir, 'L.json')]);
    expect(run).toEqual({ code: 1, stdout: '', stderr: `ffd: ${prm}: line ${line}: [Box info] "box length y": not a number ("abc")\n` });
    expect(existsSync(join(dir, 'L.json'))).toBe(false);
    expect((await runCli(['convert', '--lattice', join(dir, 'none.prm'), '--out', join(dir, 'L.json')])).stderr).toBe(`ffd: ${join(dir, 'none.prm')}: cannot read: no such file or directory\n`);
  }));

  it('takes only .json and .prm names for --out, and never writes over its input', () => withTempDir(async (dir) => {
    const prm = join(dir, 'box.prm');
    await writeFile(prm, renderPrm(CASE, 'pygem2'));
    expect(await runCli(['convert', '--lattice', prm, '--out', join(dir, 'box.obj')])).toEqual({ code: 2, stdout: '', stderr: `ffd: --out ${join(dir, 'box.obj')}: ffd convert writes a lattice file; the name must end in .json or .prm\n` });
    const same = await runCli(['convert', '--lattice', prm, '--out', join(dir, '.', 'box.prm')]);
    expect(same).toEqual({ code: 2, stdout: '', stderr: `ffd: --out ${join(dir, '.', 'box.prm')}: is the input lattice; ffd convert writes a new file\n` });
    expect(await readFile(prm, 'utf8')).toBe(renderPrm(CASE, 'pygem2'));
  }));

  it('is listed in ffd --help', async () => {
    const help = await runCli(['--help']);
    expect(help.stdout).toMatch(/convert \[options\]/);
    expect((await runCli(['convert', '--help'])).stdout).toContain('--lattice <file>');
  });
});

describe('.prm wherever the CLI reads or writes a lattice', () => {
  it('ffd deform --lattice F.prm deforms as PyGeM does, and as the same lattice in JSON', () => withTempDir(async (dir) => {
    const { inside, outside } = casePoints(CASE, 5);
    await writeFile(join(dir, 'p.xyz'), [...inside, ...outside].map((p) => p.join(' ')).join('\n') + '\n');
    await writeFile(join(dir, 'box.prm'), renderPrm(CASE, 'hand-equals'));
    expect(await runCli(['deform', '--lattice', join(dir, 'box.prm'), join(dir, 'p.xyz'), '--out', join(dir, 'q.xyz'), '--threads', '1'])).toEqual({ code: 0, stdout: '', stderr: '' });
    const moved = points(await readFile(join(dir, 'q.xyz'), 'utf8'));
    [...inside, ...outside].forEach((p, i) => {
      const expected = pygemDeform(CASE, p);
      expect(Math.max(...moved[i].map((x, c) => Math.abs(x - expected[c])))).toBeLessThan(1e-9);
    });
    expect((await runCli(['convert', '-l', join(dir, 'box.prm'), '-o', join(dir, 'box.json')])).code).toBe(0);
    expect((await runCli(['deform', '-l', join(dir, 'box.json'), join(dir, 'p.xyz'), '-o', join(dir, 'r.xyz'), '-t', '1'])).code).toBe(0);
    expect(await readFile(join(dir, 'r.xyz'), 'utf8')).toBe(await readFile(join(dir, 'q.xyz'), 'utf8'));
  }));

  it('ffd fit, resample and match write .prm for a name ending in .prm', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), '0 0 0\n2 0 0\n0 1 0\n0 0 3\n1 1 1\n');
    expect(await runCli(['fit', join(dir, 'c.xyz'), '--counts', '3', '--oriented', '-o', join(dir, 'fit.prm')])).toEqual({ code: 0, stdout: '', stderr: '' });
    expect(await runCli(['fit', join(dir, 'c.xyz'), '--counts', '3', '--oriented', '-o', join(dir, 'fit.json')])).toEqual({ code: 0, stdout: '', stderr: '' });
    const fitted = parsePrm(await readFile(join(dir, 'fit.prm'), 'utf8'));
    const json = parseLattice(await readFile(join(dir, 'fit.json'), 'utf8'));
    expect(fitted.counts).toEqual([3, 3, 3]);
    fitted.points.forEach((x, i) => expect(Math.abs(x - json.points[i])).toBeLessThan(1e-14));

    await writeFile(join(dir, 'pairs.txt'), '1 0.5 1.5   1.2 0.6 1.4\n0.2 0.2 0.2\n');
    expect((await runCli(['match', '-l', join(dir, 'fit.prm'), '-p', join(dir, 'pairs.txt'), '-o', join(dir, 'matched.prm')])).code).toBe(0);
    const matched = parsePrm(await readFile(join(dir, 'matched.prm'), 'utf8'));
    expect(Math.hypot(...matched.evaluate([1, 0.5, 1.5]).map((x, c) => x - [1.2, 0.6, 1.4][c]))).toBeLessThan(1e-9);

    expect(await runCli(['resample', '-l', join(dir, 'matched.prm'), '-c', '5', '-o', join(dir, 'fine.prm')])).toEqual({ code: 0, stdout: '', stderr: '' });
    const fine = parsePrm(await readFile(join(dir, 'fine.prm'), 'utf8'));
    expect(fine.counts).toEqual([5, 5, 5]);
    for (const p of [[1, 0.5, 1.5], [0.3, 0.4, 0.5]] as Vec3[]) {
      const a = matched.evaluate(p), b = fine.evaluate(p);
      for (let c = 0; c < 3; c++) expect(Math.abs(a[c] - b[c])).toBeLessThan(1e-9);
    }
  }));

  it('ffd fit --basis bspline --out L.prm is refused, nothing written', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), '0 0 0\n2 0 0\n0 1 0\n0 0 3\n');
    const run = await runCli(['fit', join(dir, 'c.xyz'), '--basis', 'bspline', '-o', join(dir, 'L.prm')]);
    expect(run.code).toBe(1);
    expect(run.stderr).toBe(`ffd: ${join(dir, 'L.prm')}: a PyGeM .prm cannot hold this lattice: it would lose its basis (bspline on x, bspline on y, bspline on z; PyGeM's FFD is Bernstein)\n`);
    expect(existsSync(join(dir, 'L.prm'))).toBe(false);
  }));
});
