// ffd fit IN --counts 4,4,4 [--basis ...] [--outside keep|extend] [--padding 0.05] [--oriented] --out L.json|L.prm
import { fitLattice, type BasisKind, type OutsideMode, type Vec3 } from '../core/index.js';
import { blamingFile } from './cliFiles.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';
import { checkLatticeOut, formatOfArgument, writeLattice } from './commandInputs.js';
import { loadPositions } from './meshFiles.js';

export interface FitOptions {
  counts: Vec3;
  basis?: BasisKind | [BasisKind, BasisKind, BasisKind];
  outside?: OutsideMode;
  padding?: number;
  oriented?: boolean;
  out: string;
}

export async function runFit(input: string, options: FitOptions, output: CliOutput): Promise<void> {
  const format = formatOfArgument(input);
  checkLatticeOut(options.out, 'ffd fit');
  const { positions, warnings } = await loadPositions(input, format);
  for (const warning of warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const lattice = await blamingFile(input, () => fitLattice(positions, {
    counts: options.counts,
    basis: options.basis,
    outside: options.outside,
    padding: options.padding,
    oriented: options.oriented ?? false,
  }));
  await writeLattice(options.out, lattice);
}
