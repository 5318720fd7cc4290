// File access for the commands: fs and format failures become InputError naming the file.
import { FfdError } from '../core/errors.js';
import { outputTarget, writeFileAtomic } from './atomicWrite.js';
import type { OutputBatch } from './outputBatch.js';
import { readWholeFile } from './chunkedRead.js';
import { commandFiles } from './commandFiles.js';
import type { WriteFs } from './outputSet.js';
import { describeFsError, InputError } from './cliErrors.js';

/** Reads a file's bytes (recorded as read, see commandFiles.ts); fs failures become InputError naming the file. */
export async function readInputFile(path: string): Promise<Uint8Array> {
  try {
    const bytes = await readWholeFile(path);
    await commandFiles()?.recordRead(path);
    return bytes;
  } catch (error) {
    if ((error as NodeJS.ErrnoException).code === 'ETOOBIG') throw new InputError(path, `cannot read: ${(error as Error).message}`);
    const problem = describeFsError(error);
    throw problem ? new InputError(path, `cannot read: ${problem}`) : error;
  }
}

/** Runs `work`, turning format errors (FfdError) into InputError naming `file`. */
export async function blamingFile<T>(file: string, work: () => T | Promise<T>): Promise<T> {
  try {
    return await work();
  } catch (error) {
    if (error instanceof InputError) throw error;
    if (error instanceof FfdError) throw new InputError(file, withoutPrefix(error.message, file));
    // Typed-array and string limits (huge but valid files): say which file was too big for memory.
    if (error instanceof RangeError && !(error instanceof FfdError)) {
      throw new InputError(file, `too large to process in memory (${error.message})`);
    }
    throw error;
  }
}

/** Core messages may already start with the file name they were given. */
function withoutPrefix(message: string, file: string): string {
  return message.startsWith(`${file}: `) ? message.slice(file.length + 2) : message;
}

/** Writes `data` to `out` atomically (atomicWrite.ts); fs failures name the output file. `fs`: the test seam. */
export async function writeOutputFile(out: string, data: Uint8Array | string, fs?: WriteFs): Promise<void> {
  try {
    await writeFileAtomic(out, data, fs);
  } catch (error) {
    const problem = describeFsError(error);
    throw problem ? new InputError(out, `cannot write: ${problem}`) : error;
  }
}

/** Stages `data` as `out` in `batch` (checked as writeFileAtomic checks it); fs failures name the output file. */
export async function stageOutputFile(out: string, data: Uint8Array | string, batch: OutputBatch): Promise<void> {
  try {
    const target = await outputTarget(out);
    await batch.set.stage(target.path, data, target.mode);
    batch.written.add(target.path);
  } catch (error) {
    const problem = describeFsError(error);
    throw problem ? new InputError(out, `cannot write: ${problem}`) : error;
  }
}
