import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it } from 'vitest';
import { createStore, get, keys } from 'idb-keyval';
import { fromSavedState, toSavedState } from '../../../src/app/autosave/autosave.js';
import { clearState, loadState, saveState, stateProblem, type SavedState } from '../../../src/app/autosave/persistence.js';
import { documentObjects, objectsDiff, sameDocument, type EditorDocument } from '../../../src/app/document/document.js';
import { decodeHistory, encodeHistory } from '../../../src/app/document/historyCodec.js';
import { DEFAULT_VIEW } from '../../../src/app/viewStyle/viewSettings.js';

afterEach(() => clearState());

const part = new Uint8Array([9, 8, 7]).buffer;
const scene: EditorDocument = {
  model: { kind: 'builtin', name: 'teapot' },
  objects: [
    { id: 'o1', ref: { kind: 'builtin', name: 'teapot' }, visible: true },
    { id: 'o2', ref: { kind: 'file', name: 'part.stl', bytes: part }, visible: false },
    { id: 'o4', ref: { kind: 'builtin', name: 'sphere', detail: 900 }, visible: true, offset: [2.3, 0, 0] },
  ],
  lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 },
};

describe('a multi-object scene in the document, the autosave and the history', () => {
  it('a document without objects is its one model, shown; objects, visibility and offsets make documents differ', () => {
    const one: EditorDocument = { model: { kind: 'builtin', name: 'box' }, lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 } };
    expect(documentObjects(one)).toEqual([{ id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true }]);
    expect(sameDocument(one, { ...one, objects: [{ id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true }] })).toBe(true);
    const hidden = { ...scene, objects: scene.objects!.map((o) => (o.id === 'o4' ? { ...o, visible: false } : o)) };
    expect(sameDocument(scene, hidden)).toBe(false);
    expect(objectsDiff(scene, hidden)).toEqual({ objects: false, visibility: true });
    const moved = { ...scene, objects: scene.objects!.map((o) => (o.id === 'o4' ? { ...o, offset: [2.4, 0, 0] as const } : o)) };
    expect(objectsDiff(scene, moved)).toEqual({ objects: true, visibility: true });
    expect(objectsDiff(scene, { ...scene, objects: scene.objects!.slice(0, 2) })).toEqual({ objects: true, visibility: true });
  });

  it('saves and restores every object (a file object\'s bytes in a file record), and an old one-model state still loads', async () => {
    const state = toSavedState(scene, DEFAULT_VIEW);
    expect(stateProblem(state)).toBeUndefined();
    await saveState(state);
    const db = createStore('latticework', 'latticework');
    const record = await get('editor-state', db) as { objects: { model: Record<string, unknown> }[] };
    expect(record.objects[1]!.model.bytes).toBeUndefined();
    expect(typeof record.objects[1]!.model.file).toBe('string');
    expect((await keys(db)).filter((k) => String(k).startsWith('file:'))).toHaveLength(1);
    const back = fromSavedState((await loadState())!).doc;
    expect(back.objects!.map((o) => [o.id, o.ref.name, o.visible, o.offset])).toEqual([
      ['o1', 'teapot', true, undefined], ['o2', 'part.stl', false, undefined], ['o4', 'sphere', true, [2.3, 0, 0]],
    ]);
    expect(back.objects![2]!.ref).toEqual({ kind: 'builtin', name: 'sphere', detail: 900 });
    const bytes = (back.objects![1]!.ref as { bytes: ArrayBuffer }).bytes;
    expect(Array.from(new Uint8Array(bytes))).toEqual([9, 8, 7]);
    expect(back.model).toBe(back.objects![0]!.ref);

    // a state from before scenes: no objects, the model alone
    const old: SavedState = { version: 1, model: { kind: 'builtin', name: 'bunny' }, lattice: 'L', settings: {}, subdivision: 0 };
    await saveState(old);
    const oldDoc = fromSavedState((await loadState())!).doc;
    expect(oldDoc.objects).toBeUndefined();
    expect(documentObjects(oldDoc).map((o) => o.ref.name)).toEqual(['bunny']);
  });

  it('refuses a state whose objects are malformed, naming the entry', () => {
    const state = toSavedState(scene, DEFAULT_VIEW);
    expect(stateProblem({ ...state, objects: [] })).toBe('objects is not a non-empty array');
    expect(stateProblem({ ...state, objects: [state.objects![0], state.objects![0]] })).toBe('objects[1].id is not a unique non-empty string');
    expect(stateProblem({ ...state, objects: [{ ...state.objects![0], visible: 'yes' }] })).toBe('objects[0].visible is not a boolean');
    expect(stateProblem({ ...state, objects: [{ ...state.objects![0], offset: [1, Number.NaN, 0] }] })).toBe('objects[0].offset is not three finite numbers');
    expect(stateProblem({ ...state, objects: [{ ...state.objects![0], model: { kind: 'file', name: 'a.obj' } }] })).toBe('objects[0].model.bytes is not an ArrayBuffer');
  });

  it('the stored undo history keeps each step\'s objects', () => {
    const before: EditorDocument = { ...scene, objects: scene.objects!.slice(0, 2) };
    const steps = { done: [{ label: 'Add object', before, after: scene }], undone: [] };
    const decoded = decodeHistory(scene, encodeHistory(scene, steps));
    expect(sameDocument(decoded.done[0]!.before, before)).toBe(true);
    expect(sameDocument(decoded.done[0]!.after, scene)).toBe(true);
  });
});
