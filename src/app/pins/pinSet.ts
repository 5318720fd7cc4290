import type { Vec3 } from '../../core/index.js';

/**
 * The pinned surface points, in REST space (so they are valid under any lattice state and survive undo as
 * plain numbers). Part of the document: the editor captures `toArray()` into each snapshot.
 */
export class PinSet {
  private points: number[] = [];

  get count(): number {
    return this.points.length / 3;
  }

  get(i: number): Vec3 {
    return [this.points[3 * i]!, this.points[3 * i + 1]!, this.points[3 * i + 2]!];
  }

  add(rest: Vec3): void {
    this.points.push(rest[0], rest[1], rest[2]);
  }

  remove(i: number): void {
    if (i < 0 || i >= this.count) throw new RangeError(`pin ${i}: there are ${this.count} pins`);
    this.points.splice(3 * i, 3);
  }

  clear(): void {
    this.points = [];
  }

  /** Replaces every pin (showing a document); ignores a trailing partial triple or non-finite values. */
  set(flat: readonly number[] | undefined): void {
    const out: number[] = [];
    if (flat) {
      for (let i = 0; i + 2 < flat.length; i += 3) {
        const p = [flat[i]!, flat[i + 1]!, flat[i + 2]!];
        if (p.every(Number.isFinite)) out.push(...p);
      }
    }
    this.points = out;
  }

  /** Flat xyz per pin, a fresh array (document snapshots are immutable). */
  toArray(): number[] {
    return [...this.points];
  }

  /** Whether `flat` names the same pins in the same order. */
  equals(flat: readonly number[] | undefined): boolean {
    const other = flat ?? [];
    return other.length === this.points.length && other.every((v, i) => v === this.points[i]);
  }
}

