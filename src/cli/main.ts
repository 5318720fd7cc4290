// Entry point of the ffd command: parses argv, runs the command, returns the exit code.
// 0 success, 1 bad input (unreadable or malformed file), 2 bad usage.
import { CommanderError } from 'commander';
import { readFileSync } from 'node:fs';
import { FfdError } from '../core/errors.js';
import { InputError, UsageError } from './cliErrors.js';
import { processOutput, type CliOutput } from './cliOutput.js';
import { withCommandFiles } from './commandFiles.js';
import { oneLine } from './messageLine.js';
import { buildProgram } from './program.js';

export const EXIT_OK = 0;
export const EXIT_INPUT = 1;
export const EXIT_USAGE = 2;

/** Runs `ffd` with `argv` (the arguments after the program name). */
export async function main(argv: string[], output: CliOutput = processOutput()): Promise<number> {
  const program = buildProgram(packageVersion(), output);
  if (argv.length === 0) {
    output.stderr(program.helpInformation());
    return EXIT_USAGE;
  }
  try {
    await withCommandFiles(() => program.parseAsync(argv, { from: 'user' }));
    return EXIT_OK;
  } catch (error) {
    return report(error, output);
  }
}

function report(error: unknown, output: CliOutput): number {
  if (error instanceof CommanderError) {
    // Help and --version "exit" with 0; commander has already printed any error line.
    return error.exitCode === 0 ? EXIT_OK : EXIT_USAGE;
  }
  if (error instanceof UsageError) {
    output.stderr(`${oneLine(`ffd: ${error.message}`)}\n`);
    return EXIT_USAGE;
  }
  if (error instanceof InputError || error instanceof FfdError) {
    output.stderr(`${oneLine(`ffd: ${error.message}`)}\n`);
    return EXIT_INPUT;
  }
  // A bug, not a bad input: still one line, the stack only on request.
  const detail = error instanceof Error ? error.message : String(error);
  output.stderr(`${oneLine(`ffd: internal error: ${detail}${process.env.FFD_DEBUG ? '' : ' (FFD_DEBUG=1 shows the stack)'}`)}\n`);
  if (process.env.FFD_DEBUG && error instanceof Error && error.stack) output.stderr(`${error.stack}\n`);
  return EXIT_INPUT;
}

function packageVersion(): string {
  // src/cli/main.ts and dist/cli/main.js are both two levels below the package root.
  const json = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as { version: string };
  return json.version;
}
