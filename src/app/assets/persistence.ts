import { clear, createStore, get, set, type UseStore } from 'idb-keyval';
import type { PersistedHistory } from '../document/historyCodec.js';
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
}

const DB_NAME = 'latticework';
const STORE_NAME = 'latticework';
const STATE_KEY = 'editor-state';

// Opened per call: createStore opens IndexedDB immediately, so a module-level store would break imports
// in environments without IndexedDB; idb-keyval keeps this cheap.
function store(): UseStore {
  return createStore(DB_NAME, STORE_NAME);
}

export async function saveState(state: SavedState): Promise<void> {
  const problem = stateProblem(state);
  if (problem) throw new TypeError(`refusing to save an invalid editor state: ${problem}`);
  await set(STATE_KEY, state, store());
}

/** The saved state, or undefined when there is none or the stored record is unusable (with a warning). */
export async function loadState(): Promise<SavedState | undefined> {
  let value: unknown;
  try {
    value = await get(STATE_KEY, store());
  } catch (error) {
    console.warn('latticework: could not read the saved editor state', error);
    return undefined;
  }
  if (value === undefined) return undefined;
  const problem = stateProblem(value);
  if (problem) {
    console.warn(`latticework: ignoring the saved editor state (${problem})`);
    return undefined;
  }
  return value as SavedState;
}

export async function clearState(): Promise<void> {
  await clear(store());
}

/** Why `value` is not a SavedState, or undefined when it is one. */
export function stateProblem(value: unknown): string | undefined {
  if (!isRecord(value)) return 'not an object';
  if (value.version !== 1) return `unknown version ${JSON.stringify(value.version)}`;
  const model = value.model;
  if (!isRecord(model)) return 'model is missing';
  if (typeof model.name !== 'string' || model.name === '') return 'model.name is not a non-empty string';
  if (model.kind === 'file') {
    if (!isArrayBuffer(model.bytes)) return 'model.bytes is not an ArrayBuffer';
  } else if (model.kind !== 'builtin') {
    return `model.kind ${JSON.stringify(model.kind)} is neither 'builtin' nor 'file'`;
  }
  if (typeof value.lattice !== 'string') return 'lattice is not a string';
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

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

// instanceof fails across realms (structured clones from another global), so check the tag.
function isArrayBuffer(value: unknown): value is ArrayBuffer {
  return Object.prototype.toString.call(value) === '[object ArrayBuffer]';
}
