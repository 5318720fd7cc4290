// ffd deform --lattice L.json IN --out OUT [--threads N] [--weights NAME | --weights-file F] [--strength S] [--invert-weights]
import { availableParallelism } from 'node:os';
import { meshFormatFamily, type MeshFormat } from '../io/meshFormat.js';
import { deformByCage } from './cageDeform.js';
import { UsageError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';
import { blamingFile } from './cliFiles.js';
import { commandFiles } from './commandFiles.js';
import { formatOfArgument, readLattice } from './commandInputs.js';
import { deformMesh, deformMeshWith } from '../io/deformMesh.js';
import { loadMesh } from './meshFiles.js';
import { FfdError, type BindWeights, type Lattice } from '../core/index.js';
import { weightsOf, type WeightOptions } from './weightsOptions.js';
import type { MeshDocument } from '../io/meshDocument.js';
import { readCageOptions, type CageOptions } from './cageInputs.js';

export interface DeformOptions extends WeightOptions, CageOptions {
  /** The lattice file; exactly one of it and --cage. */
  lattice?: string;
  out: string;
  /**
   * Worker threads for the evaluation; 1 (or a mesh too small to split) evaluates on the main
   * thread. Not given: every core for meshes of MIN_PARALLEL_VERTICES or more, else 1.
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

export async function runDeform(input: string, options: DeformOptions, output: CliOutput): Promise<void> {
  const inFormat = formatOfArgument(input);
  const outFormat = formatOfArgument(options.out);
  // Keeping everything but the coordinates only makes sense within a format (.gltf <-> .glb is
  // the same data, so that conversion is allowed).
  if (meshFormatFamily(inFormat) !== meshFormatFamily(outFormat)) {
    throw new UsageError(`--out ${options.out}: cannot write a .${inFormat} input as .${outFormat}; use the input's format`);
  }
  commandFiles()?.mayReplace(input); // OUT may be IN: deform updates it in place
  if ((options.lattice === undefined) === (options.cage === undefined)) throw new UsageError('give one deformer: --lattice L.json or --cage C (with --cage-deformed for an .obj rest cage)');
  if (options.cage !== undefined) { await runCageDeform(input, inFormat, outFormat, options, output); return; }
  if (options.cageDeformed !== undefined || options.coordinates !== undefined) throw new UsageError('--cage-deformed and --coordinates go with --cage');
  const lattice = await readLattice(options.lattice!);
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  // read -> deform -> write; a deformation that would overflow float64 names the input's vertex
  const threads = options.threads ?? defaultThreads(mesh.document.positions.length / 3);
  const weights = await weightsOf(options, input, mesh.document, (name) => {
    if (!mesh.document.vertexScalar) throw new FfdError(`--weights ${name}: a .${inFormat} file has no per-vertex attributes; give the weights with --weights-file`);
    return mesh.document.vertexScalar(name);
  });
  await blamingFile(input, () => deform(lattice, mesh.document, threads, output, weights));
  await mesh.write(options.out, outFormat);
}

/** `ffd deform --cage`: one thread for now (--threads is accepted and not used); no weights yet. */
async function runCageDeform(input: string, inFormat: MeshFormat, outFormat: MeshFormat, options: DeformOptions, output: CliOutput): Promise<void> {
  for (const [given, name] of [[options.weights, '--weights'], [options.weightsFile, '--weights-file'], [options.strength, '--strength'], [options.invertWeights, '--invert-weights']] as const) {
    if (given !== undefined) throw new UsageError(`${name} goes with --lattice; cage deformation takes no weights yet`);
  }
  const cage = await readCageOptions(options);
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const warnings = await blamingFile(input, () => deformByCage(cage, mesh.document));
  for (const warning of warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  await mesh.write(options.out, outFormat);
}

/**
 * One thread: today's path. More: the same result, bit for bit, from a pool of worker threads; if
 * the workers fail (the document is then untouched), one thread does it, with a note on stderr.
 */
async function deform(lattice: Lattice, document: MeshDocument, threads: number, output: CliOutput, weights: BindWeights | undefined): Promise<void> {
  if (threads === 1) { deformMesh(lattice, document, weights); return; }
  // loaded only here: a one-thread run never starts (or loads) the pool
  const [{ ParallelEvaluator }, { WorkerPoolError }] = await Promise.all([import('../node/ParallelEvaluator.js'), import('../node/workerPool.js')]);
  const evaluator = new ParallelEvaluator({ threads });
  try {
    await deformMeshWith(lattice, document, (l, positions, normals, target, w) => evaluator.evaluate(l, positions, normals, target, w), weights);
  } catch (error) {
    if (!(error instanceof WorkerPoolError)) throw error;
    output.stderr(`${oneLine(`ffd: warning: worker threads unavailable (${error.message}); evaluating on one thread`)}\n`);
    await evaluator.destroy();
    deformMesh(lattice, document, weights);
  } finally {
    await evaluator.destroy();
  }
}
