import { StateStore, type SavedState } from './persistence.js';
import { DEFAULT_FIT, type EditorDocument, type ModelRef } from '../document/document.js';
import type { PersistedHistory } from '../document/historyCodec.js';
import type { ImportedModel } from '../document/importedModels.js';
import { toolSettingsFrom, toolSettingsRecord, type ToolSettings } from '../tools/toolSettings.js';
import type { CameraState } from '../viewport/viewport.js';
import type { ViewSettings } from '../viewStyle/viewSettings.js';

/**
 * What is saved beside the document: the undo history (as diffs), the camera, the imported-model list,
 * the tool settings (proportional editing, pivot, 3D cursor, gizmo axes and mode; not undo steps).
 */
export interface SavedExtras {
  history?: PersistedHistory;
  camera?: CameraState;
  imported?: readonly ImportedModel[];
  tools?: ToolSettings;
}

/** Turns the document + view settings (+ extras) into the colleague's SavedState shape. */
export function toSavedState(doc: EditorDocument, view: ViewSettings, extras: SavedExtras = {}): SavedState {
  const model: SavedState['model'] = doc.model.kind === 'builtin'
    ? { kind: 'builtin', name: doc.model.name }
    : { kind: 'file', name: doc.model.name, bytes: doc.model.bytes };
  return {
    version: 1,
    model,
    lattice: doc.lattice,
    settings: {
      view: { ...view }, fit: { ...doc.fit }, detail: doc.model.kind === 'builtin' ? doc.model.detail ?? 0 : 0,
      // surface-tool pins ride in settings so older saved states (without them) load unchanged
      ...(doc.pins && doc.pins.length > 0 ? { pins: [...doc.pins] } : {}),
      ...(doc.locks ? { locks: doc.locks } : {}),
      // tool settings ride in settings too: older saved states lack them and load with the defaults
      ...(extras.tools ? { tools: toolSettingsRecord(extras.tools) } : {}),
    },
    subdivision: doc.subdivision,
    ...(extras.history ? { history: extras.history } : {}),
    ...(extras.camera ? { camera: { ...extras.camera } } : {}),
    ...(extras.imported ? { imported: extras.imported.map((m) => ({ name: m.name, bytes: m.bytes })) } : {}),
    ...(doc.animation !== undefined ? { animation: doc.animation } : {}),
  };
}

/** The inverse of toSavedState (tolerant of missing settings). */
export function fromSavedState(state: SavedState): { doc: EditorDocument; view: Partial<ViewSettings> } & SavedExtras {
  const s = state.settings ?? {};
  const fitIn = (s.fit ?? {}) as Partial<EditorDocument['fit']>;
  const detail = typeof s.detail === 'number' && s.detail > 0 ? s.detail : undefined;
  const model: ModelRef = state.model.kind === 'builtin'
    ? (detail ? { kind: 'builtin', name: state.model.name, detail } : { kind: 'builtin', name: state.model.name })
    : { kind: 'file', name: state.model.name, bytes: state.model.bytes };
  const pins = Array.isArray(s.pins) && s.pins.every((v) => typeof v === 'number' && Number.isFinite(v)) && s.pins.length % 3 === 0
    ? { pins: s.pins as number[] } : {};
  return {
    doc: {
      ...pins,
      model,
      lattice: state.lattice,
      subdivision: Number.isInteger(state.subdivision) ? state.subdivision : 0,
      fit: {
        oriented: typeof fitIn.oriented === 'boolean' ? fitIn.oriented : DEFAULT_FIT.oriented,
        padding: typeof fitIn.padding === 'number' ? fitIn.padding : DEFAULT_FIT.padding,
      },
      ...(typeof s.locks === 'string' && s.locks ? { locks: s.locks } : {}),
      // saved before the timeline existed: no animation
      ...(typeof state.animation === 'string' ? { animation: state.animation } : {}),
    },
    view: (typeof s.view === 'object' && s.view !== null ? s.view : {}) as Partial<ViewSettings>,
    ...(state.history ? { history: state.history } : {}),
    ...(state.camera ? { camera: state.camera } : {}),
    ...(state.imported ? { imported: state.imported } : {}),
    // validated field by field: a bad value falls back to its default, never breaks the load
    ...(s.tools !== undefined ? { tools: toolSettingsFrom(s.tools) } : {}),
  };
}

/** Debounced autosave (~300 ms after the last change). Failures are reported once, never thrown. */
export class Autosave {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private warned = false;
  private readonly get: () => SavedState | null;
  /** Imported files' bytes are written once, not with every save (persistence.ts). */
  private readonly states = new StateStore();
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
      await this.states.save(state);
    } catch (error) {
      if (!this.warned) console.warn('latticework: autosave failed', error);
      this.warned = true;
    }
  }

  cancel(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
  }

  /** The saved state (undefined when none or unusable); its file bytes count as already written. */
  load(): Promise<SavedState | undefined> {
    return this.states.load().catch(() => undefined);
  }

  clear(): Promise<void> {
    return this.states.clear().catch(() => undefined);
  }
}
