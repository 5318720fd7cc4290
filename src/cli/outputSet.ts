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
import { randomBytes } from 'node:crypto';
import { rmSync } from 'node:fs';
import { open, rename, rm, stat, type FileHandle } from 'node:fs/promises';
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
}

const SIGNALS = ['SIGINT', 'SIGTERM', 'SIGHUP'] as const;

export class OutputSet {
  private readonly staged: Staged[] = [];
  private readonly onSignal = (signal: NodeJS.Signals): void => this.dieOnSignal(signal);
  private listening = false;
  private committed = false;

  constructor(private readonly fs: WriteFs = NODE_WRITE_FS) {}

  /**
   * Writes `data` to a temporary beside `target`. `mode` is the target's permission bits: an
   * existing file's exact mode (applied with chmod, so the umask does not strip it), or
   * undefined for a new file (0666 less the umask, as any new file).
   */
  async stage(target: string, data: Uint8Array | string, mode?: number): Promise<void> {
    this.listen();
    const temp = join(dirname(target), `.ffd-${randomBytes(8).toString('hex')}.tmp`);
    const entry: Staged = { temp, target, renamed: false };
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
      for (const entry of this.staged) {
        await this.fs.rename(entry.temp, entry.target);
        entry.renamed = true;
      }
      this.committed = true;
    } finally {
      this.unlisten();
    }
    for (const folder of new Set(this.staged.map((entry) => dirname(entry.target)))) await syncDirectory(folder);
  }

  /**
   * Removes the temporaries and, unless the set was committed, the new names already renamed
   * (they did not exist before this run: resources get fresh names; the final file is renamed last).
   */
  async abort(): Promise<void> {
    this.unlisten();
    if (this.committed) return;
    for (const entry of this.staged) {
      await rm(entry.renamed ? entry.target : entry.temp, { force: true }).catch(() => undefined);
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
        try { rmSync(entry.renamed ? entry.target : entry.temp, { force: true }); } catch { /* best effort */ }
      }
    }
    process.kill(process.pid, signal);
  }
}

/** The permission bits to give a replacement of `path`: its own if it exists, else undefined. */
export async function existingMode(path: string): Promise<number | undefined> {
  return stat(path).then((s) => s.mode & 0o7777, () => undefined);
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
