import { describe, expect, it } from 'vitest';
import type { SavedState } from '../../../src/app/autosave/persistence.js';
import { decodeSessionFile, encodeBase64, encodeSessionFile, isSessionFileName, sessionFileName } from '../../../src/app/autosave/sessionFile.js';

const bytes = (...v: number[]) => new Uint8Array(v).buffer;
const builtin: SavedState = {
  version: 1, model: { kind: 'builtin', name: 'teapot' }, lattice: '{"format":"latticework/lattice"}',
  settings: { view: { wireframe: true }, pins: [0.1, 0.2, 0.3] }, subdivision: 2, animation: 'A',
  camera: { projection: 'perspective', position: [1, 2, 3], target: [0, 0, 0], up: [0, 1, 0], zoom: 1 },
};

describe('session files', () => {
  it('round-trip a built-in model state exactly', () => {
    const text = encodeSessionFile(builtin);
    expect(JSON.parse(text)).toMatchObject({ format: 'latticework/session', version: 1 });
    expect(decodeSessionFile(text)).toEqual(builtin);
  });

  it('round-trip an imported model and the model list with their bytes (every byte value)', () => {
    const all = new Uint8Array(256 * 3 + 1).map((_, i) => (i * 7) % 256);
    const state: SavedState = {
      ...builtin, model: { kind: 'file', name: 'part.stl', bytes: all.buffer },
      imported: [{ name: 'part.stl', bytes: all.buffer }, { name: 'empty.obj', bytes: bytes() }, { name: 'two.ply', bytes: bytes(250, 1) }],
    };
    const back = decodeSessionFile(encodeSessionFile(state));
    expect(back.model.kind).toBe('file');
    expect(Array.from(new Uint8Array((back.model as { bytes: ArrayBuffer }).bytes))).toEqual(Array.from(all));
    expect(back.imported!.map((f) => [f.name, Array.from(new Uint8Array(f.bytes))]))
      .toEqual([['part.stl', Array.from(all)], ['empty.obj', []], ['two.ply', [250, 1]]]);
    expect(Object.prototype.toString.call(back.imported![0].bytes)).toBe('[object ArrayBuffer]');
  });

  it('base64 in slices agrees with Node across slice edges', () => {
    for (const n of [0, 1, 2, 3, 0x6000 - 1, 0x6000, 0x6000 + 1, 3 * 0x6000 + 2]) {
      const b = new Uint8Array(n).map((_, i) => (i * 31 + 5) % 256);
      expect(encodeBase64(b)).toBe(Buffer.from(b).toString('base64'));
    }
  });

  it.each([
    ['text that is not JSON', 'hello', /not a session file: /],
    ['JSON without the format tag', '{"version":1,"state":{}}', /not a session file \(no "format": "latticework\/session"\)/],
    ['a lattice file', '{"format":"latticework/lattice","counts":[2,2,2]}', /not a session file/],
    ['a newer file version', '{"format":"latticework/session","version":2,"state":{}}', /session file version 2 is not one this editor reads \(1\)/],
    ['a state of an unknown version', '{"format":"latticework/session","version":1,"state":{"version":2}}', /cannot be restored: unknown version 2/],
    ['bad base64', JSON.stringify({ format: 'latticework/session', version: 1, state: { ...builtin, model: { kind: 'file', name: 'x.stl', bytes: { $base64: 'no!' } } } }), /not base64/],
  ])('rejects %s with a clear message', (_label, text, message) => {
    expect(() => decodeSessionFile(text)).toThrow(message);
  });

  it('wraps a junk record as it is (the file keeps it; opening it says why it cannot be restored)', () => {
    for (const junk of ['garbage', 42, null, [1, 2], { version: 2, model: { kind: 'file', name: 'x.obj', file: 'file:1' } }, { big: 10n, when: new Map([[1, 2]]) }]) {
      const text = encodeSessionFile(junk);
      const parsed = JSON.parse(text);
      expect(parsed.format).toBe('latticework/session');
      expect(() => decodeSessionFile(text)).toThrow(/cannot be restored/);
    }
    expect(JSON.parse(encodeSessionFile({ version: 2, bytes: bytes(1, 2) })).state).toEqual({ version: 2, bytes: { $base64: 'AQI=' } });
    const cyclic: Record<string, unknown> = { version: 1 };
    cyclic.self = cyclic;
    expect(JSON.parse(encodeSessionFile(cyclic)).state.unwritable).toBe('[object Object]');
  });

  it('names the file after the model and tells it from a lattice file', () => {
    expect(sessionFileName(builtin)).toBe('teapot-session.latticework.json');
    expect(sessionFileName({ ...builtin, model: { kind: 'file', name: 'my part.v2.stl', bytes: bytes() } })).toBe('my part.v2-session.latticework.json');
    expect(sessionFileName({ model: { kind: 'file', name: '../a/b.obj' } }, 'unrestored')).toBe('.._a_b-unrestored-session.latticework.json');
    expect(sessionFileName('garbage', 'unrestored')).toBe('unrestored-session.latticework.json');
    expect(isSessionFileName('teapot-session.latticework.json')).toBe(true);
    expect(isSessionFileName('X.LATTICEWORK.JSON')).toBe(true);
    expect(isSessionFileName('lattice.json')).toBe(false);
  });
});
