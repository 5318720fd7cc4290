// ffd cage and ffd deform --cage: the cage made encloses the model; the deformation follows the
// posed cage (an affine map for MVC, a similarity for Green: exact); bad cages and mixed options
// are one-line errors that write nothing.
import { existsSync } from 'node:fs';
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { boxGrid } from '../../src/core/cage/boxCage.js';
import { parseCage, stringifyCage, validateCage, type Cage } from '../../src/core/index.js';
import { parseObj } from '../../src/io/obj.js';
import { readObjCage, writeObjCage } from '../../src/io/objCage.js';
import { runCli, withTempDir } from './cliHarness.js';

const MODEL = ['# points inside [-1, 1]^3', 'v 0.1 0.2 0.3', 'v -0.5 0.4 0.9', 'v 0.7 -0.8 -0.2', 'v 0 0 0', 'f 1 2 3', 'f 1 3 4', ''].join('\n');
const points = (text: string) => Array.from(parseObj(text).positions);
const affine = ([x, y, z]: number[]) => [1.2 * x + 0.3 * y + 0.5, -0.2 * x + 0.9 * y + 0.1 * z, 0.4 * z - 0.1 * x - 2];
const similarity = ([x, y, z]: number[]) => [1.5 * -y + 0.2, 1.5 * x - 0.1, 1.5 * z + 3];
const moved = (cage: Cage, map: (p: number[]) => number[]) => Float64Array.from(Array.from({ length: cage.vertices.length / 3 }, (_, i) => map(Array.from(cage.vertices.subarray(3 * i, 3 * i + 3)))).flat());

async function setUp(dir: string): Promise<{ cage: Cage }> {
  await writeFile(join(dir, 'model.obj'), MODEL);
  const cage = boxGrid([-1.1, -1.1, -1.1], [1.1, 1.1, 1.1], 2);
  await writeFile(join(dir, 'rest.obj'), writeObjCage(cage));
  return { cage };
}

function expectMapped(outText: string, map: (p: number[]) => number[]): void {
  const inP = points(MODEL), outP = points(outText);
  for (let i = 0; i < inP.length; i += 3) {
    const want = map(inP.slice(i, i + 3));
    for (let a = 0; a < 3; a++) expect(Math.abs(outP[i + a] - want[a])).toBeLessThan(1e-12 * 4);
  }
}

describe('ffd cage', () => {
  it('writes a valid box cage (OBJ or JSON) enclosing every vertex with the offset', async () => {
    await withTempDir(async (dir) => {
      await setUp(dir);
      const run = await runCli(['cage', join(dir, 'model.obj'), '--out', join(dir, 'c.obj'), '--resolution', '3', '--offset', '0.25']);
      expect(run).toMatchObject({ code: 0, stderr: '' });
      const cage = readObjCage(await readFile(join(dir, 'c.obj')));
      validateCage(cage);
      expect(cage.triangles.length / 3).toBe(12 * 9);
      const v = Array.from(cage.vertices);
      expect(Math.min(...v.filter((_, i) => i % 3 === 0))).toBe(-0.75);
      expect(Math.max(...v.filter((_, i) => i % 3 === 2))).toBe(1.15);
      expect((await runCli(['cage', join(dir, 'model.obj'), '--out', join(dir, 'c.json')])).code).toBe(0);
      expect(parseCage(await readFile(join(dir, 'c.json'), 'utf8')).cage.triangles.length / 3).toBe(12);
    });
  });

  it('bounds --resolution and refuses an output that is not a cage file', async () => {
    await withTempDir(async (dir) => {
      await setUp(dir);
      const big = await runCli(['cage', join(dir, 'model.obj'), '--out', join(dir, 'c.obj'), '--resolution', '65']);
      expect(big.code).toBe(2);
      expect(big.stderr).toMatch(/^ffd cage: .*--resolution.*expected an integer from 1 to 64/);
      const mesh = await runCli(['cage', join(dir, 'model.obj'), '--out', join(dir, 'model.ply')]);
      expect(mesh.stderr).toMatch(/must end in \.obj or \.json/);
      expect(existsSync(join(dir, 'c.obj')) || existsSync(join(dir, 'model.ply'))).toBe(false);
    });
  });
});

describe('--help', () => {
  it('lists the cage options of ffd deform and the ffd cage command', async () => {
    const deform = (await runCli(['deform', '--help'])).stdout;
    for (const option of ['--cage <file>', '--cage-deformed <file>', '--coordinates <kind>', '--lattice <file>']) expect(deform).toContain(option);
    const cage = (await runCli(['cage', '--help'])).stdout;
    for (const option of ['--kind <kind>', '--resolution <n>', '--offset <distance>', '--out <file>']) expect(cage).toContain(option);
    expect((await runCli(['--help'])).stdout).toMatch(/\n\s+cage \[options\] <input>/);
  });
});

describe('ffd deform --cage', () => {
  it('MVC follows an affine pose of an OBJ rest/posed pair exactly; Green a similarity; JSON cages too', async () => {
    await withTempDir(async (dir) => {
      const { cage } = await setUp(dir);
      await writeFile(join(dir, 'posed.obj'), writeObjCage(cage, moved(cage, affine)));
      const mvc = await runCli(['deform', '--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'posed.obj'), join(dir, 'model.obj'), '--out', join(dir, 'out.obj')]);
      expect(mvc).toMatchObject({ code: 0, stderr: '' });
      const out = await readFile(join(dir, 'out.obj'), 'latin1');
      expectMapped(out, affine);
      expect(out).toContain('# points inside [-1, 1]^3'); // the rest of the file is kept
      await writeFile(join(dir, 'sim.json'), stringifyCage({ cage, posed: moved(cage, similarity), coordinates: 'green' }));
      const green = await runCli(['deform', '--cage', join(dir, 'sim.json'), join(dir, 'model.obj'), '--out', join(dir, 'green.obj')]);
      expect(green).toMatchObject({ code: 0, stderr: '' });
      expectMapped(await readFile(join(dir, 'green.obj'), 'latin1'), similarity);
      const asMvc = await runCli(['deform', '--cage', join(dir, 'sim.json'), '--coordinates', 'mvc', join(dir, 'model.obj'), '--out', join(dir, 'mvc.obj')]);
      expect(asMvc.code).toBe(0);
      expectMapped(await readFile(join(dir, 'mvc.obj'), 'latin1'), similarity);
    });
  });

  it('an unmoved cage writes the input back byte for byte', async () => {
    await withTempDir(async (dir) => {
      await setUp(dir);
      for (const kind of ['mvc', 'green']) {
        const run = await runCli(['deform', '--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'rest.obj'), '--coordinates', kind, join(dir, 'model.obj'), '--out', join(dir, 'same.obj')]);
        expect(run).toMatchObject({ code: 0, stderr: '' });
        expect(await readFile(join(dir, 'same.obj'), 'latin1')).toBe(MODEL);
      }
    });
  });

  it('one-line errors that write nothing: bad cage, different topology, mixed or missing options, an output over a cage', async () => {
    await withTempDir(async (dir) => {
      const { cage } = await setUp(dir);
      const open = { vertices: cage.vertices, triangles: cage.triangles.slice(3) };
      await writeFile(join(dir, 'open.obj'), writeObjCage(open));
      await writeFile(join(dir, 'other.obj'), writeObjCage(boxGrid([-1, -1, -1], [1, 1, 1], 3)));
      await writeFile(join(dir, 'posed.obj'), writeObjCage(cage));
      const model = join(dir, 'model.obj'), out = join(dir, 'out.obj');
      const cases: [string[], RegExp][] = [
        [['--cage', join(dir, 'open.obj'), '--cage-deformed', join(dir, 'posed.obj')], /open\.obj: the cage is not closed: edge \d+–\d+ \(face \d+\) is an open boundary edge/],
        [['--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'other.obj')], /^ffd: \S*other\.obj: 56 vertices, \S*rest\.obj has 26: the two cages must have the same topology/],
        [['--cage', join(dir, 'rest.obj')], /needs --cage-deformed POSED\.obj/],
        [['--cage', join(dir, 'c.json'), '--cage-deformed', join(dir, 'posed.obj')], /--cage-deformed: a \.json cage \(\S*c\.json\) holds its posed vertices/],
        [['--lattice', join(dir, 'L.json'), '--coordinates', 'green'], /--cage-deformed and --coordinates go with --cage/],
        [['--cage', join(dir, 'rest.obj'), '--lattice', join(dir, 'L.json')], /give one deformer: --lattice L\.json or --cage C/],
        [[], /^ffd deform: required option '-l, --lattice <file>' not specified \(or --cage C for a cage\)/],
        [['--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'posed.obj'), '--weights-file', join(dir, 'w.txt')], /--weights-file goes with --lattice; cage deformation takes no weights yet/],
        [['--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'posed.obj'), '--coordinates', 'harmonic'], /--coordinates.*expected mvc or green/],
      ];
      for (const [args, message] of cases) {
        const run = await runCli(['deform', ...args, model, '--out', out]);
        expect(run.code, args.join(' ')).not.toBe(0);
        expect(run.stderr).toMatch(message);
        expect(run.stderr.trim().split('\n')).toHaveLength(1);
        expect(existsSync(out)).toBe(false);
      }
      const over = await runCli(['deform', '--cage', join(dir, 'rest.obj'), '--cage-deformed', join(dir, 'posed.obj'), model, '--out', join(dir, 'posed.obj')]);
      expect(over.stderr).toMatch(/posed\.obj: is also an input of this command; ffd does not write over a file it read/);
      expect(readObjCage(await readFile(join(dir, 'posed.obj'))).vertices).toEqual(cage.vertices);
    });
  });
});
