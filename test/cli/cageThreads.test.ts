// ffd deform --cage --threads N writes the same bytes as --threads 1, for meshes big enough to be
// split across workers: mean value and Green coordinates, OBJ and binary PLY, points inside and
// outside the cage (Green leaves those where they are).
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { stringifyCage } from '../../src/core/index.js';
import { writeObjCage } from '../../src/io/objCage.js';
import { MIN_CAGE_PARALLEL_VERTICES } from '../../src/cli/deformCommand.js';
import { MIN_CAGE_CHUNK } from '../../src/node/ParallelCageEvaluator.js';
import { icosphere, posedBy } from '../core/cage/cages.js';
import { runCli, withTempDir } from './cliHarness.js';

const N = 3 * MIN_CAGE_CHUNK + 123; // three default chunks, so two workers really split it

/** N deterministic points in a ball of radius 1.1 (the cage's radius is 1: a few lie outside). */
function points(): number[] {
  const p: number[] = [];
  for (let i = 0; i < N; i++) {
    const z = 1 - (2 * i + 1) / N, r = Math.sqrt(1 - z * z), a = i * 2.399963229728653, k = 0.2 + 0.9 * ((i * 7919) % 101) / 101;
    p.push(k * r * Math.cos(a), k * r * Math.sin(a), k * z);
  }
  return p;
}

function obj(p: number[]): string {
  const lines: string[] = [];
  for (let i = 0; i < p.length; i += 3) lines.push(`v ${p[i]} ${p[i + 1]} ${p[i + 2]}`);
  for (let i = 1; i + 2 <= N; i += 3) lines.push(`f ${i} ${i + 1} ${i + 2}`);
  return lines.join('\n') + '\n';
}

function plyBinary(p: number[]): Buffer {
  const header = `ply\nformat binary_little_endian 1.0\nelement vertex ${N}\nproperty float x\nproperty float y\nproperty float z\nend_header\n`;
  return Buffer.concat([Buffer.from(header), Buffer.from(Float32Array.from(p).buffer)]);
}

describe('ffd deform --cage --threads', () => {
  it('writes the --threads 1 bytes with 2 and 3 threads (mvc and green, OBJ and binary PLY)', () => withTempDir(async (dir) => {
    const cage = icosphere(1);
    const posed = posedBy(cage, ([x, y, z]) => [x + 0.2 * Math.sin(3 * y), y * (1 + 0.3 * z), z + 0.15 * Math.cos(2 * x)]);
    await writeFile(join(dir, 'rest.obj'), writeObjCage(cage));
    await writeFile(join(dir, 'posed.obj'), writeObjCage(cage, posed));
    await writeFile(join(dir, 'cage.json'), stringifyCage({ cage, posed, coordinates: 'green' }));
    const p = points();
    await writeFile(join(dir, 'in.obj'), obj(p));
    await writeFile(join(dir, 'in.ply'), plyBinary(p));
    const cages = [['--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'posed.obj'), '--coordinates', 'mvc'], ['--cage', join(dir, 'cage.json')]];
    for (const [c, cageArgs] of cages.entries()) {
      for (const ext of ['obj', 'ply']) {
        const outputs: Buffer[] = [];
        for (const threads of ['1', '2', '3']) {
          const out = join(dir, `out-${c}-${threads}.${ext}`);
          const run = await runCli(['deform', ...cageArgs, join(dir, `in.${ext}`), '--out', out, '--threads', threads]);
          expect(run).toMatchObject({ code: 0, stderr: '' });
          outputs.push(await readFile(out));
        }
        expect(outputs[0].equals(await readFile(join(dir, `in.${ext}`)))).toBe(false); // the cage moved them
        expect(outputs[1].equals(outputs[0])).toBe(true);
        expect(outputs[2].equals(outputs[0])).toBe(true);
      }
    }
  }), 120_000);

  it('--help gives the cage chunk and default-thread sizes (and no longer says --cage runs on one thread)', async () => {
    const help = (await runCli(['deform', '--help'])).stdout.replace(/\s+/g, ' ');
    expect(help).toContain(`(--cage: per ${MIN_CAGE_CHUNK})`);
    expect(help).toContain(`(--cage: ${MIN_CAGE_PARALLEL_VERTICES})`);
    expect(help).not.toMatch(/one thread for now/);
  });
});
