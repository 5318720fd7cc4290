import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createStore, get, keys, set } from 'idb-keyval';
import { Autosave, saveFailureText, type AutosaveReport } from '../../../src/app/autosave/autosave.js';
import { clearState, StateStore, type SavedState } from '../../../src/app/autosave/persistence.js';

const state: SavedState = { version: 1, model: { kind: 'builtin', name: 'teapot' }, lattice: 'L1', settings: {}, subdivision: 0 };
const db = () => createStore('latticework', 'latticework');

function recorder(): AutosaveReport & { calls: string[] } {
  const calls: string[] = [];
  return { calls, failed: (cause, since) => calls.push(`failed: ${cause} since ${since.toISOString()}`), recovered: () => calls.push('recovered') };
}

afterEach(async () => {
  vi.restoreAllMocks();
  await clearState();
});

describe('the autosave tells when it fails', () => {
  it('every failed save is reported with the cause and the last good save; the first save that works says so', async () => {
    vi.spyOn(console, 'warn').mockImplementation(() => {});
    const report = recorder();
    let current = state;
    const opened = new Date('2026-01-01T10:00:00Z');
    const autosave = new Autosave(() => current, 300, report, opened);
    const save = vi.spyOn(StateStore.prototype, 'save').mockRejectedValue(new DOMException('The quota has been exceeded.', 'QuotaExceededError'));
    await autosave.saveNow();
    await autosave.saveNow();
    expect(report.calls).toEqual([
      "failed: the browser's storage is full (QuotaExceededError) since 2026-01-01T10:00:00.000Z",
      "failed: the browser's storage is full (QuotaExceededError) since 2026-01-01T10:00:00.000Z",
    ]);
    save.mockRestore();
    current = { ...state, lattice: 'L2' };
    await autosave.saveNow();
    expect(report.calls.at(-1)).toBe('recovered');
    expect(((await get('editor-state', db())) as SavedState).lattice).toBe('L2');
    await autosave.saveNow();
    expect(report.calls.filter((c) => c === 'recovered')).toHaveLength(1);
  });

  it('names other causes in one line', () => {
    expect(saveFailureText(new DOMException('Transaction aborted', 'AbortError'))).toBe('Transaction aborted (AbortError)');
    expect(saveFailureText(new Error('disk gone'))).toBe('disk gone');
    expect(saveFailureText('odd')).toBe('odd');
  });
});

describe('start-up', () => {
  it('a record that cannot be restored is kept aside at once, and no save overwrites it', async () => {
    vi.spyOn(console, 'warn').mockImplementation(() => {});
    await set('editor-state', { ...state, version: 2 }, db());
    const autosave = new Autosave(() => state, 0);
    const outcome = await autosave.restore();
    expect(outcome.state).toBeUndefined();
    expect(outcome.unrestorable?.reason).toMatch(/unknown version 2/);
    expect(outcome.unrestorable?.key).toMatch(/^editor-state-unrestored-/);
    await autosave.restored();
    await autosave.saveNow();
    expect(await get(outcome.unrestorable!.key!, db())).toMatchObject({ record: { ...state, version: 2 } });
  });

  it('nothing is saved between restore() and restored(); a failed load is kept aside before the first save', async () => {
    const stored = { ...state, lattice: 'BAD' };
    await set('editor-state', stored, db());
    const autosave = new Autosave(() => state, 0);
    const outcome = await autosave.restore();
    expect(outcome.state?.lattice).toBe('BAD');
    autosave.schedule();
    await autosave.saveNow();
    await new Promise((r) => setTimeout(r, 20)); // past the (0 ms) debounce
    await autosave.pending;
    expect(((await get('editor-state', db())) as SavedState).lattice).toBe('BAD');
    const key = await autosave.restored('lattice: counts is missing');
    expect(key).toMatch(/^editor-state-unrestored-/);
    // the change made meanwhile is saved now
    await new Promise((r) => setTimeout(r, 20));
    await autosave.pending;
    expect(((await get('editor-state', db())) as SavedState).lattice).toBe('L1');
    expect(await get(key!, db())).toEqual({ reason: 'lattice: counts is missing', keptAt: expect.any(String), record: stored });
    expect((await keys(db())).filter((k) => String(k).startsWith('editor-state-unrestored-'))).toHaveLength(1);
  });
});
