import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createStore, set } from 'idb-keyval';
import { clearState, loadState, saveState, type SavedState } from '../../../src/app/assets/persistence.js';

const builtin: SavedState = {
  version: 1, model: { kind: 'builtin', name: 'teapot' }, lattice: '{"format":"latticework/lattice"}',
  settings: { wireframe: true, basis: 'bernstein' }, subdivision: 1,
};

/** Writes a raw record where persistence keeps its state, as a corrupt or old save would leave it. */
const writeRaw = (value: unknown) => set('editor-state', value, createStore('latticework', 'latticework'));

afterEach(async () => {
  await clearState();
  vi.restoreAllMocks();
});

describe('persistence', () => {
  it('loads nothing before anything was saved', async () => {
    expect(await loadState()).toBeUndefined();
  });

  it('round-trips a built-in model state', async () => {
    await saveState(builtin);
    expect(await loadState()).toEqual(builtin);
  });

  it('round-trips an imported file with its bytes', async () => {
    const bytes = new Uint8Array([1, 2, 3, 250]).buffer;
    await saveState({ ...builtin, model: { kind: 'file', name: 'part.stl', bytes } });
    const loaded = await loadState();
    expect(loaded?.model.kind).toBe('file');
    const model = loaded!.model as { bytes: ArrayBuffer; name: string };
    expect(model.name).toBe('part.stl');
    expect(Array.from(new Uint8Array(model.bytes))).toEqual([1, 2, 3, 250]);
  });

  it('a later save replaces the earlier one; clearState forgets it', async () => {
    await saveState(builtin);
    await saveState({ ...builtin, subdivision: 3 });
    expect((await loadState())?.subdivision).toBe(3);
    await clearState();
    expect(await loadState()).toBeUndefined();
  });

  it.each([
    ['a string', 'garbage'],
    ['a future version', { ...builtin, version: 2 }],
    ['no model', { ...builtin, model: undefined }],
    ['a file without bytes', { ...builtin, model: { kind: 'file', name: 'x.obj' } }],
    ['an unknown model kind', { ...builtin, model: { kind: 'url', name: 'x' } }],
    ['a non-string lattice', { ...builtin, lattice: 42 }],
    ['array settings', { ...builtin, settings: [] }],
    ['subdivision 9', { ...builtin, subdivision: 9 }],
  ])('a corrupt record (%s) loads as undefined with a warning', async (_label, record) => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    await writeRaw(record);
    expect(await loadState()).toBeUndefined();
    expect(warn).toHaveBeenCalledOnce();
    expect(String(warn.mock.calls[0][0])).toMatch(/ignoring the saved editor state/);
  });

  it('refuses to save an invalid state', async () => {
    await expect(saveState({ ...builtin, subdivision: -1 })).rejects.toThrow(/subdivision/);
    expect(await loadState()).toBeUndefined();
  });
});
