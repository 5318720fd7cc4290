import { clearState, loadState, saveState, type SavedState } from './assets/persistence.js';
import { DEFAULT_FIT, type EditorDocument, type ModelRef } from './document/document.js';
import type { ViewSettings } from './viewStyle/viewSettings.js';

/** Turns the document + view settings into the colleague's SavedState shape. */
export function toSavedState(doc: EditorDocument, view: ViewSettings): SavedState {
  const model: SavedState['model'] = doc.model.kind === 'builtin'
    ? { kind: 'builtin', name: doc.model.name }
    : { kind: 'file', name: doc.model.name, bytes: doc.model.bytes };
  return {
    version: 1,
    model,
    lattice: doc.lattice,
    settings: { view: { ...view }, fit: { ...doc.fit }, detail: doc.model.kind === 'builtin' ? doc.model.detail ?? 0 : 0 },
    subdivision: doc.subdivision,
    ...(doc.animation !== undefined ? { animation: doc.animation } : {}),
  };
}

/** The inverse of toSavedState (tolerant of missing settings). */
export function fromSavedState(state: SavedState): { doc: EditorDocument; view: Partial<ViewSettings> } {
  const s = state.settings ?? {};
  const fitIn = (s.fit ?? {}) as Partial<EditorDocument['fit']>;
  const detail = typeof s.detail === 'number' && s.detail > 0 ? s.detail : undefined;
  const model: ModelRef = state.model.kind === 'builtin'
    ? (detail ? { kind: 'builtin', name: state.model.name, detail } : { kind: 'builtin', name: state.model.name })
    : { kind: 'file', name: state.model.name, bytes: state.model.bytes };
  return {
    doc: {
      model,
      lattice: state.lattice,
      subdivision: Number.isInteger(state.subdivision) ? state.subdivision : 0,
      fit: {
        oriented: typeof fitIn.oriented === 'boolean' ? fitIn.oriented : DEFAULT_FIT.oriented,
        padding: typeof fitIn.padding === 'number' ? fitIn.padding : DEFAULT_FIT.padding,
      },
      // saved before the timeline existed: no animation
      ...(typeof state.animation === 'string' ? { animation: state.animation } : {}),
    },
    view: (typeof s.view === 'object' && s.view !== null ? s.view : {}) as Partial<ViewSettings>,
  };
}

/** Debounced autosave (~300 ms after the last change). Failures are reported once, never thrown. */
export class Autosave {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private warned = false;
  private readonly get: () => SavedState | null;
  readonly delay: number;
  enabled = true;
  /** Resolves when the last scheduled save finished (tests, "New"). */
  pending: Promise<void> = Promise.resolve();

  constructor(get: () => SavedState | null, delay = 300) {
    this.get = get;
    this.delay = delay;
  }

  schedule(): void {
    if (!this.enabled) return;
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = undefined;
      this.pending = this.saveNow();
    }, this.delay);
  }

  async saveNow(): Promise<void> {
    const state = this.get();
    if (!state) return;
    try {
      await saveState(state);
    } catch (error) {
      if (!this.warned) console.warn('latticework: autosave failed', error);
      this.warned = true;
    }
  }

  cancel(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
  }

  static load(): Promise<SavedState | undefined> {
    return loadState().catch(() => undefined);
  }

  static clear(): Promise<void> {
    return clearState().catch(() => undefined);
  }
}
