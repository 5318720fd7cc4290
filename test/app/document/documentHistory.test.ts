import { describe, expect, it } from 'vitest';
import { DocumentHistory, type DocumentHost } from '../../../src/app/document/documentHistory.js';
import type { EditorDocument } from '../../../src/app/document/document.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

const MODEL = { kind: 'builtin', name: 'teapot' } as const;
const doc = (lattice: string): EditorDocument => ({ model: MODEL, lattice, subdivision: 0, fit: { oriented: false, padding: 0.05 } });

/** A scene that shows one document at a time; `failNext` makes the next show reject. */
function fakeScene() {
  const log: string[] = [];
  const scene = { shown: doc('L0'), busy: false, failNext: false };
  const host: DocumentHost = {
    capture: () => scene.shown,
    show: async (d) => {
      if (scene.failNext) { scene.failNext = false; throw new Error('no memory'); }
      scene.shown = d;
    },
    busy: () => scene.busy,
  };
  const events = createEditorEvents();
  events.on('status', (t) => log.push(`status ${t}`));
  events.on('error', (t) => log.push(`error ${t}`));
  events.on('committed', () => log.push('committed'));
  events.on('changed', () => log.push('changed'));
  return { scene, host, log, events };
}

describe('DocumentHistory', () => {
  it('commits one step per change, none for no change, and walks them both ways', async () => {
    const { scene, host, log, events } = fakeScene();
    const h = new DocumentHistory(host, events);
    h.adopt();
    scene.shown = doc('L1');
    h.commit('Move points');
    h.commit('Nothing moved');
    scene.shown = doc('L2');
    h.commit('Basis');
    expect(h.history.undoLabel).toBe('Basis');
    await h.step('undo');
    expect(scene.shown.lattice).toBe('L1');
    await h.step('undo');
    expect(scene.shown.lattice).toBe('L0');
    await h.step('undo'); // nothing left: no-op
    expect(scene.shown.lattice).toBe('L0');
    await h.step('redo');
    expect(scene.shown.lattice).toBe('L1');
    expect(log.filter((l) => l.startsWith('status'))).toEqual(['status Undo: Basis', 'status Undo: Move points', 'status Redo: Move points']);
    expect(h.history.redoLabel).toBe('Basis');
  });

  it('a failed step is put back, so the history still matches the scene', async () => {
    const { scene, host, log, events } = fakeScene();
    const h = new DocumentHistory(host, events);
    h.adopt();
    scene.shown = doc('L1');
    h.commit('Switch model');
    scene.failNext = true;
    await h.step('undo');
    expect(scene.shown.lattice).toBe('L1');
    expect(h.history.undoLabel).toBe('Switch model');
    expect(h.history.canRedo).toBe(false);
    expect(log).toContain('error Undo failed: no memory');
    await h.step('undo');
    scene.failNext = true;
    await h.step('redo');
    expect(scene.shown.lattice).toBe('L0');
    expect(h.history.redoLabel).toBe('Switch model');
    expect(log).toContain('error Redo failed: no memory');
  });

  it('waits for a drag to end, and restart forgets the history', async () => {
    const { scene, host, events } = fakeScene();
    const h = new DocumentHistory(host, events);
    h.adopt();
    scene.shown = doc('L1');
    h.commit('Move points');
    scene.busy = true;
    await h.step('undo');
    expect(scene.shown.lattice).toBe('L1');
    scene.busy = false;
    h.restart();
    expect(h.history.canUndo).toBe(false);
    expect(h.doc?.lattice).toBe('L1');
  });
});

describe('DocumentHistory persisted()/restorePersisted()', () => {
  it('a history written and read back over the same document undoes to the same states', async () => {
    const { DocumentHistory } = await import('../../../src/app/document/documentHistory.js');
    let scene = { model: { kind: 'builtin' as const, name: 'teapot' }, lattice: 'a\nb\nc\n', subdivision: 0, fit: { oriented: false, padding: 0.05 } };
    const host = {
      capture: () => scene, show: async (d: typeof scene) => { scene = d; }, busy: () => false,
    };
    const events = createEditorEvents();
    const a = new DocumentHistory(host, events);
    a.adopt();
    scene = { ...scene, lattice: 'a\nB\nc\n' };
    a.commit('one');
    scene = { ...scene, lattice: 'a\nB\nC\n' };
    a.commit('two');
    const saved = JSON.parse(JSON.stringify(a.persisted()));
    const b = new DocumentHistory(host, events);
    b.adopt();
    b.restorePersisted(saved);
    expect(b.history.undoLabel).toBe('two');
    await b.step('undo');
    expect(scene.lattice).toBe('a\nB\nc\n');
    await b.step('undo');
    expect(scene.lattice).toBe('a\nb\nc\n');
    await b.step('redo');
    expect(scene.lattice).toBe('a\nB\nc\n');
  });
});
