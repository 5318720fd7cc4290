/**
 * Undo/redo over immutable snapshots: each step remembers the state before and after, so undo and redo are
 * exact (no inverse operations to get wrong). One step per completed user action.
 */
export interface HistoryStep<T> {
  label: string;
  before: T;
  after: T;
}

export class History<T> {
  private readonly done: HistoryStep<T>[] = [];
  private readonly undone: HistoryStep<T>[] = [];
  readonly limit: number;

  constructor(limit = 200) {
    this.limit = limit;
  }

  /** Records a completed action. No-op when before === after (nothing changed). Clears redo. */
  record(label: string, before: T, after: T, equals: (a: T, b: T) => boolean = Object.is): boolean {
    if (equals(before, after)) return false;
    this.done.push({ label, before, after });
    if (this.done.length > this.limit) this.done.shift();
    this.undone.length = 0;
    return true;
  }

  /** The state to go back to, or undefined when there is nothing to undo. */
  undo(): HistoryStep<T> | undefined {
    const step = this.done.pop();
    if (step) this.undone.push(step);
    return step;
  }

  /** The state to go forward to, or undefined when there is nothing to redo. */
  redo(): HistoryStep<T> | undefined {
    const step = this.undone.pop();
    if (step) this.done.push(step);
    return step;
  }

  get canUndo(): boolean {
    return this.done.length > 0;
  }

  get canRedo(): boolean {
    return this.undone.length > 0;
  }

  get undoLabel(): string | undefined {
    return this.done[this.done.length - 1]?.label;
  }

  get redoLabel(): string | undefined {
    return this.undone[this.undone.length - 1]?.label;
  }

  /** The steps, oldest first: `done` (undoable) and `undone` (redoable, the next redo last). Copies. */
  steps(): { done: HistoryStep<T>[]; undone: HistoryStep<T>[] } {
    return { done: [...this.done], undone: [...this.undone] };
  }

  /** Replaces all steps (a reload restoring its history); `done` beyond the limit drops the oldest. */
  restore(done: readonly HistoryStep<T>[], undone: readonly HistoryStep<T>[]): void {
    this.done.length = 0;
    this.undone.length = 0;
    this.done.push(...done.slice(Math.max(0, done.length - this.limit)));
    this.undone.push(...undone);
  }

  clear(): void {
    this.done.length = 0;
    this.undone.length = 0;
  }
}
