import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseLattice, stringifyLattice, type Vec3 } from '../../src/core/index.js';
import { rng } from '../core/helpers.js';
import { runCli, withTempDir } from './cliHarness.js';

/** n points in a tilted cylinder (radius 0.6, height 2), as an .xyz text. */
function cylinderCloud(n: number): string {
  const random = rng(121), lines: string[] = [];
  for (let p = 0; p < n; p++) {
    const r = 0.6 * Math.sqrt(random()), a = 2 * Math.PI * random(), h = 2 * random();
    const x = r * Math.cos(a), y = r * Math.sin(a);
    lines.push(`${x + 0.3 * h} ${y} ${h}`);
  }
  return `${lines.join('\n')}\n`;
}

function points(text: string): Vec3[] {
  return text.trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number) as Vec3);
}

describe('ffd fit --shape and ffd deform with a shaped lattice', () => {
  for (const shape of ['cylinder', 'sphere'] as const) {
    it(`fit --shape ${shape} writes a rest ${shape} around the points; deform --lattice moves them as the library does (1 and 2 threads)`, () => withTempDir(async (dir) => {
      const cloud = cylinderCloud(40000);
      await writeFile(join(dir, 'c.xyz'), cloud);
      const fit = await runCli(['fit', join(dir, 'c.xyz'), '--shape', shape, '-o', join(dir, 'L.json')]);
      expect(fit).toEqual({ code: 0, stdout: '', stderr: '' });
      const lattice = parseLattice(await readFile(join(dir, 'L.json'), 'utf8'));
      expect(lattice.shape.kind).toBe(shape);
      expect(lattice.counts).toEqual([4, 8, 4]);
      expect(lattice.isRest()).toBe(true);
      const random = rng(122);
      for (let q = 0; q < lattice.count; q += 3) {
        const p = lattice.getPoint(q);
        lattice.setPoint(q, [p[0] + 0.2 * (random() - 0.5), p[1] + 0.2 * (random() - 0.5), p[2] + 0.2 * (random() - 0.5)]);
      }
      await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
      const rest = points(cloud);
      for (const threads of ['1', '2']) {
        const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'c.xyz'), '--threads', threads, '-o', join(dir, `out${threads}.xyz`)]);
        expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
        const out = points(await readFile(join(dir, `out${threads}.xyz`), 'utf8'));
        let moved = 0;
        for (let p = 0; p < rest.length; p += 97) {
          const want = lattice.evaluate(rest[p]);
          for (let c = 0; c < 3; c++) expect(Math.abs(out[p][c] - want[c])).toBeLessThan(1e-12);
          moved = Math.max(moved, Math.hypot(out[p][0] - rest[p][0], out[p][1] - rest[p][1], out[p][2] - rest[p][2]));
        }
        expect(moved).toBeGreaterThan(0.01);
      }
    }));
  }

  it('fit refuses --oriented with a cylinder or sphere, and an unknown shape', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), cylinderCloud(50));
    const both = await runCli(['fit', join(dir, 'c.xyz'), '--shape', 'cylinder', '--oriented', '-o', join(dir, 'L.json')]);
    expect(both.code).not.toBe(0);
    expect(both.stderr).toMatch(/--oriented is for a box/);
    const bad = await runCli(['fit', join(dir, 'c.xyz'), '--shape', 'cone', '-o', join(dir, 'L.json')]);
    expect(bad.code).not.toBe(0);
    expect(bad.stderr).toMatch(/cone/);
  }));

  it('resample keeps the shape; convert to .prm refuses it, naming the shape', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'c.xyz'), cylinderCloud(200));
    expect((await runCli(['fit', join(dir, 'c.xyz'), '--shape', 'cylinder', '-o', join(dir, 'L.json')])).code).toBe(0);
    expect((await runCli(['resample', '-l', join(dir, 'L.json'), '--counts', '5,16,5', '-o', join(dir, 'R.json')])).code).toBe(0);
    const r = parseLattice(await readFile(join(dir, 'R.json'), 'utf8'));
    expect(r.shape.kind).toBe('cylinder');
    expect(r.counts).toEqual([5, 16, 5]);
    const prm = await runCli(['convert', '-l', join(dir, 'L.json'), '-o', join(dir, 'L.prm')]);
    expect(prm.code).not.toBe(0);
    expect(prm.stderr).toMatch(/would lose its cylinder shape/);
  }));
});
