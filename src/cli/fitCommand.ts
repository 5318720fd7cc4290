// ffd fit IN --counts 4,4,4 [--basis ...] [--outside keep|extend|falloff --falloff D [--falloff-curve smooth|linear]] [--padding 0.05] [--oriented] [--shape box|cylinder|sphere] --out L.json|L.prm
import { fitLattice } from '../core/fit.js';
import { type BasisKind, type OutsideMode, type Vec3 } from '../core/types.js';
import { blamingFile } from './cliFiles.js';
import { UsageError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';
import { checkLatticeOut, formatOfArgument, writeLattice } from './commandInputs.js';
import { loadPositions } from './meshFiles.js';

export interface FitOptions {
  /** Default 4,4,4 (4,8,4 for a cylinder or sphere: fitLattice's). */
  counts?: Vec3;
  basis?: BasisKind | [BasisKind, BasisKind, BasisKind];
  outside?: OutsideMode;
  falloff?: number;
  falloffCurve?: 'smooth' | 'linear';
  padding?: number;
  oriented?: boolean;
  shape?: 'box' | 'cylinder' | 'sphere';
  out: string;
}

export async function runFit(input: string, options: FitOptions, output: CliOutput): Promise<void> {
  const format = formatOfArgument(input);
  checkLatticeOut(options.out, 'ffd fit');
  if ((options.outside === 'falloff') !== (options.falloff !== undefined)) throw new UsageError('--outside falloff and --falloff D go together');
  if (options.falloffCurve !== undefined && options.falloff === undefined) throw new UsageError('--falloff-curve needs --outside falloff --falloff D');
  if (options.oriented && options.shape !== undefined && options.shape !== 'box') throw new UsageError('--oriented is for a box: a cylinder or sphere is always on the principal axes');
  const { positions, warnings } = await loadPositions(input, format);
  for (const warning of warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const lattice = await blamingFile(input, () => fitLattice(positions, {
    counts: options.counts,
    basis: options.basis,
    outside: options.outside,
    falloff: options.falloff === undefined ? undefined : { distance: options.falloff, curve: options.falloffCurve ?? 'smooth' },
    padding: options.padding,
    oriented: options.oriented ?? false,
    shape: options.shape,
  }));
  await writeLattice(options.out, lattice);
}
