// ffd deform --lattice L.json IN... --out-dir DIR: every input deformed with the one lattice and
// written as DIR/<its own name> (a .gltf with its .bin), all of them or none: each output is staged
// as it is made (one input in memory at a time), and the whole set is renamed into place at the end
// (outputBatch.ts); on any failure the staged files go, every replaced file is put back, and a DIR
// this run made is removed again.
import { rmdirSync } from 'node:fs';
import { mkdir, realpath, rmdir } from 'node:fs/promises';
import { basename, dirname, join, relative, resolve } from 'node:path';
import type { MeshFormat } from '../io/meshFormat.js';
import { describeFsError, InputError, UsageError } from './cliErrors.js';
import { formatOfArgument } from './commandInputs.js';
import type { LoadedMesh } from './meshFiles.js';
import { OutputBatch } from './outputBatch.js';

/** `by` is what deforms every input (the lattice, or a cage), read once after the names are checked. */
export async function deformIntoFolder<By>(inputs: readonly string[], outDir: string,
  prepare: (input: string, format: MeshFormat, by: By) => Promise<LoadedMesh>, readDeformer: () => Promise<By>): Promise<void> {
  const formats = inputs.map(formatOfArgument);
  const outs = outputNames(inputs, outDir);
  const by = await readDeformer();
  const batch = new OutputBatch();
  const made: string[] = [];
  // a signal before the set lands removes the folders made, too (after the staged files in them)
  batch.set.cleanUpOnSignal(() => { for (const folder of made) try { rmdirSync(folder); } catch { /* not empty, or gone */ } });
  try {
    made.push(...await makeFolder(outDir));
    // outputs' names are taken before any .gltf picks names for its .bin and images
    const claimed = batch.claimedIn(await realpath(outDir));
    for (const out of outs) claimed.add(basename(out).toLowerCase());
    for (let i = 0; i < inputs.length; i++) {
      const mesh = await prepare(inputs[i], formats[i], by);
      await mesh.stage(outs[i], formats[i], batch);
    }
    await batch.commit();
  } catch (error) {
    await batch.abort();
    for (const folder of made) await rmdir(folder).catch(() => undefined);
    throw error;
  }
}

/** DIR/<name> per input; two inputs of one name (in any letter case) are refused. */
function outputNames(inputs: readonly string[], outDir: string): string[] {
  const byName = new Map<string, string>();
  return inputs.map((input) => {
    const name = basename(input);
    const other = byName.get(name.toLowerCase());
    if (other !== undefined) throw new UsageError(`${other} and ${input} would both be written as ${join(outDir, name)}; --out-dir needs inputs of different names`);
    byName.set(name.toLowerCase(), input);
    return join(outDir, name);
  });
}

/** Makes DIR (and missing parents); returns the folders made, deepest first, to remove on failure. */
async function makeFolder(outDir: string): Promise<string[]> {
  let first: string | undefined;
  try {
    first = await mkdir(outDir, { recursive: true });
  } catch (error) {
    const problem = (error as NodeJS.ErrnoException).code === 'EEXIST' || (error as NodeJS.ErrnoException).code === 'ENOTDIR'
      ? 'is not a folder' : describeFsError(error);
    if (problem) throw new InputError(outDir, `cannot write into it: ${problem}`);
    throw error;
  }
  if (first === undefined) return [];
  const made: string[] = [];
  for (let at = resolve(outDir); ; at = dirname(at)) {
    made.push(at);
    if (relative(first, at) === '' || at === dirname(at)) break;
  }
  return made;
}
