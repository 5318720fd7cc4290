// The commander program: options and help text for each command; the work is in *Command.ts,
// loaded when its command runs (fit, resample and match are not loaded by `ffd deform`).
import { Command, Option } from 'commander';
import { BASIS_KINDS, MAX_COUNT, MIN_COUNT } from '../core/types.js';
import { MAX_BOX_RESOLUTION } from '../core/cage/boxCage.js';
import { MESH_EXTENSIONS } from '../io/meshFormat.js';
import { defineBakeCommand } from './bakeOptions.js';
import { parseBasis, parseCounts, parseDamping, parsePadding } from './cliOptions.js';
import type { CliOutput } from './cliOutput.js';
import { oneLine } from './messageLine.js';
import { availableParallelism } from 'node:os';
import { MAX_INPUTS, maxThreads, MIN_CAGE_PARALLEL_VERTICES, MIN_PARALLEL_VERTICES, parseThreads, runDeform } from './deformCommand.js';
import { parseFalloffDistance, parseStrength } from './weightsOptions.js';
import { CAGE_KINDS, parseCoordinates, parseOffset, parseResolution } from './cageOptions.js';

const MESHES = MESH_EXTENSIONS.join(' ');
const COUNTS_HELP = `control points per axis, nx,ny,nz or one n for all (${MIN_COUNT}..${MAX_COUNT})`;
const LATTICE_FILE = 'lattice file: latticework JSON, or PyGeM\'s .prm by its extension';
const BASIS_HELP = `basis for all axes, or three comma-separated (${BASIS_KINDS.join(', ')})`;

export function buildProgram(version: string, output: CliOutput): Command {
  const program = new Command('ffd');
  configure(program, 'ffd', output);
  program
    .description('Free-form deformation of meshes and point sets with a lattice file or a cage.')
    .version(version, '-V, --version', 'print the version')
    .helpOption('-h, --help', 'show help')
    .helpCommand(false);

  configure(program.command('deform'), 'ffd deform', output)
    .description(`Deform a mesh with a lattice or a cage, keeping everything else in the file.\nFormats: ${MESHES}; the output is written in the input's format (.gltf and .glb convert).\n`
      + `Several inputs (at most ${MAX_INPUTS}) go with --out-dir: each is written there under its own name, all of them or none.`)
    .argument('<input...>', 'mesh or point file(s) to deform')
    .option('-l, --lattice <file>', `${LATTICE_FILE} (or --cage)`)
    .option('--cage <file>', 'cage instead of a lattice: a latticework/cage .json (rest and posed), or the rest cage as .obj with --cage-deformed (closed, outward-facing; normals kept as they are)')
    .option('--cage-deformed <file>', 'with an .obj --cage: the posed cage, same vertices and faces in the same order')
    .option('--coordinates <kind>', 'with --cage: mvc (mean value: every point follows, affine maps exact) or green (Green: shape-preserving, points outside the cage stay); default: the .json\'s own, else mvc', parseCoordinates)
    .option('-o, --out <file>', 'where to write the deformed file (one input): same format as the input (.gltf <-> .glb allowed); may be the input')
    .option('--out-dir <dir>', 'write each input as <dir>/<its name> (made if missing), the whole set or nothing on failure; never over an input')
    .option('-t, --threads <n>', `worker threads for the evaluation, 1 to ${maxThreads()} (4 per core), same result bit for bit; at most one worker per 16384 vertices (--cage: per 2048) (default: the machine's cores, ${availableParallelism()} here, for meshes of ${MIN_PARALLEL_VERTICES} vertices or more (--cage: ${MIN_CAGE_PARALLEL_VERTICES}), else 1; 1: no workers; if workers fail, one thread with a warning)`, parseThreads)
    .option('--weights <name>', 'per-vertex weights in [0, 1] from each input: a glTF vertex attribute (e.g. _WEIGHT) or a PLY vertex property (e.g. weight; unsigned integers are normalised, 255 = 1 for uchar); 0 leaves a vertex alone')
    .option('--weights-file <file>', 'per-vertex weights from a text file, one number in [0, 1] per vertex (per v line for OBJ); one input only')
    .option('--strength <s>', 'scales every weight (default 1); with no weights, the whole deformation', parseStrength)
    .option('--invert-weights', 'use 1 - weight (with --weights or --weights-file)')
    // one deformer: --lattice is required unless --cage is given (commander's own message and exit code)
    .hook('preAction', (command) => {
      const { lattice, cage } = command.opts();
      if (lattice === undefined && cage === undefined) command.error("required option '-l, --lattice <file>' not specified (or --cage C for a cage)", { exitCode: 2, code: 'commander.missingMandatoryOptionValue' });
    })
    .action((inputs: string[], options) => runDeform(inputs, options, output));

  configure(program.command('fit'), 'ffd fit', output)
    .description('Fit a rest lattice around a mesh or point set and write it (JSON, or PyGeM .prm).')
    .argument('<input>', `mesh or point file (${MESHES})`)
    .option('-c, --counts <counts>', `${COUNTS_HELP} (default: 4,4,4; 4,8,4 with --shape cylinder or sphere)`, parseCounts)
    .option('-b, --basis <basis>', BASIS_HELP, parseBasis)
    .addOption(new Option('--outside <mode>', 'points outside the lattice: keep them still, extend the deformation, or fade it out over --falloff D').choices(['keep', 'extend', 'falloff']))
    .option('--falloff <distance>', 'with --outside falloff: the distance (world units) at which the deformation is gone', parseFalloffDistance)
    .addOption(new Option('--falloff-curve <curve>', 'with --outside falloff: smooth (C1, default) or linear').choices(['smooth', 'linear']))
    .option('--padding <fraction>', 'margin on every side, as a fraction of the bounding-box diagonal (default 0.05)', parsePadding)
    .option('--oriented', 'align the lattice with the principal axes of the points instead of the world axes')
    .addOption(new Option('--shape <shape>', 'box (default), or a cylinder or sphere on the points\' principal axes (counts then default to 4,8,4: radial, around, height/polar)').choices(['box', 'cylinder', 'sphere']))
    .requiredOption('-o, --out <file>', 'where to write the lattice: .json, or .prm for PyGeM')
    .action(async (input: string, options) => (await import('./fitCommand.js')).runFit(input, options, output));

  configure(program.command('resample'), 'ffd resample', output)
    .description('Change a lattice\'s resolution (and basis) keeping its deformation.')
    .requiredOption('-l, --lattice <file>', `${LATTICE_FILE}, to resample`)
    .requiredOption('-c, --counts <counts>', COUNTS_HELP, parseCounts)
    .option('-b, --basis <basis>', `${BASIS_HELP}; default: the lattice's own`, parseBasis)
    .requiredOption('-o, --out <file>', 'where to write the new lattice: .json, or .prm for PyGeM (may be the input)')
    .action(async (options) => (await import('./resampleCommand.js')).runResample(options));

  configure(program.command('convert'), 'ffd convert', output)
    .description('Convert a lattice between latticework JSON and PyGeM\'s FFD parameter file (.prm), either way.\nA .prm holds a Bernstein lattice on a rotated box with points outside kept; anything else is refused.')
    .requiredOption('-l, --lattice <file>', LATTICE_FILE)
    .requiredOption('-o, --out <file>', 'where to write it: .json or .prm (not the input)')
    .action(async (options) => (await import('./convertCommand.js')).runConvert(options));

  configure(program.command('cage'), 'ffd cage', output)
    .description('Write a starting cage around a mesh or point set: a box enclosing every vertex, each side split into N×N squares.')
    .argument('<input>', `mesh or point file (${MESHES})`)
    .addOption(new Option('--kind <kind>', 'the cage\'s shape (box; a convex hull is not there yet)').choices([...CAGE_KINDS]).default('box'))
    .option('--resolution <n>', `squares along each side of each box face, 1 to ${MAX_BOX_RESOLUTION} (default 1)`, parseResolution)
    .option('--offset <distance>', 'room between the vertices and the cage on every side, in the model\'s units (default 5% of the bounding-box diagonal)', parseOffset)
    .requiredOption('-o, --out <file>', 'where to write the cage: .obj (rest cage), or .json (latticework/cage, posed = rest)')
    .action(async (input: string, options) => (await import('./cageCommand.js')).runCage(input, options, output));

  defineBakeCommand(configure(program.command('bake'), 'ffd bake', output), output);
  configure(program.command('match'), 'ffd match', output)
    .description('Write the lattice that moves each source point to its target (landmark morphing), pins held; prints the residual.\nPairs file: one "x y z x\' y\' z\' [weight]" a line, "x y z" alone pins, # comments.')
    .requiredOption('-l, --lattice <file>', `${LATTICE_FILE}, to start from`)
    .requiredOption('-p, --pairs <file>', 'point pairs, one a line')
    .option('--preserve-volume <mesh>', 'keep the enclosed volume of this closed mesh (.obj or .stl) as the input lattice deforms it')
    .option('--damping <lambda>', 'Tikhonov damping for ill-conditioned pairs (default 0: the exact minimum-norm answer)', parseDamping)
    .requiredOption('-o, --out <file>', 'where to write the new lattice: .prm for PyGeM, else .json (may be the input lattice)')
    .action(async (options) => (await import('./matchCommand.js')).runMatch(options, output));

  return program;
}

/**
 * Output through `output`, errors as one line "ffd <command>: <problem>", and no process.exit:
 * commander throws instead and main() turns that into the exit code.
 */
function configure(command: Command, name: string, output: CliOutput): Command {
  return command
    .exitOverride()
    .showSuggestionAfterError(true)
    .configureOutput({
      writeOut: (text) => output.stdout(text),
      writeErr: (text) => output.stderr(text),
      outputError: (text, write) => {
        write(`${oneLine(`${name}: ${text.trim().replace(/^error: /, '')} (see '${name} --help')`)}\n`);
      },
    });
}
