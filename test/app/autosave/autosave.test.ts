import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

const saved: unknown[] = [];
vi.mock('../../../src/app/autosave/persistence.js', () => ({
  StateStore: class {
    async save(s: unknown) { saved.push(s); }
    async load() { return saved.at(-1); }
    async clear() { saved.length = 0; }
  },
}));

const { Autosave, toSavedState } = await import('../../../src/app/autosave/autosave.js');
const { DEFAULT_VIEW } = await import('../../../src/app/viewStyle/viewSettings.js');

describe('Autosave', () => {
  beforeEach(() => { vi.useFakeTimers(); saved.length = 0; });
  afterEach(() => { vi.useRealTimers(); });

  it('saves once, ~300 ms after the last of a burst of changes', async () => {
    let n = 0;
    const a = new Autosave(() => toSavedState({
      model: { kind: 'file', name: 'x.obj', bytes: new ArrayBuffer(4) }, lattice: `L${++n}`, subdivision: 0,
      fit: { oriented: false, padding: 0.05 },
    }, DEFAULT_VIEW));
    a.schedule();
    vi.advanceTimersByTime(200);
    a.schedule();
    vi.advanceTimersByTime(200);
    expect(saved).toHaveLength(0);
    vi.advanceTimersByTime(150);
    await a.pending;
    expect(saved).toHaveLength(1);
    const s = saved[0] as ReturnType<typeof toSavedState>;
    expect(s.model.kind).toBe('file');
    expect(s.lattice).toBe('L1');
    a.schedule();
    a.cancel();
    vi.advanceTimersByTime(1000);
    expect(saved).toHaveLength(1);
  });
});

describe('SavedState extras', () => {
  it('history, camera and the imported-model list survive toSavedState -> fromSavedState (and stateProblem)', async () => {
    const { fromSavedState } = await import('../../../src/app/autosave/autosave.js');
    const { stateProblem } = await vi.importActual<typeof import('../../../src/app/autosave/persistence.js')>('../../../src/app/autosave/persistence.js');
    const bytes = new ArrayBuffer(8);
    const doc = { model: { kind: 'file' as const, name: 'scene.glb', bytes }, lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 } };
    const camera = { projection: 'perspective' as const, position: [1, 2, 3] as [number, number, number], target: [0, 0.5, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number], zoom: 1 };
    const history = { version: 1 as const, done: [], undone: [] };
    const state = toSavedState(doc, DEFAULT_VIEW, { history, camera, imported: [{ name: 'scene.glb', bytes }] });
    expect(stateProblem(state)).toBeUndefined();
    const back = fromSavedState(state);
    expect(back.camera).toEqual(camera);
    expect(back.history).toEqual(history);
    expect(back.imported?.[0]?.bytes).toBe(bytes);
    expect(stateProblem({ ...state, history: 'x' })).toMatch(/history/);
  });
});

describe('saved documents with the timeline', async () => {
  const { fromSavedState } = await import('../../../src/app/autosave/autosave.js');
  const { stateProblem } = await vi.importActual<typeof import('../../../src/app/autosave/persistence.js')>('../../../src/app/autosave/persistence.js');
  const doc = { model: { kind: 'builtin' as const, name: 'teapot' }, lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 } };

  it('carries the animation text both ways; an autosave from before the timeline loads without one', () => {
    const state = toSavedState({ ...doc, animation: 'A' }, DEFAULT_VIEW);
    expect(state.animation).toBe('A');
    expect(fromSavedState(state).doc.animation).toBe('A');
    const old = toSavedState(doc, DEFAULT_VIEW);
    expect('animation' in old).toBe(false);
    expect(stateProblem(old)).toBeUndefined();
    expect(fromSavedState(old).doc.animation).toBeUndefined();
    expect(stateProblem({ ...old, animation: 3 })).toMatch(/animation/);
  });
});

describe('tool settings in the saved state', () => {
  const doc = {
    model: { kind: 'builtin' as const, name: 'teapot' }, lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 },
  };
  it('ride in settings.tools and come back; a state without them restores none (the defaults stay)', async () => {
    const { fromSavedState } = await import('../../../src/app/autosave/autosave.js');
    const tools = {
      transform: { proportional: true, falloff: 'sphere' as const, radius: 0.4, pivot: 'individual' as const, orientation: 'local' as const },
      cursor: [1, 2, 3] as [number, number, number], gizmoMode: 'rotate' as const,
    };
    const state = toSavedState(doc, DEFAULT_VIEW, { tools });
    expect(state.settings.tools).toEqual(tools);
    expect(fromSavedState(structuredClone(state)).tools).toEqual(tools);
    expect(fromSavedState(toSavedState(doc, DEFAULT_VIEW)).tools).toBeUndefined();
    // a bad value never breaks the load: the document still comes back, the bad field defaults
    const broken = { ...state, settings: { ...state.settings, tools: { transform: { pivot: 42 }, gizmoMode: 'rotate' } } };
    const back = fromSavedState(broken);
    expect(back.doc.lattice).toBe('L');
    expect(back.tools?.transform.pivot).toBe('median');
    expect(back.tools?.gizmoMode).toBe('rotate');
  });
});
