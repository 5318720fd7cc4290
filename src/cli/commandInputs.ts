// Inputs and outputs several commands share: a mesh path's format and a lattice file (latticework JSON,
// or PyGeM's .prm by its extension), read or written.
import { parseLatticeFile, stringifyLatticeFile } from '../core/latticeFile.js';
import { type Lattice } from '../core/lattice.js';
import { meshFormatOf, type MeshFormat } from '../io/meshFormat.js';
import { blamingFile, readInputFile, writeOutputFile } from './cliFiles.js';
import { UsageError } from './cliErrors.js';

/** A mesh format from a command-line path; an unknown extension is a usage error. */
export function formatOfArgument(path: string): MeshFormat {
  try {
    return meshFormatOf(path);
  } catch (error) {
    throw new UsageError(`${path}: ${(error as Error).message}`);
  }
}

/**
 * `ffd fit`, `ffd resample` and `ffd convert` write a lattice file: --out must end in `.json` or `.prm`,
 * so a slip such as `ffd fit m.obj --out m.obj` cannot replace a mesh with a lattice.
 */
export function checkLatticeOut(out: string, command: string): void {
  if (!/\.(json|prm)$/i.test(out)) {
    throw new UsageError(`--out ${out}: ${command} writes a lattice file; the name must end in .json or .prm`);
  }
}

/** Reads and validates a lattice file, PyGeM's .prm by its name, else JSON; problems name the file. */
export async function readLattice(path: string): Promise<Lattice> {
  const bytes = await readInputFile(path);
  return blamingFile(path, () => parseLatticeFile(path, new TextDecoder().decode(bytes)));
}

/** Writes a lattice as `out`'s name says (.prm or JSON); a lattice a .prm cannot hold is refused before anything is written. */
export async function writeLattice(out: string, lattice: Lattice): Promise<void> {
  const text = await blamingFile(out, () => stringifyLatticeFile(out, lattice));
  await writeOutputFile(out, text);
}
