// Writes one output (a file, or a .gltf with its .bin and images) so that it lands whole.
//
// Every file is first written in full to a temporary in its target's folder (fsync'd), then the
// temporaries are renamed into place in the order they were staged, the LAST one being the file
// that makes the set visible (the .gltf). Resources are staged under names that did not exist
// (see gltfOutput.ts), so renaming them cannot break the old .gltf; only the last rename replaces
// anything. A failure or a signal (SIGINT/SIGTERM/SIGHUP) before that last rename removes every
// temporary and every new name already renamed, leaving the old set as it was.
//
// Temporary names are short (`.ffd-<16 hex>.tmp`), so a target name of NAME_MAX bytes still works,
// and random with O_EXCL, so a leftover from a kill -9 never collides with the next run.
//
// A set of several outputs that each may replace a file (`ffd deform --out-dir`, `bake --frames`)
// is made with `restoreReplaced`: before the first rename every existing target gets a hard link
// (`.ffd-<hex>.bak`, a copy where links are refused), and a failure or signal after some renames
// puts those back, so the old files are as they were, inode and all; the links go after the commit.
import { randomBytes } from 'node:crypto';
import { constants, renameSync, rmSync } from 'node:fs';
import { chmod, copyFile, link, lstat, open, rename, rm, stat, type FileHandle } from 'node:fs/promises';
import { dirname, join } from 'node:path';

/**
 * The file-system operations an OutputSet performs, so tests can inject failures (a full disk,
 * a failing rename) without filling a disk. `NODE_WRITE_FS` is the real one.
 */
export interface WriteFs {
  /** Writes all of `data` at the handle's position. */
  write(handle: FileHandle, data: Uint8Array, target: string): Promise<void>;
  rename(from: string, to: string): Promise<void>;
}

export const NODE_WRITE_FS: WriteFs = {
  write: async (handle, data) => { await handle.writeFile(data); },
  rename: (from, to) => rename(from, to),
};

/** What a staged file becomes. */
interface Staged {
  readonly temp: string;
  readonly target: string;
  renamed: boolean;
  /** With restoreReplaced: the old target's hard link (or copy), put back if the set does not land. */
  backup: string | null;
}

export interface OutputSetOptions {
  /** Keep every replaced file until the whole set has landed (see the top of this file). */
  readonly restoreReplaced?: boolean;
}

const SIGNALS = ['SIGINT', 'SIGTERM', 'SIGHUP'] as const;

export class OutputSet {
  private readonly staged: Staged[] = [];
  private readonly onSignal = (signal: NodeJS.Signals): void => this.dieOnSignal(signal);
  private listening = false;
  private committed = false;
  /** Synchronous cleanups a signal runs after removing the files (folders a batch made). */
  private readonly signalCleanups: Array<() => void> = [];

  constructor(private readonly fs: WriteFs = NODE_WRITE_FS, private readonly options: OutputSetOptions = {}) {}

  /**
   * `work` runs (synchronously) if a signal ends the process before the set is committed, after
   * the staged files are gone; listening starts now, so it covers what the caller does next.
   */
  cleanUpOnSignal(work: () => void): void {
    this.signalCleanups.push(work);
    this.listen();
  }

  /** The targets staged so far, in order. */
  targets(): string[] {
    return this.staged.map((entry) => entry.target);
  }

  /**
   * Writes `data` to a temporary beside `target`. `mode` is the target's permission bits: an
   * existing file's exact mode (applied with chmod, so the umask does not strip it), or
   * undefined for a new file (0666 less the umask, as any new file).
   */
  async stage(target: string, data: Uint8Array | string, mode?: number): Promise<void> {
    this.listen();
    const temp = join(dirname(target), `.ffd-${randomBytes(8).toString('hex')}.tmp`);
    const entry: Staged = { temp, target, renamed: false, backup: null };
    let handle: FileHandle | undefined;
    try {
      handle = await open(temp, 'wx', 0o666);
      this.staged.push(entry); // from here on, abort() removes it
      if (mode !== undefined) await handle.chmod(mode);
      const bytes = typeof data === 'string' ? Buffer.from(data, 'utf8') : data;
      await this.fs.write(handle, bytes, target);
      await handle.sync();
    } finally {
      await handle?.close().catch(() => undefined);
    }
  }

  /** Renames every staged file into place, the last staged one last, and syncs the folders. */
  async commit(): Promise<void> {
    try {
      if (this.options.restoreReplaced) for (const entry of this.staged) await backUp(entry);
      for (const entry of this.staged) {
        await this.fs.rename(entry.temp, entry.target);
        entry.renamed = true;
      }
      this.committed = true;
    } finally {
      this.unlisten();
    }
    for (const entry of this.staged) if (entry.backup) await rm(entry.backup, { force: true }).catch(() => undefined);
    for (const folder of new Set(this.staged.map((entry) => dirname(entry.target)))) await syncDirectory(folder);
  }

  /**
   * Removes the temporaries and, unless the set was committed, the new names already renamed
   * (they did not exist before this run: resources get fresh names; the final file is renamed last),
   * or with restoreReplaced puts the replaced files back.
   */
  async abort(): Promise<void> {
    this.unlisten();
    if (this.committed) return;
    for (const entry of this.staged) {
      if (entry.renamed && entry.backup) {
        await rename(entry.backup, entry.target).catch(() => undefined);
        continue;
      }
      await rm(entry.renamed ? entry.target : entry.temp, { force: true }).catch(() => undefined);
      if (entry.backup) await rm(entry.backup, { force: true }).catch(() => undefined);
    }
  }

  private listen(): void {
    if (this.listening) return;
    this.listening = true;
    for (const signal of SIGNALS) process.on(signal, this.onSignal);
  }

  private unlisten(): void {
    if (!this.listening) return;
    this.listening = false;
    for (const signal of SIGNALS) process.off(signal, this.onSignal);
  }

  /** Synchronous cleanup, then the default action of the signal (so the exit status says so). */
  private dieOnSignal(signal: NodeJS.Signals): void {
    this.unlisten();
    if (!this.committed) {
      for (const entry of this.staged) {
        try {
          if (entry.renamed && entry.backup) renameSync(entry.backup, entry.target);
          else rmSync(entry.renamed ? entry.target : entry.temp, { force: true });
          if (!entry.renamed && entry.backup) rmSync(entry.backup, { force: true });
        } catch { /* best effort */ }
      }
      for (const work of this.signalCleanups) {
        try { work(); } catch { /* best effort */ }
      }
    }
    process.kill(process.pid, signal);
  }
}

/** The permission bits to give a replacement of `path`: its own if it exists, else undefined. */
export async function existingMode(path: string): Promise<number | undefined> {
  return stat(path).then((s) => s.mode & 0o7777, () => undefined);
}

/** A hard link to an existing target beside it (a copy with its mode where links are refused). */
async function backUp(entry: Staged): Promise<void> {
  const info = await lstat(entry.target).catch(() => null);
  if (!info) return;
  const backup = join(dirname(entry.target), `.ffd-${randomBytes(8).toString('hex')}.bak`);
  try {
    await link(entry.target, backup);
  } catch {
    entry.backup = backup; // from here on, abort() removes (or puts back) what there is of it
    await copyFile(entry.target, backup, constants.COPYFILE_EXCL);
    await chmod(backup, info.mode & 0o7777);
    return;
  }
  entry.backup = backup;
}

/** Makes the renames durable; not every platform can open a directory, which is fine. */
async function syncDirectory(directory: string): Promise<void> {
  try {
    const handle = await open(directory, 'r');
    try { await handle.sync(); } finally { await handle.close(); }
  } catch {
    // best effort
  }
}
