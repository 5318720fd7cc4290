// ffd deform --threads N writes the same bytes as --threads 1 (today's path), for meshes big
// enough to be split across workers, every basis, both outside modes, normals per vertex and indexed.
import { readFile, writeFile } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Lattice, stringifyLattice, type BasisKind, type OutsideMode } from '../../src/core/index.js';
import { runCli, withTempDir } from './cliHarness.js';

const N = 40000; // above two default chunks (16384 points each), so the workers really split it

/** Points on a sphere with their normals, deterministic. */
function sphere(n: number): { p: number[]; nrm: number[] } {
  const p: number[] = [], nrm: number[] = [];
  for (let i = 0; i < n; i++) {
    const z = 1 - (2 * i + 1) / n, r = Math.sqrt(1 - z * z), a = i * 2.399963229728653;
    nrm.push(r * Math.cos(a), r * Math.sin(a), z);
    const k = 0.6 + 0.4 * ((i * 7919) % 101) / 101;
    p.push(k * r * Math.cos(a), k * r * Math.sin(a), k * z);
  }
  return { p, nrm };
}

function plyAscii(): string {
  const { p, nrm } = sphere(N);
  const lines = ['ply', 'format ascii 1.0', `element vertex ${N}`, 'property float x', 'property float y', 'property float z',
    'property float nx', 'property float ny', 'property float nz', 'end_header'];
  for (let i = 0; i < N; i++) lines.push([...p.slice(3 * i, 3 * i + 3), ...nrm.slice(3 * i, 3 * i + 3)].map((v) => v.toPrecision(7)).join(' '));
  return lines.join('\n') + '\n';
}

function objIndexed(): string {
  const { p, nrm } = sphere(N);
  const lines: string[] = [];
  for (let i = 0; i < N; i++) lines.push(`v ${p[3 * i]} ${p[3 * i + 1]} ${p[3 * i + 2]}`);
  for (let i = 0; i < N; i++) lines.push(`vn ${nrm[3 * i]} ${nrm[3 * i + 1]} ${nrm[3 * i + 2]}`);
  for (let i = 0; i + 2 < N; i += 3) lines.push(`f ${i + 1}//${i + 1} ${i + 2}//${i + 2} ${i + 3}//${i + 3}`);
  return lines.join('\n') + '\n';
}

function lattice(basis: BasisKind, outside: OutsideMode): string {
  const counts = basis === 'bernstein' ? [4, 4, 4] : [6, 5, 7];
  const l = new Lattice({ frame: { origin: [-0.8, -0.8, -0.8], axes: [[1.6, 0, 0], [0.1, 1.6, 0], [0, 0.1, 1.5]] }, counts: counts as [number, number, number], basis, outside });
  for (let q = 0; q < l.count; q++) {
    const c = l.getPoint(q);
    l.setPoint(q, [c[0] + 0.1 * Math.sin(3 * q), c[1] + 0.08 * Math.cos(q), c[2] + 0.05 * Math.sin(5 * q)]);
  }
  return stringifyLattice(l);
}

async function deformBoth(dir: string, input: string, latticeFile: string, ext: string): Promise<[Buffer, Buffer]> {
  const outs: Buffer[] = [];
  for (const threads of ['1', '2']) {
    const out = join(dir, `out-${threads}.${ext}`);
    const run = await runCli(['deform', '-l', latticeFile, input, '-o', out, '--threads', threads]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    outs.push(await readFile(out));
  }
  return [outs[0], outs[1]];
}

describe('ffd deform --threads', () => {
  for (const basis of ['bernstein', 'bspline', 'linear', 'catmull-rom'] as BasisKind[]) {
    for (const outside of ['keep', 'extend'] as OutsideMode[]) {
      it(`${basis}, ${outside}: PLY with per-vertex normals, 2 threads = 1 thread byte for byte`, () => withTempDir(async (dir) => {
        const text = plyAscii();
        await writeFile(join(dir, 'in.ply'), text);
        await writeFile(join(dir, 'L.json'), lattice(basis, outside));
        const [one, two] = await deformBoth(dir, join(dir, 'in.ply'), join(dir, 'L.json'), 'ply');
        expect(two.equals(one)).toBe(true);
        expect(one.toString('latin1')).not.toBe(text); // it did deform
      }), 60_000);
    }
  }

  it('OBJ with indexed normals: 2 threads = 1 thread byte for byte', () => withTempDir(async (dir) => {
    const text = objIndexed();
    await writeFile(join(dir, 'in.obj'), text);
    await writeFile(join(dir, 'L.json'), lattice('bspline', 'keep'));
    const [one, two] = await deformBoth(dir, join(dir, 'in.obj'), join(dir, 'L.json'), 'obj');
    expect(two.equals(one)).toBe(true);
    expect(one.toString('latin1')).not.toBe(text);
  }), 60_000);

  for (const [name, vertex, frame] of [
    ['a deformed position past float64', '1.2e308 0.5 0.5', { origin: [0, 0, 0], axes: [[1e308, 0, 0], [0, 1, 0], [0, 0, 1]] }],
    ['a lattice coordinate past float64 (thin lattice, extend)', '1e10 0.5 0.5', { origin: [0, 0, 0], axes: [[1e-300, 0, 0], [0, 1, 0], [0, 0, 1]] }],
  ] as const) {
    it(`refuses ${name} with the one-thread message on 2 threads`, () => withTempDir(async (dir) => {
      const lines: string[] = [];
      for (let v = 0; v < N; v++) lines.push(v === 30001 ? `v ${vertex}` : `v ${(v % 7) / 7} 0.5 0.5`);
      await writeFile(join(dir, 'big.obj'), lines.join('\n') + '\n');
      const l = new Lattice({ frame: frame as never, counts: [2, 2, 2], basis: 'linear', outside: 'extend' });
      for (let q = 0; q < l.count; q++) { const [x, y, z] = l.getPoint(q); l.setPoint(q, [x + 0.7 * frame.axes[0][0], y, z]); }
      await writeFile(join(dir, 'L.json'), stringifyLattice(l));
      const runs = [];
      for (const threads of ['1', '2']) runs.push(await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'big.obj'), '-o', join(dir, 'out.obj'), '-t', threads]));
      expect(runs[0].code).toBe(1);
      expect(runs[0].stderr).toMatch(/vertex 30002: /);
      expect(runs[1]).toEqual(runs[0]);
    }), 60_000);
  }

  it('refuses --threads 0 and non-numbers as usage errors; --help names the option', async () => {
    for (const bad of ['0', '-1', '1.5', 'many']) {
      const run = await runCli(['deform', '-l', 'L.json', 'in.obj', '-o', 'out.obj', '--threads', bad]);
      expect(run.code).toBe(2);
      expect(run.stderr).toMatch(/--threads/);
    }
    const help = await runCli(['deform', '--help']);
    expect(help.stdout).toMatch(/-t, --threads <n>/);
  });

  it('bounds --threads to 4 per core, with one line saying so', () => withTempDir(async (dir) => {
    const max = 4 * availableParallelism();
    await writeFile(join(dir, 'in.obj'), 'v 0 0 0\nv 1 0 0\nv 0 1 0\n');
    await writeFile(join(dir, 'L.json'), lattice('linear', 'keep'));
    for (const bad of ['1000000000', String(max + 1)]) {
      const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.obj'), '-o', join(dir, 'out.obj'), '--threads', bad]);
      expect(run).toEqual({ code: 2, stdout: '', stderr: `ffd: --threads must be an integer from 1 to ${max} (4 per core), got "${bad}"\n` });
    }
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.obj'), '-o', join(dir, 'out.obj'), '--threads', String(max)]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    expect((await runCli(['deform', '--help'])).stdout.replace(/\s+/g, ' ')).toContain(`1 to ${max} (4 per core)`);
  }));
});
