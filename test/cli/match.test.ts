import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { FfdBinding, parseLattice, signedVolume, type Vec3 } from '../../src/core/index.js';
import { icosphere } from '../core/solve/meshes.js';
import { runCli, withTempDir } from './cliHarness.js';

const CLOUD = '0 0 0\n2 0 0\n0 1 0\n0 0 3\n1 1 1\n2 1 3\n';

async function fitted(dir: string, counts = '4'): Promise<string> {
  await writeFile(join(dir, 'c.xyz'), CLOUD);
  expect((await runCli(['fit', join(dir, 'c.xyz'), '--counts', counts, '-o', join(dir, 'L.json')])).code).toBe(0);
  return join(dir, 'L.json');
}

const distance = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('ffd match', () => {
  it('writes the lattice that moves each source point to its target and keeps the pins, and prints the residual', () => withTempDir(async (dir) => {
    const L = await fitted(dir);
    await writeFile(join(dir, 'pairs.txt'), [
      '# landmarks: source then target',
      '1 0.5 1.5   1.2 0.6 1.4',
      '0.5 0.5 0.5 0.4 0.5 0.7 2   # weighted',
      '',
      '1.5 0.8 2.5        # a pin',
      '0.2 0.9 0.1 1',
    ].join('\n'));
    const run = await runCli(['match', '--lattice', L, '--pairs', join(dir, 'pairs.txt'), '--out', join(dir, 'L2.json')]);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    expect(run.stdout).toMatch(/^matched 4 points \(2 pinned\) moving 64 of 64 control points: residual max (\S+), rms \S+\n$/);
    expect(Number(/residual max (\S+),/.exec(run.stdout)![1])).toBeLessThan(1e-9);
    const out = parseLattice(await readFile(join(dir, 'L2.json'), 'utf8'));
    expect(distance(out.evaluate([1, 0.5, 1.5]), [1.2, 0.6, 1.4])).toBeLessThan(1e-9);
    expect(distance(out.evaluate([0.5, 0.5, 0.5]), [0.4, 0.5, 0.7])).toBeLessThan(1e-9);
    expect(distance(out.evaluate([1.5, 0.8, 2.5]), [1.5, 0.8, 2.5])).toBeLessThan(1e-9);
    expect(distance(out.evaluate([0.2, 0.9, 0.1]), [0.2, 0.9, 0.1])).toBeLessThan(1e-9);
    expect(out.isRest(1e-6)).toBe(false);
  }));

  it('with more pairs than control points writes the least-squares fit and says so', () => withTempDir(async (dir) => {
    const L = await fitted(dir, '2');
    const lines: string[] = [];
    for (let i = 0; i < 12; i++) {
      const p = [0.1 + (i % 3) * 0.8, 0.1 + (i % 2) * 0.7, 0.2 + (i % 4) * 0.8];
      lines.push(`${p.join(' ')} ${p.map((v, d) => v + 0.1 * Math.sin(3 * i + d)).join(' ')}`);
    }
    await writeFile(join(dir, 'pairs.txt'), lines.join('\n') + '\n');
    const run = await runCli(['match', '-l', L, '-p', join(dir, 'pairs.txt'), '-o', join(dir, 'L2.json')]);
    expect(run.code).toBe(0);
    expect(run.stdout).toMatch(/rank 8: some constraints are dependent or too many, least-squares fit/);
    expect(Number(/residual max (\S+),/.exec(run.stdout)![1])).toBeGreaterThan(1e-3);
  }));

  it('--preserve-volume keeps the enclosed volume of a closed mesh while matching', () => withTempDir(async (dir) => {
    const sphere = icosphere(2);
    const obj = [...Array(sphere.positions.length / 3).keys()].map((v) => `v ${sphere.positions.subarray(3 * v, 3 * v + 3).join(' ')}`)
      .concat([...Array(sphere.index.length / 3).keys()].map((t) => `f ${[0, 1, 2].map((c) => sphere.index[3 * t + c] + 1).join(' ')}`)).join('\n');
    await writeFile(join(dir, 'ball.obj'), obj + '\n');
    expect((await runCli(['fit', join(dir, 'ball.obj'), '-o', join(dir, 'L.json')])).code).toBe(0);
    await writeFile(join(dir, 'pairs.txt'), '0 1 0 0 0.6 0\n0 -1 0\n');
    const run = await runCli(['match', '-l', join(dir, 'L.json'), '-p', join(dir, 'pairs.txt'), '--preserve-volume', join(dir, 'ball.obj'), '-o', join(dir, 'L2.json')]);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    expect(run.stdout).toMatch(/\nvolume \S+ \(kept from \S+: relative change \S+\)\n$/);
    const out = parseLattice(await readFile(join(dir, 'L2.json'), 'utf8'));
    const moved = new Float64Array(sphere.positions.length);
    FfdBinding.bind(out, sphere.positions).evaluate(out, { positions: moved });
    const before = signedVolume(sphere.positions, sphere.index);
    expect(Math.abs(signedVolume(moved, sphere.index) - before) / before).toBeLessThan(1e-9);
    expect(distance(out.evaluate([0, 1, 0]), [0, 0.6, 0])).toBeLessThan(1e-9);
    expect(distance(out.evaluate([0, -1, 0]), [0, -1, 0])).toBeLessThan(1e-9);
  }));

  it.each(['cylinder', 'sphere'])('matches on a %s lattice (fit --shape), pins and --preserve-volume held', (shape) => withTempDir(async (dir) => {
    const sphere = icosphere(2);
    const obj = [...Array(sphere.positions.length / 3).keys()].map((v) => `v ${sphere.positions.subarray(3 * v, 3 * v + 3).join(' ')}`)
      .concat([...Array(sphere.index.length / 3).keys()].map((t) => `f ${[0, 1, 2].map((c) => sphere.index[3 * t + c] + 1).join(' ')}`)).join('\n');
    await writeFile(join(dir, 'ball.obj'), obj + '\n');
    expect((await runCli(['fit', join(dir, 'ball.obj'), '--shape', shape, '--counts', '4,8,4', '-o', join(dir, 'L.json')])).code).toBe(0);
    await writeFile(join(dir, 'pairs.txt'), '0.3 0.8 0.2 0.4 0.5 0.3\n0 -0.9 0\n');
    const run = await runCli(['match', '-l', join(dir, 'L.json'), '-p', join(dir, 'pairs.txt'), '--preserve-volume', join(dir, 'ball.obj'), '-o', join(dir, 'L2.json')]);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    const out = parseLattice(await readFile(join(dir, 'L2.json'), 'utf8'));
    expect(out.shape.kind).toBe(shape);
    expect(distance(out.evaluate([0.3, 0.8, 0.2]), [0.4, 0.5, 0.3])).toBeLessThan(1e-9);
    expect(distance(out.evaluate([0, -0.9, 0]), [0, -0.9, 0])).toBeLessThan(1e-9);
    const moved = new Float64Array(sphere.positions.length);
    FfdBinding.bind(out, sphere.positions).evaluate(out, { positions: moved });
    const before = signedVolume(sphere.positions, sphere.index);
    expect(Math.abs(signedVolume(moved, sphere.index) - before) / before).toBeLessThan(1e-9);
  }));

  it.each([
    ['1 2 3 4 5\n', /^ffd: pairs\.txt: line 1: expected "x y z x' y' z' \[weight\]" or "x y z \[weight\]" \(a pin\), got 5 numbers$/],
    ['# only a comment\n', /^ffd: pairs\.txt: no point pairs/],
    ['1 1 1 2 2 x\n', /^ffd: pairs\.txt: line 1: "x" is not a finite number$/],
    ['1 1 1 2 2 2 -1\n', /^ffd: pairs\.txt: line 1: the weight must be positive, got -1$/],
    ['1 1 1\n\n50 0 0 1 1 1\n', /^ffd: pairs\.txt: line 3: point \(50, 0, 0\) is outside the lattice, which has outside "keep"/],
    // finite, but no float64 control points reach it
    ['1 1 1\n0.5 0.5 0.5 0.5 0.6 0.5\n# far\n1 0.5 2 1e308 0.5 2\n', /^ffd: pairs\.txt: line 4: the target \(1e\+308, 0\.5, 2\) is too far from where the lattice puts the point: the control points that would move it there are beyond float64's range$/],
    ['1 1 1 -1.7e308 1 1\n', /^ffd: pairs\.txt: line 1: the target \(-1\.7e\+308, 1, 1\) is too far from where the lattice puts the point: the control points that would move it there are beyond float64's range$/],
  ])('bad pairs file %j exits 1 with one line naming the file and line', (text, pattern) => withTempDir(async (dir) => {
    const L = await fitted(dir);
    await writeFile(join(dir, 'pairs.txt'), text);
    const run = await runCli(['match', '-l', L, '-p', join(dir, 'pairs.txt'), '-o', join(dir, 'L2.json')]);
    expect(run.code).toBe(1);
    expect(run.stdout).toBe('');
    expect(run.stderr.replaceAll(dir + '/', '').trimEnd()).toMatch(pattern);
    expect(run.stderr.trimEnd().split('\n')).toHaveLength(1);
    await expect(readFile(join(dir, 'L2.json'))).rejects.toThrow();
  }));

  it('usage errors exit 2; an open mesh for --preserve-volume exits 1', () => withTempDir(async (dir) => {
    const L = await fitted(dir);
    await writeFile(join(dir, 'pairs.txt'), '1 1 1 1 1 1.1\n');
    const pairs = join(dir, 'pairs.txt'), out = join(dir, 'L2.json');
    const missing = await runCli(['match', '-l', L, '-o', out]);
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/^ffd match: required option '-p, --pairs <file>' not specified/);
    const damping = await runCli(['match', '-l', L, '-p', pairs, '--damping', '-1', '-o', out]);
    expect(damping.code).toBe(2);
    expect(damping.stderr).toMatch(/--damping/);
    const xyz = await runCli(['match', '-l', L, '-p', pairs, '--preserve-volume', join(dir, 'c.xyz'), '-o', out]);
    expect(xyz.code).toBe(2);
    expect(xyz.stderr.replaceAll(dir + '/', '')).toMatch(/^ffd: --preserve-volume c\.xyz: needs a mesh with triangles in \.obj or \.stl\n$/);
    await writeFile(join(dir, 'open.obj'), 'v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 3\nf 1 2 3\nf 1 3 4\n');
    const open = await runCli(['match', '-l', L, '-p', pairs, '--preserve-volume', join(dir, 'open.obj'), '-o', out]);
    expect(open.code).toBe(1);
    expect(open.stderr.replaceAll(dir + '/', '')).toMatch(/^ffd: open\.obj: preserve volume: the mesh is open \(\d+ edges not shared by exactly two triangles\)/);
  }));
});

describe('ffd match, the built binary', () => {
  const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
  const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));
  it.skipIf(!built)(built ? 'runs as a real process' : 'runs as a real process (SKIPPED: dist/ is absent; run npm run build:lib)', () => withTempDir(async (dir) => {
    const L = await fitted(dir);
    await writeFile(join(dir, 'pairs.txt'), '1 0.5 1.5 1.2 0.6 1.4\n');
    const { stdout, stderr } = await promisify(execFile)(process.execPath, [bin, 'match', '-l', L, '-p', join(dir, 'pairs.txt'), '-o', join(dir, 'L2.json')]);
    expect(stderr).toBe('');
    expect(stdout).toMatch(/^matched 1 point \(0 pinned\)/);
    expect(distance(parseLattice(await readFile(join(dir, 'L2.json'), 'utf8')).evaluate([1, 0.5, 1.5]), [1.2, 0.6, 1.4])).toBeLessThan(1e-9);
  }));
});
