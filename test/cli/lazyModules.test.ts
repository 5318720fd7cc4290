// `ffd deform --lattice` loads only what a lattice run needs: the bake command (animation, morph
// targets) and the cage modules (their wasm binaries among them) are imported when their command or
// option runs. Checked on the built CLI as a real process, with a module hook that lists every file
// the process loads from dist/.
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { withTempDir } from './cliHarness.js';

const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));
const run = promisify(execFile);

/** The dist/ files a run of `ffd ...args` loads, relative to dist/. */
async function loadedBy(dir: string, args: string[]): Promise<string[]> {
  const hooks = join(dir, 'hooks.mjs'), register = join(dir, 'register.mjs');
  await writeFile(hooks, "export async function load(url, context, next) {\n  if (url.includes('/dist/')) process.stderr.write(`loaded ${url}\\n`);\n  return next(url, context);\n}\n");
  await writeFile(register, `import { register } from 'node:module';\nregister(${JSON.stringify(pathToFileURL(hooks).href)});\n`);
  const { stderr } = await run(process.execPath, ['--import', pathToFileURL(register).href, bin, ...args]);
  return [...stderr.matchAll(/^loaded .*\/dist\/(.*)$/gm)].map((m) => m[1]);
}

describe('modules loaded by a command', () => {
  const title = built ? 'ffd deform --lattice loads no bake, animation or cage module' : 'ffd deform loads (SKIPPED: dist/ is absent; run npm run build:lib)';
  it.skipIf(!built)(title, async () => {
    await withTempDir(async (dir) => {
      const obj = join(dir, 'tri.obj'), lattice = join(dir, 'lattice.json');
      await writeFile(obj, 'v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n');
      await run(process.execPath, [bin, 'fit', obj, '--out', lattice]);
      const deform = await loadedBy(dir, ['deform', obj, '--lattice', lattice, '--out', join(dir, 'out.obj')]);
      expect(deform).toContain('cli/deformCommand.js');
      expect(deform.filter((f) => /bakeCommand|core\/animation\/|io\/morph|cage\/(cageBinding|cageJson|mvc|green)|wasm\/(Mvc|Green|mvc|green)|cli\/cage(Inputs|Deform)/.test(f))).toEqual([]);
      // and a cage run does load them (the hook sees lazy imports too)
      const cage = join(dir, 'cage.obj');
      await run(process.execPath, [bin, 'cage', obj, '--out', cage]);
      const byCage = await loadedBy(dir, ['deform', obj, '--cage', cage, '--cage-deformed', cage, '--out', join(dir, 'caged.obj')]);
      expect(byCage).toEqual(expect.arrayContaining(['cli/cageDeform.js', 'core/cage/cageBinding.js', 'core/wasm/cageKernels.js']));
    });
  });
});
