import { describe, expect, it } from 'vitest';
import { History } from '../../../src/app/document/history.js';

describe('History', () => {
  it('undoes and redoes exactly, one step per record', () => {
    const h = new History<string>();
    expect(h.record('a', 's0', 's1')).toBe(true);
    expect(h.record('b', 's1', 's2')).toBe(true);
    expect(h.undo()?.before).toBe('s1');
    expect(h.undo()?.before).toBe('s0');
    expect(h.undo()).toBeUndefined();
    expect(h.redo()?.after).toBe('s1');
    expect(h.redo()?.after).toBe('s2');
    expect(h.redo()).toBeUndefined();
  });

  it('ignores no-op steps and clears redo on a new record', () => {
    const h = new History<string>();
    expect(h.record('noop', 'x', 'x')).toBe(false);
    expect(h.canUndo).toBe(false);
    h.record('a', 'x', 'y');
    h.undo();
    expect(h.canRedo).toBe(true);
    h.record('b', 'x', 'z');
    expect(h.canRedo).toBe(false);
    expect(h.undoLabel).toBe('b');
  });

  it('keeps at most `limit` steps', () => {
    const h = new History<number>(3);
    for (let i = 0; i < 5; i++) h.record(`s${i}`, i, i + 1);
    const befores: number[] = [];
    for (let s = h.undo(); s; s = h.undo()) befores.push(s.before);
    expect(befores).toEqual([4, 3, 2]);
  });
});
