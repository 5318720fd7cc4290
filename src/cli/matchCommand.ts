// ffd match --lattice L.json --pairs pairs.txt [--preserve-volume MESH] [--damping λ] --out L2.json
// Landmark morphing: the lattice that moves each source point to its target (minimum-norm change of
// the control points, Hsu et al. 1992), pins held; prints the residual.
import { DirectManipulation } from '../core/solve/directManipulation.js';
import { FfdError } from '../core/errors.js';
import { VolumeKeeper } from '../core/solve/volumeKeeper.js';
import { type Lattice } from '../core/lattice.js';
import { blamingFile, readInputFile } from './cliFiles.js';
import { InputError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import { commandFiles } from './commandFiles.js';
import { checkLatticeOut, formatOfArgument, readLattice, writeLattice } from './commandInputs.js';
import { loadMesh } from './meshFiles.js';
import { meshTriangles } from './meshTriangles.js';
import { parsePointPairs, type PointPair } from './pointPairs.js';

export interface MatchOptions {
  lattice: string;
  pairs: string;
  out: string;
  preserveVolume?: string;
  damping?: number;
}

export async function runMatch(options: MatchOptions, output: CliOutput): Promise<void> {
  checkLatticeOut(options.out, 'ffd match');
  const volumeFormat = options.preserveVolume === undefined ? null : formatOfArgument(options.preserveVolume);
  commandFiles()?.mayReplace(options.lattice);
  const lattice = await readLattice(options.lattice);
  const pairs = parsePointPairs(new TextDecoder().decode(await readInputFile(options.pairs)), options.pairs);
  const keeper = options.preserveVolume !== undefined && volumeFormat ? await volumeKeeper(lattice, options.preserveVolume, volumeFormat) : null;
  const session = withLines(options.pairs, pairs, () => new DirectManipulation(lattice, pairs.map((p) => ({ point: p.source, pinned: p.target === null, weight: p.weight })), { damping: options.damping ?? 0 }));
  const targets = pairs.flatMap((p) => p.target ?? []);
  const result = withLines(options.pairs, pairs, () => session.solve(targets));
  const pinned = pairs.filter((p) => p.target === null).length;
  output.stdout(`matched ${pairs.length} point${pairs.length === 1 ? '' : 's'} (${pinned} pinned) moving ${result.changed.length} of ${lattice.count} control points: residual max ${fmt(result.residualMax)}, rms ${fmt(result.residualRms)}${result.rank < pairs.length ? ` (rank ${result.rank}: some constraints are dependent or too many, least-squares fit)` : ''}\n`);
  if (keeper) {
    const fix = keeper.correct(lattice, session.system);
    output.stdout(`volume ${fmt(fix.volume)} (kept from ${fmt(keeper.targetVolume)}: relative change ${fmt(fix.relativeError)})\n`);
  }
  await writeLattice(options.out, lattice);
}

async function volumeKeeper(lattice: Lattice, path: string, format: Parameters<typeof loadMesh>[1]): Promise<VolumeKeeper> {
  const mesh = await loadMesh(path, format);
  const index = meshTriangles(format, await readInputFile(path), mesh.document.positions.length / 3, path);
  return blamingFile(path, () => new VolumeKeeper(lattice, mesh.document.positions, index));
}

/** Core messages say "constraint c"; the user wrote line numbers. */
function withLines<T>(file: string, pairs: PointPair[], work: () => T): T {
  try {
    return work();
  } catch (error) {
    if (!(error instanceof FfdError)) throw error;
    const m = /^constraint (\d+): (.*)$/.exec(error.message);
    throw new InputError(file, m ? `line ${pairs[Number(m[1])].line}: ${m[2]}` : error.message);
  }
}

function fmt(x: number): string {
  return x === 0 ? '0' : Math.abs(x) < 1e-3 || Math.abs(x) >= 1e6 ? x.toExponential(2) : String(Number(x.toPrecision(6)));
}
