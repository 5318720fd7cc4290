/**
 * The control points moved since the deformer was last told, each once, in the order first moved.
 * Edits add to it as they happen; the frame loop takes the list once per frame.
 */
export class PendingChanges {
  private flags = new Uint8Array(0);
  private list: number[] = [];

  /** Forgets everything and sizes the set for a lattice of `count` points. */
  reset(count: number): void {
    if (this.flags.length !== count) this.flags = new Uint8Array(count);
    else this.flags.fill(0);
    this.list = [];
  }

  add(indices: readonly number[]): void {
    for (const i of indices) {
      if (i < 0 || i >= this.flags.length) throw new RangeError(`control point index ${i} is out of range 0..${this.flags.length - 1}`);
      if (this.flags[i]) continue;
      this.flags[i] = 1;
      this.list.push(i);
    }
  }

  get size(): number {
    return this.list.length;
  }

  /** The pending indices; the set is empty afterwards. */
  take(): number[] {
    const out = this.list;
    for (const i of out) this.flags[i] = 0;
    this.list = [];
    return out;
  }
}
