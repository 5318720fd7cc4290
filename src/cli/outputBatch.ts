// Several outputs that land together or not at all (`ffd deform --out-dir`, `ffd bake --frames`):
// every file of every output is staged into one OutputSet (restoring what it replaces, see
// outputSet.ts), with what each output does after the commit (a .gltf removes its old buffers) or
// after an abort (folders it made), and the resource names claimed so far in each folder, so two
// outputs never pick the same new name for a .bin or an image.
import { realpath } from 'node:fs/promises';
import { commandFiles } from './commandFiles.js';
import { NODE_WRITE_FS, OutputSet, type OutputSetOptions, type WriteFs } from './outputSet.js';

export class OutputBatch {
  readonly set: OutputSet;
  /** Real paths of every file staged (what a .gltf's cleanup must never remove). */
  readonly written = new Set<string>();
  private readonly claimed = new Map<string, Set<string>>();
  private readonly onCommit: Array<() => Promise<void>> = [];
  private readonly onAbort: Array<() => Promise<void>> = [];

  constructor(fs: WriteFs = NODE_WRITE_FS, options: OutputSetOptions = { restoreReplaced: true }) {
    this.set = new OutputSet(fs, options);
  }

  /** Names (lower case, relative to `folder`, a real path) taken in `folder` by this batch. */
  claimedIn(folder: string): Set<string> {
    let names = this.claimed.get(folder);
    if (!names) this.claimed.set(folder, names = new Set());
    return names;
  }

  afterCommit(work: () => Promise<void>): void {
    this.onCommit.push(work);
  }

  afterAbort(work: () => Promise<void>): void {
    this.onAbort.push(work);
  }

  /**
   * Checks every target again against all the files the command has read (an output staged before a
   * later input was read was checked only against the earlier ones), then renames the set into place.
   */
  async commit(): Promise<void> {
    const files = commandFiles();
    if (files) {
      for (const target of this.set.targets()) {
        const real = await realpath(target).catch(() => null);
        if (real) await files.checkOutput(target, real);
      }
    }
    await this.set.commit();
    for (const work of this.onCommit) await work();
  }

  async abort(): Promise<void> {
    await this.set.abort();
    for (const work of this.onAbort.reverse()) await work().catch(() => undefined);
  }
}
