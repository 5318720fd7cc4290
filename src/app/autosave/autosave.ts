import { StateStore, type SavedObject, type SavedState } from './persistence.js';
import { DEFAULT_FIT, type EditorDocument, type ModelRef, type SceneObjectEntry } from '../document/document.js';
import type { PersistedHistory } from '../document/historyCodec.js';
import { weightsFromRecord } from '../document/weightsDoc.js';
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
    ...(doc.weights ? { weights: doc.weights } : {}),
    ...(doc.objects ? { objects: doc.objects.map(savedObject) } : {}),
    ...(doc.lattices ? { lattices: doc.lattices.map((l) => ({ ...l })) } : {}),
    ...(doc.activeLattice !== undefined ? { activeLattice: doc.activeLattice } : {}),
  };
}

function savedObject(o: SceneObjectEntry): SavedObject {
  const model: SavedObject['model'] = o.ref.kind === 'builtin'
    ? { kind: 'builtin', name: o.ref.name, ...(o.ref.detail ? { detail: o.ref.detail } : {}) }
    : { kind: 'file', name: o.ref.name, bytes: o.ref.bytes };
  return { id: o.id, model, visible: o.visible, ...(o.offset ? { offset: [...o.offset] as [number, number, number] } : {}), ...(o.stack ? { stack: [...o.stack] } : {}) };
}

function objectEntry(o: SavedObject): SceneObjectEntry {
  const m = o.model;
  const ref: ModelRef = m.kind === 'file' ? { kind: 'file', name: m.name, bytes: m.bytes }
    : typeof m.detail === 'number' && m.detail > 0 ? { kind: 'builtin', name: m.name, detail: m.detail } : { kind: 'builtin', name: m.name };
  return { id: o.id, ref, visible: o.visible, ...(o.offset ? { offset: [...o.offset] as [number, number, number] } : {}), ...(o.stack ? { stack: [...o.stack] } : {}) };
}

/** The inverse of toSavedState (tolerant of missing settings). */
export function fromSavedState(state: SavedState): { doc: EditorDocument; view: Partial<ViewSettings> } & SavedExtras {
  const s = state.settings ?? {};
  const fitIn = (s.fit ?? {}) as Partial<EditorDocument['fit']>;
  const detail = typeof s.detail === 'number' && s.detail > 0 ? s.detail : undefined;
  const model: ModelRef = state.model.kind === 'builtin'
    ? (detail ? { kind: 'builtin', name: state.model.name, detail } : { kind: 'builtin', name: state.model.name })
    : { kind: 'file', name: state.model.name, bytes: state.model.bytes };
  const weights = weightsFromRecord(state.weights);
  const objects = state.objects && state.objects.length > 0 ? state.objects.map(objectEntry) : undefined;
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
      ...(weights ? { weights } : {}),
      // saved before scenes, or a one-object scene: the model alone (objects[0] is the model)
      ...(objects ? { objects, model: objects[0]!.ref } : {}),
      // saved before several lattices: one lattice, every object bound to it
      ...(state.lattices ? { lattices: state.lattices.map((l) => ({ ...l })) } : {}),
      ...(typeof state.activeLattice === 'string' ? { activeLattice: state.activeLattice } : {}),
    },
    view: (typeof s.view === 'object' && s.view !== null ? s.view : {}) as Partial<ViewSettings>,
    ...(state.history ? { history: state.history } : {}),
    ...(state.camera ? { camera: state.camera } : {}),
    ...(state.imported ? { imported: state.imported } : {}),
    // validated field by field: a bad value falls back to its default, never breaks the load
    ...(s.tools !== undefined ? { tools: toolSettingsFrom(s.tools) } : {}),
  };
}

/**
 * Where the autosave tells the person how it goes (a capability: main.ts gives it the page's notices).
 * `failed` after every failed save (`since`: the last save that worked, or when the page opened);
 * `recovered` after the first save that works again.
 */
export interface AutosaveReport {
  failed(cause: string, since: Date): void;
  recovered(): void;
}

/** A restore at start-up: the state to restore, or the record that could not be (kept aside under `key`). */
export interface RestoreOutcome {
  state?: SavedState;
  unrestorable?: { reason: string; key?: string };
}

/** Why a save failed, for the person: the storage-full case in words, with the browser's name for it. */
export function saveFailureText(error: unknown): string {
  const name = typeof error === 'object' && error !== null && typeof (error as { name?: unknown }).name === 'string' ? (error as { name: string }).name : '';
  if (name === 'QuotaExceededError') return "the browser's storage is full (QuotaExceededError)";
  const message = error instanceof Error || (typeof error === 'object' && error !== null && 'message' in error) ? String((error as { message: unknown }).message) : String(error);
  return name && name !== 'Error' && !message.includes(name) ? `${message} (${name})` : message;
}

/**
 * Debounced autosave (~300 ms after the last change). A failed save is never thrown: it goes to the
 * report (and the console) every time until a save works again. From `restore()` until `restored()`
 * nothing is saved, so a stored record that does not load can still be kept aside before anything
 * overwrites it.
 */
export class Autosave {
  private timer: ReturnType<typeof setTimeout> | undefined;
  private failing = false;
  private held = false;
  private heldChange = false;
  private lastSaved: Date;
  private readonly get: () => SavedState | null;
  private readonly report: AutosaveReport | undefined;
  /** Imported files' bytes are written once, not with every save (persistence.ts). */
  readonly states = new StateStore();
  readonly delay: number;
  enabled = true;
  /** Resolves when the last scheduled save finished (tests, "New"). */
  pending: Promise<void> = Promise.resolve();

  constructor(get: () => SavedState | null, delay = 300, report?: AutosaveReport, now = new Date()) {
    this.get = get;
    this.delay = delay;
    this.report = report;
    this.lastSaved = now;
  }

  schedule(): void {
    if (!this.enabled) return;
    if (this.held) { this.heldChange = true; return; }
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = undefined;
      this.pending = this.saveNow();
    }, this.delay);
  }

  async saveNow(): Promise<void> {
    if (!this.enabled) return;
    if (this.held) { this.heldChange = true; return; }
    const state = this.get();
    if (!state) return;
    try {
      await this.states.save(state);
    } catch (error) {
      if (!this.failing) console.warn('latticework: autosave failed', error);
      this.failing = true;
      this.report?.failed(saveFailureText(error), this.lastSaved);
      return;
    }
    this.lastSaved = new Date();
    if (this.failing) {
      this.failing = false;
      this.report?.recovered();
    }
  }

  cancel(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
  }

  /**
   * The stored state to restore at start-up; a record that cannot be restored is kept aside (never
   * overwritten). Saving waits until `restored()`.
   */
  async restore(): Promise<RestoreOutcome> {
    this.held = true;
    const read = await this.states.read().catch((error: unknown) => ({ problem: saveFailureText(error), state: undefined }));
    if (read.state) return { state: read.state };
    if (!read.problem) return {};
    console.warn(`latticework: the saved editor state cannot be restored (${read.problem})`);
    return { unrestorable: { reason: read.problem, key: await this.keepAside(read.problem) } };
  }

  /** Start-up is over; `failure`: the restored state did not load (it is kept aside first). Returns its key. */
  async restored(failure?: string): Promise<string | undefined> {
    const key = failure ? await this.keepAside(failure) : undefined;
    this.held = false;
    if (this.heldChange) { this.heldChange = false; this.schedule(); }
    return key;
  }

  /** The stored record moved aside with `reason` (undefined when nothing could be moved). */
  private keepAside(reason: string): Promise<string | undefined> {
    return this.states.keepAside(reason).catch((error: unknown) => {
      console.warn('latticework: could not keep the saved editor state aside', error);
      return undefined;
    });
  }

  /** The saved state (undefined when none or unusable); its file bytes count as already written. */
  load(): Promise<SavedState | undefined> {
    return this.states.load().catch(() => undefined);
  }

  clear(): Promise<void> {
    return this.states.clear().catch(() => undefined);
  }
}
