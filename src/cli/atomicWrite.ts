// Writes one file so that readers see either the old file or the whole new one, never a part
// (an OutputSet of one file), and decides what an output path may be:
// - a symbolic link is followed: the file it points to is replaced and the link stays;
//   a dangling link is an error;
// - an existing read-only file (no write permission bit, or not writable by us) is not replaced;
// - a directory is not replaced;
// - an existing file keeps its exact permission bits;
// - a file the running command read is not replaced (commandFiles.ts).
import { constants } from 'node:fs';
import { access, lstat, realpath, stat } from 'node:fs/promises';
import { commandFiles } from './commandFiles.js';
import { NODE_WRITE_FS, OutputSet, type WriteFs } from './outputSet.js';

/** Where an output path really writes, and the mode to give the new file (undefined: a new file). */
export interface OutputTarget {
  readonly path: string;
  readonly mode: number | undefined;
}

/** A plain Error with a code, so cliFiles words it like an fs error. */
function fsProblem(code: string, message: string): NodeJS.ErrnoException {
  return Object.assign(new Error(message), { code });
}

export async function outputTarget(path: string): Promise<OutputTarget> {
  const link = await lstat(path).catch((error: NodeJS.ErrnoException) => {
    if (error.code === 'ENOENT') return null;
    throw error;
  });
  if (!link) return { path, mode: undefined };
  let target = path;
  if (link.isSymbolicLink()) {
    target = await realpath(path).catch(() => {
      throw fsProblem('EDANGLING', 'a symbolic link to a file that does not exist');
    });
  }
  const info = await stat(target);
  await commandFiles()?.checkOutput(path, await realpath(target));
  if (info.isDirectory()) throw fsProblem('EISDIR', 'is a directory');
  if (!info.isFile()) throw fsProblem('ENOTFILE', 'not a regular file');
  const writable = (info.mode & 0o222) !== 0 && await access(target, constants.W_OK).then(() => true, () => false);
  if (!writable) throw fsProblem('EREADONLY', 'the file is read-only; ffd does not replace read-only files');
  return { path: target, mode: info.mode & 0o7777 };
}

export async function writeFileAtomic(path: string, data: Uint8Array | string, fs: WriteFs = NODE_WRITE_FS): Promise<void> {
  const target = await outputTarget(path);
  const set = new OutputSet(fs);
  try {
    await set.stage(target.path, data, target.mode);
    await set.commit();
  } catch (error) {
    await set.abort();
    throw error;
  }
}
