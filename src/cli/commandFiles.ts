// The files one run of a command has read, so that no output replaces one of them: every read
// records the file's real path, and every output (atomicWrite.outputTarget) is checked against
// them by its real path, so `./a/../P.txt`, a symbolic link or a glTF's own `.bin` named as OUT
// count. A command may name the one input it is asked to update in place (resample's lattice,
// deform's input). main() opens one record around each run; the readers and writers below
// meshFiles and gltfFiles find it in the run's async context instead of taking a parameter.
import { AsyncLocalStorage } from 'node:async_hooks';
import { realpath } from 'node:fs/promises';
import { resolve } from 'node:path';
import { UsageError } from './cliErrors.js';

export class CommandFiles {
  /** Real path of each file read -> the path it was read by, for the message. */
  private readonly read = new Map<string, string>();
  /** Inputs the command may replace, as given (resolved when an output is checked). */
  private readonly inPlace: string[] = [];

  /** `path` was read; `name`: how messages call it (default: the path). */
  async recordRead(path: string, name = path): Promise<void> {
    const real = await realPath(path);
    if (!this.read.has(real)) this.read.set(real, name);
  }

  /** The command was asked to update `path` in place (OUT names it). */
  mayReplace(path: string): void {
    this.inPlace.push(path);
  }

  /** Refuses `out` (the path as given), whose real path is `real`, when it is a file this run read. */
  async checkOutput(out: string, real: string): Promise<void> {
    const input = this.read.get(real);
    if (input === undefined) return;
    for (const path of this.inPlace) if (await realPath(path) === real) return;
    const which = input === out ? 'is also an input of this command' : `is the same file as the input ${input}`;
    throw new UsageError(`${out}: ${which}; ffd does not write over a file it read (choose another output name)`);
  }
}

async function realPath(path: string): Promise<string> {
  return realpath(path).catch(() => resolve(path)); // a pipe or a vanished file: its absolute name
}

const runs = new AsyncLocalStorage<CommandFiles>();

/** Runs one command with its own record of the files it reads. */
export function withCommandFiles<T>(work: () => Promise<T>): Promise<T> {
  return runs.run(new CommandFiles(), work);
}

/** The running command's record (none outside a command, e.g. the io layer used as a library). */
export function commandFiles(): CommandFiles | undefined {
  return runs.getStore();
}
