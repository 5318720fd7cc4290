// ffd resample --lattice L.json --counts 6,6,6 [--basis ...] --out L2.json
import { resampleLattice } from '../core/resample.js';
import { type BasisKind, type Vec3 } from '../core/types.js';
import { blamingFile } from './cliFiles.js';
import { commandFiles } from './commandFiles.js';
import { checkLatticeOut, readLattice, writeLattice } from './commandInputs.js';

export interface ResampleOptions {
  lattice: string;
  counts: Vec3;
  basis?: BasisKind | [BasisKind, BasisKind, BasisKind];
  out: string;
}

export async function runResample(options: ResampleOptions): Promise<void> {
  checkLatticeOut(options.out, 'ffd resample');
  commandFiles()?.mayReplace(options.lattice);
  const lattice = await readLattice(options.lattice);
  const resampled = await blamingFile(options.lattice, () => resampleLattice(lattice, options.counts, options.basis));
  await writeLattice(options.out, resampled);
}
