// `ffd bake`'s options and help; the work (bakeCommand.ts, with the animation and morph-target modules)
// is loaded only when the command runs, so `ffd deform` does not load it.
import { InvalidArgumentError, type Command } from 'commander';
import type { CliOutput } from './cliOutput.js';

export interface BakeOptions {
  animation: string;
  out: string;
  frames?: number;
}

/** Options and help of `ffd bake` on a command configured by the program. */
export function defineBakeCommand(command: Command, output: CliOutput): Command {
  return command
    .description('Bake a lattice animation (latticework/animation JSON). glTF/GLB input becomes a file with one morph '
      + 'target per key and an animation of their weights that engines play. With --frames, any input becomes a '
      + 'sequence of deformed files in its own format (each as `ffd deform` writes it).')
    .argument('<input>', 'mesh file to animate')
    .requiredOption('-a, --animation <file>', 'animation JSON (latticework/animation)')
    .option('-f, --frames <n>', 'write n frames evenly from the first to the last key instead of morph targets', parseFrames)
    .requiredOption('-o, --out <file>', 'output file; with --frames a pattern with one %d or %0Nd for the frame number (from 0)')
    .action(async (input: string, options: BakeOptions) => (await import('./bakeCommand.js')).runBake(input, options, output));
}

function parseFrames(text: string): number {
  const n = /^\s*\d+\s*$/.test(text) ? Number(text) : NaN;
  if (!Number.isInteger(n) || n < 1 || n > 100_000) throw new InvalidArgumentError('expected a whole number of frames from 1 to 100000');
  return n;
}
