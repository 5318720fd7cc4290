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

/** Reads and validates a lattice JSON file; problems name the file. */
export async function readLattice(path: string): Promise<Lattice> {
  const bytes = await readInputFile(path);
  return blamingFile(path, () => parseLattice(new TextDecoder().decode(bytes), path));
}
