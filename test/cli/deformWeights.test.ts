import { access, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { FfdBinding, parseLattice, stringifyLattice } from '../../src/core/index.js';
import { parseObj } from '../../src/io/obj.js';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = ['o quad', 'v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 1 1 1', 'f 1 2 3', 'f 2 4 3', ''].join('\n');

async function setUp(dir: string): Promise<void> {
  await writeFile(join(dir, 'in.obj'), OBJ);
  expect((await runCli(['fit', join(dir, 'in.obj'), '--counts', '3,3,3', '--out', join(dir, 'rest.json')])).code).toBe(0);
  const lattice = parseLattice(await readFile(join(dir, 'rest.json'), 'utf8'));
  for (let q = 0; q < lattice.count; q++) { const p = lattice.getPoint(q); lattice.setPoint(q, [p[0] + 0.1 * p[1], p[1], p[2] + 0.2]); }
  await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
}

describe('ffd deform with weights', () => {
  it('--weights-file (OBJ sidecar, one number per v line), --strength, --invert-weights: as the core binding; weight-0 lines unchanged', () => withTempDir(async (dir) => {
    await setUp(dir);
    await writeFile(join(dir, 'w.txt'), '0\n1\n0.5\n# last\n0.25\n');
    const lattice = parseLattice(await readFile(join(dir, 'L.json'), 'utf8'));
    const rest = parseObj(new TextEncoder().encode(OBJ)).positions;
    for (const [extra, invert] of [[[], false], [['--strength', '0.5', '--invert-weights'], true]] as const) {
      const run = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.obj'), '--weights-file', join(dir, 'w.txt'), ...extra, '--out', join(dir, 'out.obj')]);
      expect(run.stderr).toBe('');
      expect(run.code).toBe(0);
      const text = await readFile(join(dir, 'out.obj'), 'utf8');
      const got = parseObj(new TextEncoder().encode(text)).positions;
      const want = new Float64Array(12);
      FfdBinding.bind(lattice, rest, undefined, { weights: [0, 1, 0.5, 0.25], strength: invert ? 0.5 : 1, invertWeights: invert }).evaluate(lattice, { positions: want });
      for (let i = 0; i < 12; i++) expect(Math.abs(got[i] - want[i])).toBeLessThan(1e-12);
      // weight 0 (plain) / inverted weight 1 − 1 = 0: the v line is written back as it was
      expect(text.split('\n')[invert ? 2 : 1]).toBe(OBJ.split('\n')[invert ? 2 : 1]);
    }
  }));

  it('refuses bad sidecars naming the file and the problem, and writes nothing', () => withTempDir(async (dir) => {
    await setUp(dir);
    const cases: Array<[string, RegExp]> = [
      ['0\n1\n0.5\n', /w\.txt: 3 weights for the mesh's 4 vertices/],
      ['0\n1\nnan\n1\n', /w\.txt: line 3: "nan" is not a number/],
      ['0\n1\n1.5\n1\n', /w\.txt: line 3: weight 1\.5 is outside \[0, 1\]/],
      ['0\n1\n1\n1\n1\n', /w\.txt: more weights than the mesh's 4 vertices \(line 5\)/],
    ];
    for (const [text, message] of cases) {
      await writeFile(join(dir, 'w.txt'), text);
      const run = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.obj'), '--weights-file', join(dir, 'w.txt'), '--out', join(dir, 'out.obj')]);
      expect(run.code).not.toBe(0);
      expect(run.stderr).toMatch(message);
      expect(run.stderr.trim().split('\n')).toHaveLength(1);
      await expect(access(join(dir, 'out.obj'))).rejects.toThrow();
    }
    const named = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.obj'), '--weights', 'weight', '--out', join(dir, 'out.obj')]);
    expect(named.stderr).toMatch(/in\.obj: --weights weight: a \.obj file has no per-vertex attributes; give the weights with --weights-file/);
    const strength = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.obj'), '--strength', 'much', '--out', join(dir, 'out.obj')]);
    expect(strength.stderr).toMatch(/--strength must be a number, got "much"/);
  }));

  it('--weights NAME reads a PLY vertex property; a weight-0 vertex keeps its text; a missing property names the file', () => withTempDir(async (dir) => {
    await setUp(dir);
    const ply = ['ply', 'format ascii 1.0', 'element vertex 4', 'property double x', 'property double y', 'property double z', 'property float w',
      'end_header', '0 0 0 0', '1 0 0 1', '0 1 0 0.5', '1 1 1 0.25', ''].join('\n');
    await writeFile(join(dir, 'in.ply'), ply);
    const lattice = parseLattice(await readFile(join(dir, 'L.json'), 'utf8'));
    const run = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.ply'), '--weights', 'w', '--out', join(dir, 'out.ply')]);
    expect(run.stderr).toBe('');
    const lines = (await readFile(join(dir, 'out.ply'), 'utf8')).split('\n');
    expect(lines[8]).toBe('0 0 0 0');
    const want = new Float64Array(12);
    FfdBinding.bind(lattice, [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1], undefined, { weights: [0, 1, 0.5, 0.25] }).evaluate(lattice, { positions: want });
    const got = lines.slice(8, 12).flatMap((l) => l.split(' ').slice(0, 3).map(Number));
    for (let i = 0; i < 12; i++) expect(Math.abs(got[i] - want[i])).toBeLessThan(1e-12);
    const missing = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.ply'), '--weights', 'weight', '--out', join(dir, 'bad.ply')]);
    expect(missing.stderr).toMatch(/in\.ply: PLY vertex element has no property "weight"/);
    await expect(access(join(dir, 'bad.ply'))).rejects.toThrow();
    await writeFile(join(dir, 'in.ply'), ply.replace('0 1 0 0.5', '0 1 0 1.5'));
    const range = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, 'in.ply'), '--weights', 'w', '--out', join(dir, 'bad.ply')]);
    expect(range.stderr).toMatch(/in\.ply: --weights w: vertex 3 has weight 1\.5, expected a number in \[0, 1\]/);
    await expect(access(join(dir, 'bad.ply'))).rejects.toThrow();
  }));

  it('--weights NAME on a PLY uchar property reads it normalised (255 is weight 1), as writePlyWeights stores it', () => withTempDir(async (dir) => {
    await setUp(dir);
    const ply = (type: string, values: string[]): string => ['ply', 'format ascii 1.0', 'element vertex 4', 'property double x', 'property double y', 'property double z',
      `property ${type} w`, 'end_header', `0 0 0 ${values[0]}`, `1 0 0 ${values[1]}`, `0 1 0 ${values[2]}`, `1 1 1 ${values[3]}`, ''].join('\n');
    await writeFile(join(dir, 'u8.ply'), ply('uchar', ['0', '255', '51', '255']));
    await writeFile(join(dir, 'f.ply'), ply('float', ['0', '1', '0.2', '1']));
    for (const name of ['u8', 'f']) {
      const run = await runCli(['deform', '--lattice', join(dir, 'L.json'), join(dir, `${name}.ply`), '--weights', 'w', '--out', join(dir, `${name}-out.ply`)]);
      expect(run.stderr).toBe('');
    }
    const body = (text: string): string[] => text.split('\n').slice(8, 12).map((line) => line.split(' ').slice(0, 3).join(' '));
    expect(body(await readFile(join(dir, 'u8-out.ply'), 'utf8'))).toEqual(body(await readFile(join(dir, 'f-out.ply'), 'utf8')));
  }));

  it('ffd fit --outside falloff --falloff D writes the falloff into the lattice; --falloff alone is refused', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'in.obj'), OBJ);
    const run = await runCli(['fit', join(dir, 'in.obj'), '--outside', 'falloff', '--falloff', '0.5', '--falloff-curve', 'linear', '--out', join(dir, 'L.json')]);
    expect(run.stderr).toBe('');
    expect(JSON.parse(await readFile(join(dir, 'L.json'), 'utf8')).falloff).toEqual({ distance: 0.5, curve: 'linear' });
    const alone = await runCli(['fit', join(dir, 'in.obj'), '--falloff', '0.5', '--out', join(dir, 'M.json')]);
    expect(alone.stderr).toMatch(/--outside falloff and --falloff D go together/);
  }));
});
