import { clear, createStore, delMany, get, getMany, keys, promisifyRequest, set, type UseStore } from 'idb-keyval';
import type { PersistedHistory } from '../document/historyCodec.js';
import { latticesProblem, stackProblem } from '../document/latticesDoc.js';
import type { CameraState } from '../viewport/viewport.js';

/** Everything the editor needs to come back after a reload. */
export interface SavedState {
  version: 1;
  model: { kind: 'builtin'; name: string } | { kind: 'file'; name: string; bytes: ArrayBuffer };
  /** Lattice file text (stringifyLattice). */
  lattice: string;
  settings: Record<string, unknown>;
  subdivision: number;
  /** The undo history as diffs (document/historyCodec.ts); absent in records saved before it existed. */
  history?: PersistedHistory;
  /** Where the camera was. */
  camera?: CameraState;
  /** Imported files kept in the model list. */
  imported?: { name: string; bytes: ArrayBuffer }[];
  /** The timeline's animation file text; absent in states saved before the timeline (still valid). */
  animation?: string;
  /** Per-vertex weights (document/weightsDoc.ts: chunks of Float32Array); absent: none (or saved before them). */
  weights?: unknown;
  /**
   * The scene's objects when it holds more than `model` alone (the first is `model`); absent in states saved
   * before scenes and for a one-object scene.
   */
  objects?: SavedObject[];
  /** Several lattices (document/latticesDoc.ts) and the active one's id; absent: one lattice, as before. */
  lattices?: { id: string; name: string; lattice?: string; animation?: string }[];
  activeLattice?: string;
}

/** One scene object as saved: its id, its model (a file's bytes in a record of their own), shown or not, where. */
export interface SavedObject {
  id: string;
  model: { kind: 'builtin'; name: string; detail?: number } | { kind: 'file'; name: string; bytes: ArrayBuffer };
  visible: boolean;
  offset?: [number, number, number];
  /** The lattice ids it is bound to, in order; absent: the first lattice. */
  stack?: string[];
}

const DB_NAME = 'latticework';
const STORE_NAME = 'latticework';
const STATE_KEY = 'editor-state';
/** Keys of file records: each imported file's bytes, written once and referenced by the state record. */
const FILE_PREFIX = 'file:';
/** Keys of records that could not be restored, kept aside (never overwritten by an autosave): `<prefix><ISO time>`. */
export const ASIDE_PREFIX = 'editor-state-unrestored-';
/** How many aside records are kept (the newest): each may hold its files' bytes, and storage is finite. */
export const ASIDE_KEEP = 3;

/** A stored record that could not be restored, as kept aside: why, and the record as it was stored. */
export interface AsideRecord { reason: string; keptAt: string; record: unknown }

/** What the database holds at start-up: nothing, a state to restore, or a record that cannot be (and why). */
export type StoredState =
  | { state: SavedState; problem?: undefined }
  /** `unreadable`: reading failed (a file record missing, the database refusing), rather than an invalid record. */
  | { state?: undefined; problem: string; unreadable?: boolean }
  | { state?: undefined; problem?: undefined };

// Opened per call: createStore opens IndexedDB immediately, so a module-level store would break imports
// in environments without IndexedDB; idb-keyval keeps this cheap.
function store(): UseStore {
  return createStore(DB_NAME, STORE_NAME);
}

/** A file as the state record holds it: its name and the key of its bytes' own record. */
interface StoredFile { name: string; file: string }

/**
 * The editor's saved state in IndexedDB. The state record is small (lattice, settings, history); each
 * imported file's bytes live in a record of their own, written once when the file first appears and
 * shared by every later save, so an autosave after an edit does not clone a 40 MB file on the main
 * thread again. File records no state refers to are deleted after each save.
 */
export class StateStore {
  /** File bytes already in the database (saved or loaded by this store), by the ArrayBuffer itself. */
  private readonly written = new WeakMap<ArrayBuffer, string>();

  async save(state: SavedState): Promise<void> {
    const problem = stateProblem(state);
    if (problem) throw new TypeError(`refusing to save an invalid editor state: ${problem}`);
    const db = store();
    const model = state.model.kind === 'file'
      ? { kind: 'file' as const, ...(await this.fileRecord(state.model, db)) }
      : state.model;
    const imported = state.imported
      ? await Promise.all(state.imported.map((f) => this.fileRecord(f, db)))
      : undefined;
    const objects = state.objects
      ? await Promise.all(state.objects.map(async (o) => (o.model.kind === 'file' ? { ...o, model: { kind: 'file' as const, ...(await this.fileRecord(o.model, db)) } } : o)))
      : undefined;
    await set(STATE_KEY, { ...state, model, ...(imported ? { imported } : {}), ...(objects ? { objects } : {}) }, db);
    const all = await keys(db);
    // the files of records kept aside stay too: downloading one gives its bytes back
    const aside = await getMany(all.filter(isAsideKey), db);
    const referenced = new Set([model, ...(imported ?? []), ...(objects ?? []).map((o) => o.model), ...aside.flatMap((a) => fileRefsOf(isRecord(a) ? a.record : undefined))]
      .flatMap((f) => (isRecord(f) && typeof f.file === 'string' ? [f.file] : [])));
    const stale = all.filter((k) => typeof k === 'string' && k.startsWith(FILE_PREFIX) && !referenced.has(k));
    if (stale.length > 0) await delMany(stale, db);
  }

  /** The saved state, or undefined when there is none or the stored record is unusable (with a warning). */
  async load(): Promise<SavedState | undefined> {
    const read = await this.read();
    if (read.problem && read.unreadable) console.warn('latticework: could not read the saved editor state', read.problem);
    else if (read.problem) console.warn(`latticework: ignoring the saved editor state (${read.problem})`);
    return read.state;
  }

  /** The stored state, or why the stored record cannot be restored (not an object, unknown version, a missing file...). */
  async read(): Promise<StoredState> {
    let value: unknown;
    try {
      value = await this.resolveFiles(await get(STATE_KEY, store()));
    } catch (error) {
      return { problem: error instanceof Error ? error.message : String(error), unreadable: true };
    }
    if (value === undefined) return {};
    const problem = stateProblem(value);
    return problem ? { problem } : { state: value as SavedState };
  }

  /**
   * Moves the stored state record, as it is stored, to a key of its own (`editor-state-unrestored-<time>`)
   * with `reason`, so no later autosave overwrites it; its file records stay. Only the newest ASIDE_KEEP
   * are kept. Returns the new key, or undefined when there was no record.
   */
  async keepAside(reason: string, now = new Date()): Promise<string | undefined> {
    const db = store();
    const taken = new Set((await keys(db)).filter(isAsideKey));
    let key = `${ASIDE_PREFIX}${now.toISOString()}`;
    for (let n = 2; taken.has(key); n++) key = `${ASIDE_PREFIX}${now.toISOString()}-${n}`;
    // one transaction: the record is never in both places, nor in neither (callbacks, not awaits: the
    // transaction must still be active when the put is made)
    const moved = await db('readwrite', (s) => new Promise<boolean>((resolve, reject) => {
      const read = s.get(STATE_KEY);
      read.onerror = () => reject(read.error);
      read.onsuccess = () => {
        const record: unknown = read.result;
        if (record === undefined) { resolve(false); return; }
        const aside: AsideRecord = { reason, keptAt: now.toISOString(), record };
        s.put(aside, key);
        s.delete(STATE_KEY);
        resolve(promisifyRequest(s.transaction).then(() => true));
      };
    }));
    if (!moved) return undefined;
    const old = [...taken, key].sort().slice(0, -ASIDE_KEEP);
    if (old.length > 0) await delMany(old, db); // their files go with the next save's clean-up
    return key;
  }

  /** The keys of the records kept aside, newest first. */
  async asideKeys(): Promise<string[]> {
    return (await keys(store())).filter(isAsideKey).sort().reverse();
  }

  /** A record kept aside, with the bytes of each file it names that is still stored (a missing one stays a reference). */
  async asideRecord(key: string): Promise<AsideRecord | undefined> {
    const db = store();
    const aside: unknown = await get(key, db);
    if (!isRecord(aside)) return undefined;
    const record = isRecord(aside.record) ? await this.resolveFiles(aside.record, false) : aside.record;
    return { reason: String(aside.reason), keptAt: String(aside.keptAt), record };
  }

  async clear(): Promise<void> {
    await clear(store());
  }

  private async fileRecord(file: { name: string; bytes: ArrayBuffer }, db: UseStore): Promise<StoredFile> {
    let key = this.written.get(file.bytes);
    if (!key) {
      key = `${FILE_PREFIX}${randomId()}`;
      // a Blob is stored by reference: IndexedDB does not serialise its bytes on this thread
      await set(key, typeof Blob === 'undefined' ? file.bytes : new Blob([file.bytes]), db);
      this.written.set(file.bytes, key);
    }
    return { name: file.name, file: key };
  }

  /**
   * The stored record with its file references replaced by the bytes (records from before them pass as
   * they are). A missing file throws, or with `strict` false stays a reference.
   */
  private async resolveFiles(record: unknown, strict = true): Promise<unknown> {
    if (!isRecord(record)) return record;
    const db = store();
    const bytesOf = async (f: unknown): Promise<unknown> => {
      if (!isRecord(f) || typeof f.file !== 'string') return f;
      const stored: unknown = await get(f.file, db);
      const bytes = isArrayBuffer(stored) ? stored
        : stored instanceof Blob || Object.prototype.toString.call(stored) === '[object Blob]' ? await (stored as Blob).arrayBuffer()
        : undefined;
      if (!bytes && !strict) return f;
      if (!bytes) throw new Error(`the saved file '${String(f.name)}' is missing from the database`);
      this.written.set(bytes, f.file);
      const { file: _key, ...rest } = f;
      return { ...rest, bytes };
    };
    const model = await bytesOf(record.model);
    const imported = Array.isArray(record.imported) ? await Promise.all(record.imported.map(bytesOf)) : record.imported;
    const objects = Array.isArray(record.objects)
      ? await Promise.all(record.objects.map(async (o: unknown) => (isRecord(o) ? { ...o, model: await bytesOf(o.model) } : o)))
      : record.objects;
    return { ...record, model, ...(imported !== undefined ? { imported } : {}), ...(objects !== undefined ? { objects } : {}) };
  }
}

function isAsideKey(key: IDBValidKey): key is string {
  return typeof key === 'string' && key.startsWith(ASIDE_PREFIX);
}

/** The file entries (model, imported) a stored record names. */
function fileRefsOf(record: unknown): unknown[] {
  if (!isRecord(record)) return [];
  const objects = Array.isArray(record.objects) ? record.objects.map((o: unknown) => (isRecord(o) ? o.model : undefined)) : [];
  return [record.model, ...(Array.isArray(record.imported) ? record.imported : []), ...objects];
}

function randomId(): string {
  return typeof crypto !== 'undefined' && typeof crypto.randomUUID === 'function'
    ? crypto.randomUUID()
    : `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
}

/** One-off saves and loads (each with a fresh StateStore: its file records are written anew). */
export function saveState(state: SavedState): Promise<void> {
  return new StateStore().save(state);
}

export function loadState(): Promise<SavedState | undefined> {
  return new StateStore().load();
}

export function clearState(): Promise<void> {
  return new StateStore().clear();
}

/** Why `value` is not a SavedState, or undefined when it is one. */
export function stateProblem(value: unknown): string | undefined {
  if (!isRecord(value)) return 'not an object';
  if (value.version !== 1) return `unknown version ${JSON.stringify(value.version)}`;
  const modelProblem = savedModelProblem(value.model, 'model');
  if (modelProblem) return modelProblem;
  if (value.objects !== undefined) {
    if (!Array.isArray(value.objects) || value.objects.length === 0) return 'objects is not a non-empty array';
    const ids = new Set<string>();
    for (const [i, o] of value.objects.entries()) {
      if (!isRecord(o)) return `objects[${i}] is not an object`;
      if (typeof o.id !== 'string' || o.id === '' || ids.has(o.id)) return `objects[${i}].id is not a unique non-empty string`;
      ids.add(o.id);
      const problem = savedModelProblem(o.model, `objects[${i}].model`);
      if (problem) return problem;
      if (typeof o.visible !== 'boolean') return `objects[${i}].visible is not a boolean`;
      const off = o.offset;
      if (off !== undefined && !(Array.isArray(off) && off.length === 3 && off.every((v) => typeof v === 'number' && Number.isFinite(v)))) {
        return `objects[${i}].offset is not three finite numbers`;
      }
      const stack = stackProblem(o.stack, `objects[${i}]`);
      if (stack) return stack;
    }
  }
  if (typeof value.lattice !== 'string') return 'lattice is not a string';
  if (value.lattices !== undefined) { const problem = latticesProblem(value.lattices); if (problem) return problem; }
  if (value.activeLattice !== undefined && typeof value.activeLattice !== 'string') return 'activeLattice is not a string';
  if (value.animation !== undefined && typeof value.animation !== 'string') return 'animation is not a string';
  if (!isRecord(value.settings)) return 'settings is not an object';
  const sub = value.subdivision;
  if (typeof sub !== 'number' || !Number.isInteger(sub) || sub < 0 || sub > 3) return `subdivision ${String(sub)} is not 0..3`;
  // the optional parts are checked in depth where they are read (a bad history only loses the history)
  if (value.history !== undefined && !isRecord(value.history)) return 'history is not an object';
  if (value.camera !== undefined && !isRecord(value.camera)) return 'camera is not an object';
  if (value.imported !== undefined && !Array.isArray(value.imported)) return 'imported is not an array';
  return undefined;
}

/** Why a saved model (the state's or an object's, named `where`) is not one, or undefined. */
function savedModelProblem(model: unknown, where: string): string | undefined {
  if (!isRecord(model)) return `${where} is missing`;
  if (typeof model.name !== 'string' || model.name === '') return `${where}.name is not a non-empty string`;
  if (model.kind === 'file') {
    if (!isArrayBuffer(model.bytes)) return `${where}.bytes is not an ArrayBuffer`;
  } else if (model.kind !== 'builtin') {
    return `${where}.kind ${JSON.stringify(model.kind)} is neither 'builtin' nor 'file'`;
  }
  return undefined;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

// instanceof fails across realms (structured clones from another global), so check the tag.
function isArrayBuffer(value: unknown): value is ArrayBuffer {
  return Object.prototype.toString.call(value) === '[object ArrayBuffer]';
}
