// Worker threads that cannot start or have no room: ffd deform --threads N still writes the
// one-thread result, with one warning line on stderr, instead of an uncaught 'error' stack or a
// SIGTRAP with no message. Real processes (bin/ffd.js on dist/): a preload module makes every
// worker thread fail as it starts; `ulimit -v` leaves no room for one.
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { boxGrid } from '../../src/core/cage/boxCage.js';
import { Lattice, stringifyLattice } from '../../src/core/index.js';
import { writeObjCage } from '../../src/io/objCage.js';
import { withTempDir } from './cliHarness.js';

const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));

interface Run { code: number | null; signal: string | null; stdout: string; stderr: string }

function run(file: string, args: string[], cwd: string): Promise<Run> {
  return new Promise((resolve) => {
    execFile(file, args, { cwd, timeout: 60_000 }, (error, stdout, stderr) => {
      const failed = error as (Error & { code?: number; signal?: string }) | null;
      resolve({ code: failed ? failed.code ?? null : 0, signal: failed?.signal ?? null, stdout, stderr });
    });
  });
}

/** 40,000 vertices (two chunks, so two workers) and a lattice that moves them. */
async function setup(dir: string): Promise<void> {
  const lines: string[] = [];
  for (let v = 0; v < 40000; v++) lines.push(`v ${(v % 7) / 7} ${(v % 11) / 11} ${(v % 13) / 13}`);
  await writeFile(join(dir, 'in.obj'), lines.join('\n') + '\n');
  const l = new Lattice({ frame: { origin: [-0.1, -0.1, -0.1], axes: [[1.2, 0, 0], [0, 1.2, 0], [0, 0, 1.2]] }, counts: [3, 3, 3], basis: 'bspline' });
  l.setPoint(13, [0.7, 0.5, 0.6]);
  await writeFile(join(dir, 'L.json'), stringifyLattice(l));
  const one = await run(process.execPath, [bin, 'deform', '-l', 'L.json', 'in.obj', '-o', 'one.obj', '-t', '1'], dir);
  expect(one).toMatchObject({ code: 0, stderr: '' });
}

/** `reference`: the --threads 1 output under the same conditions. */
async function expectFallback(dir: string, ran: Run, reason: RegExp, reference: string): Promise<void> {
  expect(ran.signal).toBeNull();
  expect(ran.stderr).toMatch(/^ffd: warning: worker threads unavailable \(.*\); evaluating on one thread\n$/);
  expect(ran.stderr).toMatch(reason);
  expect(ran.code).toBe(0);
  expect((await readFile(join(dir, 'out.obj'))).equals(await readFile(join(dir, reference)))).toBe(true);
  expect((await readdir(dir)).filter((name) => name.endsWith('.tmp'))).toEqual([]);
}

describe.skipIf(!built)('worker threads that fail (bin/ffd.js; needs npm run build:lib)', () => {
  it('a worker that fails to start: the one-thread result and one warning line, every time', () => withTempDir(async (dir) => {
    await setup(dir);
    await writeFile(join(dir, 'fail-in-workers.mjs'), "import { isMainThread } from 'node:worker_threads';\nif (!isMainThread) throw new Error('this worker refuses to start');\n");
    // the old crash came in about half the runs, depending on which worker failed first
    for (let attempt = 0; attempt < 4; attempt++) {
      const ran = await run(process.execPath, ['--import', './fail-in-workers.mjs', bin, 'deform', '-l', 'L.json', 'in.obj', '-o', 'out.obj', '-t', '2'], dir);
      await expectFallback(dir, ran, /this worker refuses to start/, 'one.obj');
    }
  }), 120_000);

  it('ffd deform --cage with workers that fail to start: the one-thread result and the same warning line', () => withTempDir(async (dir) => {
    await setup(dir);
    const cage = boxGrid([-0.1, -0.1, -0.1], [1.1, 1.1, 1.1], 1);
    await writeFile(join(dir, 'rest.obj'), writeObjCage(cage));
    await writeFile(join(dir, 'posed.obj'), writeObjCage(cage, cage.vertices.map((x, i) => x * (1 + 0.1 * Math.sin(i)))));
    await writeFile(join(dir, 'fail-in-workers.mjs'), "import { isMainThread } from 'node:worker_threads';\nif (!isMainThread) throw new Error('this worker refuses to start');\n");
    const cageArgs = ['deform', '--cage', 'rest.obj', '--cage-deformed', 'posed.obj', '--coordinates', 'green', 'in.obj'];
    expect(await run(process.execPath, [bin, ...cageArgs, '-o', 'cage-one.obj', '-t', '1'], dir)).toMatchObject({ code: 0, stderr: '' });
    const ran = await run(process.execPath, ['--import', './fail-in-workers.mjs', bin, ...cageArgs, '-o', 'out.obj', '-t', '2'], dir);
    await expectFallback(dir, ran, /this worker refuses to start/, 'cage-one.obj');
  }), 120_000);

  it('a worker that dies with a task: the one-thread result and one warning line', () => withTempDir(async (dir) => {
    await setup(dir);
    // each worker exits when it would send back its first result (its second message: the first says it is ready)
    await writeFile(join(dir, 'die-in-workers.mjs'), [
      "import { isMainThread, MessagePort } from 'node:worker_threads';",
      'if (!isMainThread) {',
      '  let sent = 0;',
      '  const post = MessagePort.prototype.postMessage;',
      '  MessagePort.prototype.postMessage = function (...args) { if (++sent === 2) process.exit(7); return post.apply(this, args); };',
      '}',
    ].join('\n') + '\n');
    const ran = await run(process.execPath, ['--import', './die-in-workers.mjs', bin, 'deform', '-l', 'L.json', 'in.obj', '-o', 'out.obj', '-t', '2'], dir);
    await expectFallback(dir, ran, /worker exited with code: 7/, 'one.obj');
  }), 120_000);

  it('an address-space limit with room for one thread but not two workers (ulimit -v 1.5 GB)', () => withTempDir(async (dir) => {
    await setup(dir);
    const limited = (threads: string, out: string) => run('/bin/bash', ['-c', `ulimit -v 1572864 && exec "$0" "$@"`, process.execPath, bin, 'deform', '-l', 'L.json', 'in.obj', '-o', out, '-t', threads], dir);
    // one thread works under it (the last bits may differ from an unlimited run: the core's
    // WebAssembly kernel cannot reserve its memory there and the plain-JS path evaluates)
    expect(await limited('1', 'limited-one.obj')).toMatchObject({ code: 0, signal: null, stderr: '' });
    await expectFallback(dir, await limited('2', 'out.obj'), /ulimit -v/, 'limited-one.obj');
  }), 120_000);
});
