// ffd convert --lattice IN --out OUT: a lattice file from latticework JSON to PyGeM's .prm or back
// (each side by its extension). A lattice a .prm cannot hold is refused, naming what would be lost.
import { stat } from 'node:fs/promises';
import { UsageError } from './cliErrors.js';
import { checkLatticeOut, readLattice, writeLattice } from './commandInputs.js';

export interface ConvertOptions {
  lattice: string;
  out: string;
}

export async function runConvert(options: ConvertOptions): Promise<void> {
  checkLatticeOut(options.out, 'ffd convert');
  const lattice = await readLattice(options.lattice);
  if (await sameFile(options.lattice, options.out)) {
    throw new UsageError(`--out ${options.out}: is the input lattice; ffd convert writes a new file`);
  }
  await writeLattice(options.out, lattice);
}

/** Whether two paths name one file (links and `./` included); false when `out` does not exist yet. */
async function sameFile(input: string, out: string): Promise<boolean> {
  const [a, b] = await Promise.all([stat(input).catch(() => null), stat(out).catch(() => null)]);
  return a !== null && b !== null && a.dev === b.dev && a.ino === b.ino;
}
