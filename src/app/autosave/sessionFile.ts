import { decodeBase64 } from '../../core/wasm/decodeBase64.js';
import { stateProblem, type SavedState } from './persistence.js';

/**
 * A session file: the autosave's SavedState as one self-contained JSON file the user can download and
 * open again (`<model>-session.latticework.json`). Each ArrayBuffer (a model's or an imported file's
 * bytes) is written as `{ "$base64": "..." }`. Pure: no DOM, no IndexedDB.
 *
 *   { "format": "latticework/session", "version": 1, "state": { ...SavedState... } }
 */
export const SESSION_FORMAT = 'latticework/session';
export const SESSION_FILE_VERSION = 1;
export const SESSION_SUFFIX = '.latticework.json';

const BYTES_TAG = '$base64';

/** Whether a file of this name is a session file (tested before the shorter `.json` of lattice files). */
export function isSessionFileName(name: string): boolean {
  return name.toLowerCase().endsWith(SESSION_SUFFIX);
}

/**
 * `<model>-session.latticework.json` for a record (`<model>-<tag>-session...` with a tag; a record
 * without a model name: `unrestored-session...`).
 */
export function sessionFileName(record: unknown, tag?: string): string {
  const model = isRecord(record) && isRecord(record.model) ? record.model : undefined;
  const name = typeof model?.name === 'string' && model.name !== '' ? model.name : 'unrestored';
  const label = model?.kind === 'builtin' ? name : name.replace(/\.[^.]+$/, '');
  // a file name, not a path: no separators or control characters from a stored name
  const safe = label.replace(/[\\/:*?"<>|\u0000-\u001f]/g, '_') || 'unrestored';
  return `${safe}${tag && safe !== tag ? `-${tag}` : ''}-session${SESSION_SUFFIX}`;
}

/**
 * The session file text of `record`: a SavedState, or whatever a stored record holds (a junk record is
 * wrapped as it is, so nothing the browser kept is lost; opening such a file is refused with the reason).
 */
export function encodeSessionFile(record: unknown): string {
  let state: string;
  try {
    state = JSON.stringify(record ?? null, replacer) ?? 'null';
  } catch (error) {
    // a cyclic or otherwise unwritable junk record: keep what its text says
    state = JSON.stringify({ unwritable: String(record), reason: error instanceof Error ? error.message : String(error) });
  }
  return `{"format":${JSON.stringify(SESSION_FORMAT)},"version":${SESSION_FILE_VERSION},"state":${state}}\n`;
}

/** The SavedState in a session file's text; throws one line naming what is wrong. */
export function decodeSessionFile(text: string): SavedState {
  let parsed: unknown;
  try {
    parsed = JSON.parse(text, reviver);
  } catch (error) {
    throw new Error(`not a session file: ${error instanceof Error ? error.message : String(error)}`);
  }
  if (!isRecord(parsed) || parsed.format !== SESSION_FORMAT) throw new Error(`not a session file (no "format": "${SESSION_FORMAT}")`);
  if (parsed.version !== SESSION_FILE_VERSION) {
    throw new Error(`session file version ${JSON.stringify(parsed.version)} is not one this editor reads (${SESSION_FILE_VERSION})`);
  }
  const problem = stateProblem(parsed.state);
  if (problem) throw new Error(`the session in it cannot be restored: ${problem}`);
  return parsed.state as SavedState;
}

function replacer(_key: string, value: unknown): unknown {
  if (isArrayBuffer(value)) return { [BYTES_TAG]: encodeBase64(new Uint8Array(value)) };
  if (ArrayBuffer.isView(value)) return { [BYTES_TAG]: encodeBase64(new Uint8Array(value.buffer, value.byteOffset, value.byteLength)) };
  if (typeof value === 'bigint') return value.toString();
  if (value instanceof Map) return [...value.entries()];
  if (value instanceof Set) return [...value.values()];
  if (typeof Blob !== 'undefined' && value instanceof Blob) return { unread: `a Blob of ${value.size} bytes` };
  return value;
}

function reviver(_key: string, value: unknown): unknown {
  if (!isRecord(value) || typeof value[BYTES_TAG] !== 'string' || Object.keys(value).length !== 1) return value;
  const text = value[BYTES_TAG] as string;
  if (!/^[A-Za-z0-9+/]*={0,2}$/.test(text) || text.length % 4 !== 0) throw new Error(`a "${BYTES_TAG}" value is not base64`);
  return decodeBase64(text).buffer;
}

/** Base64 of `bytes` in slices (String.fromCharCode over a 40 MB array at once would overflow the stack). */
export function encodeBase64(bytes: Uint8Array): string {
  const parts: string[] = [];
  const step = 0x6000; // a multiple of 3: the slices' base64 joins without padding in between
  for (let i = 0; i < bytes.length; i += step) {
    parts.push(btoa(String.fromCharCode(...bytes.subarray(i, i + step))));
  }
  return parts.join('');
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function isArrayBuffer(value: unknown): value is ArrayBuffer {
  return Object.prototype.toString.call(value) === '[object ArrayBuffer]';
}
