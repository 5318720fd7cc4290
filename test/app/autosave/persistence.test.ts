import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createStore, get, keys, set } from 'idb-keyval';
import { clearState, loadState, saveState, StateStore, type SavedState } from '../../../src/app/autosave/persistence.js';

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

  describe('file records', () => {
    const db = () => createStore('latticework', 'latticework');
    const fileKeys = async () => (await keys(db())).filter((k) => String(k).startsWith('file:'));
    const part = new Uint8Array([9, 8, 7]).buffer;
    const extra = new Uint8Array([1, 1, 2, 3, 5]).buffer;
    const withFiles: SavedState = {
      ...builtin, model: { kind: 'file', name: 'part.stl', bytes: part }, imported: [{ name: 'part.stl', bytes: part }, { name: 'extra.obj', bytes: extra }],
    };

    it('the state record holds references, not the bytes; each file is stored once', async () => {
      await saveState(withFiles);
      const record = await get('editor-state', db()) as { model: Record<string, unknown>; imported: Record<string, unknown>[] };
      expect(record.model.bytes).toBeUndefined();
      expect(typeof record.model.file).toBe('string');
      expect(record.imported.map((f) => f.bytes)).toEqual([undefined, undefined]);
      // the model and its list entry are one ArrayBuffer: one record
      expect(record.imported[0].file).toBe(record.model.file);
      expect(await fileKeys()).toHaveLength(2);
      const loaded = await loadState();
      expect(loaded?.model).toMatchObject({ kind: 'file', name: 'part.stl' });
      expect(Array.from(new Uint8Array((loaded!.model as { bytes: ArrayBuffer }).bytes))).toEqual([9, 8, 7]);
      expect(loaded!.imported!.map((f) => [f.name, Array.from(new Uint8Array(f.bytes))])).toEqual([['part.stl', [9, 8, 7]], ['extra.obj', [1, 1, 2, 3, 5]]]);
    });

    it('one store writes a file only the first time, and files no longer referenced are deleted', async () => {
      const states = new StateStore();
      await states.save(withFiles);
      const first = await fileKeys();
      await states.save({ ...withFiles, lattice: 'changed' });
      expect(await fileKeys()).toEqual(first); // same records, not rewritten under new keys
      await states.save({ ...withFiles, imported: [{ name: 'part.stl', bytes: part }] });
      expect(await fileKeys()).toHaveLength(1);
      await states.save(builtin);
      expect(await fileKeys()).toEqual([]);
    });

    it('bytes loaded by a store count as written: saving them again adds no record', async () => {
      await saveState(withFiles);
      const before = await fileKeys();
      const states = new StateStore();
      const loaded = await states.load();
      await states.save({ ...loaded!, lattice: 'after reload' });
      expect((await fileKeys()).sort()).toEqual([...before].sort());
    });

    it('a record from before file records (bytes inline) still loads', async () => {
      await writeRaw({ ...builtin, model: { kind: 'file', name: 'old.stl', bytes: new Uint8Array([4, 2]).buffer } });
      const loaded = await loadState();
      expect(Array.from(new Uint8Array((loaded!.model as { bytes: ArrayBuffer }).bytes))).toEqual([4, 2]);
    });

    it('a state whose file record is missing is ignored with a warning', async () => {
      const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
      await writeRaw({ ...builtin, model: { kind: 'file', name: 'gone.stl', file: 'file:nope' } });
      expect(await loadState()).toBeUndefined();
      expect(String(warn.mock.calls[0]?.[0])).toMatch(/could not read the saved editor state/);
    });
  });

  describe('records that cannot be restored are kept aside', () => {
    const db = () => createStore('latticework', 'latticework');
    const fileKeys = async () => (await keys(db())).filter((k) => String(k).startsWith('file:'));
    const asideKeys = async () => (await keys(db())).filter((k) => String(k).startsWith('editor-state-unrestored-')).map(String).sort();
    const part = new Uint8Array([9, 8, 7]).buffer;

    it.each([
      ['junk', 'garbage', /not an object/],
      ['a newer version', { ...builtin, version: 2 }, /unknown version 2/],
      ['a missing file', { ...builtin, model: { kind: 'file', name: 'gone.stl', file: 'file:nope' } }, /'gone.stl' is missing/],
    ])('read() says why (%s); keepAside moves the record as stored, and the next save leaves it', async (_label, record, reason) => {
      await writeRaw(record);
      const states = new StateStore();
      const read = await states.read();
      expect(read.state).toBeUndefined();
      expect(read.problem).toMatch(reason);
      const key = await states.keepAside(read.problem!, new Date('2026-01-02T03:04:05.678Z'));
      expect(key).toBe('editor-state-unrestored-2026-01-02T03:04:05.678Z');
      expect(await get('editor-state', db())).toBeUndefined();
      await states.save(builtin);
      expect(await loadState()).toEqual(builtin);
      expect(await get(key!, db())).toEqual({ reason: read.problem, keptAt: '2026-01-02T03:04:05.678Z', record });
      expect((await states.asideRecord(key!))?.record).toEqual(record);
    });

    it('keepAside with nothing stored moves nothing', async () => {
      expect(await new StateStore().keepAside('x')).toBeUndefined();
      expect(await asideKeys()).toEqual([]);
    });

    it("the stale-file clean-up spares an aside record's files; downloading it gets their bytes", async () => {
      const states = new StateStore();
      await states.save({ ...builtin, model: { kind: 'file', name: 'part.stl', bytes: part } });
      const key = await states.keepAside('lattice: bad');
      await states.save(builtin);
      await states.save({ ...builtin, lattice: 'again' });
      expect(await fileKeys()).toHaveLength(1);
      const aside = await new StateStore().asideRecord(key!);
      expect(aside?.reason).toBe('lattice: bad');
      const model = (aside?.record as { model: { name: string; bytes: ArrayBuffer } }).model;
      expect(model.name).toBe('part.stl');
      expect(Array.from(new Uint8Array(model.bytes))).toEqual([9, 8, 7]);
    });

    it('an aside record whose file is missing comes back with the reference', async () => {
      await writeRaw({ ...builtin, model: { kind: 'file', name: 'gone.stl', file: 'file:nope' } });
      const states = new StateStore();
      const key = await states.keepAside('missing');
      expect((await states.asideRecord(key!))?.record).toMatchObject({ model: { kind: 'file', name: 'gone.stl', file: 'file:nope' } });
    });

    it('only the newest three are kept, and the files of dropped ones go with the next save', async () => {
      const states = new StateStore();
      const made: string[] = [];
      for (let i = 0; i < 5; i++) {
        await states.save({ ...builtin, model: { kind: 'file', name: `p${i}.stl`, bytes: new Uint8Array([i]).buffer } });
        made.push((await states.keepAside(`r${i}`, new Date(Date.UTC(2026, 0, 1, 0, 0, i))))!);
      }
      expect(await asideKeys()).toEqual(made.slice(2));
      expect(await states.asideKeys()).toEqual(made.slice(2).reverse());
      await states.save(builtin);
      expect(await fileKeys()).toHaveLength(3);
      for (const [i, key] of made.slice(2).entries()) {
        const model = ((await states.asideRecord(key))?.record as { model: { bytes: ArrayBuffer } }).model;
        expect(Array.from(new Uint8Array(model.bytes))).toEqual([i + 2]);
      }
    });

    it('two records kept aside in the same millisecond get two keys', async () => {
      const states = new StateStore();
      const at = new Date('2026-01-01T00:00:00.000Z');
      await writeRaw('a');
      const first = await states.keepAside('a', at);
      await writeRaw('b');
      const second = await states.keepAside('b', at);
      expect(second).not.toBe(first);
      expect((await states.asideRecord(first!))?.record).toBe('a');
      expect((await states.asideRecord(second!))?.record).toBe('b');
    });
  });
});
