// ffd deform --lattice L.json IN --out OUT | IN... --out-dir DIR [--threads N] [--weights NAME | --weights-file F] [--strength S] [--invert-weights]
import { availableParallelism } from 'node:os';
import { meshFormatFamily, type MeshFormat } from '../io/meshFormat.js';
import { PlyDocument } from '../io/ply.js';
import { readPlyWeights } from '../io/plyWeights.js';
import { UsageError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';
import { blamingFile } from './cliFiles.js';
import { commandFiles } from './commandFiles.js';
import { formatOfArgument, readLattice } from './commandInputs.js';
import { loadMesh, type LoadedMesh } from './meshFiles.js';
import { FfdError } from '../core/errors.js';
import { type Lattice } from '../core/lattice.js';
import { weightsOf, type WeightOptions } from './weightsOptions.js';
import { deformIntoFolder } from './deformOutDir.js';
import { MeshDeformer } from './meshDeformer.js';
import type { CageOptions } from './cageInputs.js';
import type { CageDocument } from '../core/cage/cageJson.js';

export interface DeformOptions extends WeightOptions, CageOptions {
  /** The lattice file; exactly one of it and --cage. */
  lattice?: string;
  /** One input's output file... */
  out?: string;
  /** ...or the folder every input is written into under its own name. */
  outDir?: string;
  /**
   * Worker threads for the evaluation; 1 (or a mesh too small to split) evaluates on the main
   * thread. Not given: every core for meshes of MIN_PARALLEL_VERTICES (a cage: MIN_CAGE_PARALLEL_VERTICES) or more, else 1.
   */
  threads?: number;
}

/**
 * The fewest vertices for which `ffd deform` uses worker threads when --threads is not given: below
 * it starting the pool (each worker loads and compiles the core) costs more than splitting the
 * evaluation saves, so the default would be slower than one thread. Measured as whole runs of
 * `ffd deform --threads 1` against `--threads 2` on bench:cli's sphere (benchmark/cliMeshes.ts) as
 * binary PLY with its 4³ Bernstein lattice, on the project's 2-core VM at load average 3–4:
 * 0.89–0.94 s against 1.29–1.45 s at 1M vertices, 5.2–6.6 s against 5.5–8.0 s at 4M (the 10M-vertex
 * PLY's peak RSS is lower with 2 threads, docs/cli.md). Rerun that comparison on a new machine.
 */
export const MIN_PARALLEL_VERTICES = 8_000_000;

/** The thread count `ffd deform` uses without --threads. */
export function defaultThreads(vertices: number): number {
  return vertices < MIN_PARALLEL_VERTICES ? 1 : availableParallelism();
}

/**
 * The fewest vertices for which `ffd deform --cage` uses worker threads when --threads is not given.
 * A cage vertex costs about a hundred lattice vertices (every cage face for every vertex: ~30 µs at
 * a 320-triangle cage, bench:cage), so the pool's start pays far sooner than MIN_PARALLEL_VERTICES.
 * The number is that cost arithmetic (the pool's ~0.3 s of CPU against ~0.8 s saved at 50k on a free
 * second core); whole runs of --threads 1 against 2 on the project's 2-core VM at load 6–8 showed
 * the pool's cost but no free core to win on (docs/cages.md, "Threads"). Rerun on an idle machine.
 */
export const MIN_CAGE_PARALLEL_VERTICES = 50_000;

/** The thread count `ffd deform --cage` uses without --threads. */
export function defaultCageThreads(vertices: number): number {
  return vertices < MIN_CAGE_PARALLEL_VERTICES ? 1 : availableParallelism();
}

/** Most --threads: a few per core; more would only start workers that wait (each costs memory). */
export function maxThreads(): number {
  return 4 * availableParallelism();
}

/** --threads: a whole number from 1 to maxThreads(). */
export function parseThreads(text: string): number {
  const n = /^\s*\d+\s*$/.test(text) ? Number(text) : NaN;
  const max = maxThreads();
  // a UsageError, not commander's InvalidArgumentError, so the line says just this (exit 2)
  if (!Number.isInteger(n) || n < 1 || n > max) throw new UsageError(`--threads must be an integer from 1 to ${max} (4 per core), got "${text}"`);
  return n;
}

/** Most inputs one `ffd deform --out-dir` takes (each output waits on disk as a temporary until the set lands). */
export const MAX_INPUTS = 1000;

export async function runDeform(inputs: string[], options: DeformOptions, output: CliOutput): Promise<void> {
  if (inputs.length > MAX_INPUTS) throw new UsageError(`${inputs.length} inputs; ffd deform takes at most ${MAX_INPUTS} at once (run it again for the rest)`);
  if (options.out !== undefined && options.outDir !== undefined) throw new UsageError('--out and --out-dir: give one of them (--out for one input, --out-dir for one or several)');
  if (options.out === undefined && options.outDir === undefined) throw new UsageError('give --out OUT (one input) or --out-dir DIR (one or several inputs)');
  if (options.outDir !== undefined && options.outDir.trim() === '') throw new UsageError('--out-dir needs a folder name (use . for the current folder)');
  if (options.out !== undefined && inputs.length > 1) throw new UsageError(`--out names one file but there are ${inputs.length} inputs; use --out-dir DIR`);
  if (options.weightsFile !== undefined && inputs.length > 1) {
    throw new UsageError(`--weights-file gives the weights of one input, and there are ${inputs.length}; use --weights NAME (glTF/PLY), or one ffd deform per input`);
  }
  if ((options.lattice === undefined) === (options.cage === undefined)) throw new UsageError('give one deformer: --lattice L.json or --cage C (with --cage-deformed for an .obj rest cage)');
  const deformer = new MeshDeformer(output);
  try {
    if (options.out !== undefined) await deformOne(inputs[0], options.out, options, deformer, output);
    else {
      await deformIntoFolder(inputs, options.outDir!, (input, format, by) => deformInput(input, format, by, options, deformer, output),
        () => readDeformer(options));
    }
  } finally {
    await deformer.destroy();
  }
}

async function deformOne(input: string, out: string, options: DeformOptions, deformer: MeshDeformer, output: CliOutput): Promise<void> {
  const inFormat = formatOfArgument(input);
  const outFormat = formatOfArgument(out);
  // Keeping everything but the coordinates only makes sense within a format (.gltf <-> .glb is
  // the same data, so that conversion is allowed).
  if (meshFormatFamily(inFormat) !== meshFormatFamily(outFormat)) {
    throw new UsageError(`--out ${out}: cannot write a .${inFormat} input as .${outFormat}; use the input's format`);
  }
  commandFiles()?.mayReplace(input); // OUT may be IN: deform updates it in place
  const deformerSpec = await readDeformer(options);
  const mesh = await deformInput(input, inFormat, deformerSpec, options, deformer, output);
  await mesh.write(out, outFormat);
}

/** What one run deforms by: the lattice, or the cage (exactly one of --lattice and --cage). */
type Deformer = { lattice: Lattice } | { cage: CageDocument };

async function readDeformer(options: DeformOptions): Promise<Deformer> {
  if (options.cage !== undefined) {
    for (const [given, name] of [[options.weights, '--weights'], [options.weightsFile, '--weights-file'], [options.strength, '--strength'], [options.invertWeights, '--invert-weights']] as const) {
      if (given !== undefined) throw new UsageError(`${name} goes with --lattice; cage deformation takes no weights yet`);
    }
    // loaded only for a cage run: a lattice run does not load the cage modules
    const { readCageOptions } = await import('./cageInputs.js');
    return { cage: await readCageOptions(options) };
  }
  if (options.cageDeformed !== undefined || options.coordinates !== undefined) throw new UsageError('--cage-deformed and --coordinates go with --cage');
  return { lattice: await readLattice(options.lattice!) };
}

/** Reads one input, says its warnings, reads its weights and deforms it (read -> deform; the caller writes). */
async function deformInput(input: string, inFormat: MeshFormat, by: Deformer, options: DeformOptions, deformer: MeshDeformer, output: CliOutput): Promise<LoadedMesh> {
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  if ('cage' in by) {
    // no weights yet
    const threads = options.threads ?? defaultCageThreads(mesh.document.positions.length / 3);
    const warnings = await blamingFile(input, () => deformer.deformByCage(by.cage, mesh.document, threads));
    for (const warning of warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
    return mesh;
  }
  const threads = options.threads ?? defaultThreads(mesh.document.positions.length / 3);
  const weights = await weightsOf(options, input, mesh.document, (name) => {
    const document = mesh.document;
    if (document instanceof PlyDocument) return readPlyWeights(document, name);
    if (!document.vertexScalar) throw new FfdError(`--weights ${name}: a .${inFormat} file has no per-vertex attributes; give the weights with --weights-file`);
    return document.vertexScalar(name);
  });
  // a deformation that would overflow float64 names the input's vertex
  await blamingFile(input, () => deformer.deform(by.lattice, mesh.document, threads, weights));
  return mesh;
}
