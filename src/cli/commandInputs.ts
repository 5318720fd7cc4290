// Inputs several commands share: a mesh path's format and a lattice file.
import { parseLattice, type Lattice } from '../core/index.js';
import { meshFormatOf, type MeshFormat } from '../io/meshFormat.js';
import { blamingFile, readInputFile } from './cliFiles.js';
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
 * `ffd fit` and `ffd resample` write lattice JSON: --out must end in `.json`, so a slip such as
 * `ffd fit m.obj --out m.obj` cannot replace a mesh with a lattice.
 */
export function checkLatticeOut(out: string, command: string): void {
  if (!/\.json$/i.test(out)) {
    throw new UsageError(`--out ${out}: ${command} writes a lattice JSON file; the name must end in .json`);
  }
}

/** Reads and validates a lattice JSON file; problems name the file. */
export async function readLattice(path: string): Promise<Lattice> {
  const bytes = await readInputFile(path);
  return blamingFile(path, () => parseLattice(new TextDecoder().decode(bytes), path));
}
