// Weights in the document's life outside the page: the autosave record, the stored history, a session file.
import { describe, expect, it } from 'vitest';
import { Lattice, stringifyLattice } from '../../../src/core/index.js';
import { fromSavedState, toSavedState } from '../../../src/app/autosave/autosave.js';
import { decodeSessionFile, encodeSessionFile } from '../../../src/app/autosave/sessionFile.js';
import { sameDocument, type EditorDocument } from '../../../src/app/document/document.js';
import { History } from '../../../src/app/document/history.js';
import { decodeHistory, encodeHistory } from '../../../src/app/document/historyCodec.js';
import { DEFAULT_VIEW } from '../../../src/app/viewStyle/viewSettings.js';
import { ModelWeights } from '../../../src/app/weights/modelWeights.js';
import { WEIGHT_CHUNK } from '../../../src/app/document/weightsDoc.js';

const lattice = stringifyLattice(new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2] }));
const base: EditorDocument = { model: { kind: 'builtin', name: 'sphere' }, lattice, subdivision: 0, fit: { oriented: false, padding: 0.05 } };

function painted(): { w: ModelWeights; a: EditorDocument; b: EditorDocument } {
  const w = ModelWeights.ones(WEIGHT_CHUNK + 7);
  const a = { ...base, weights: w.snapshot() };
  w.values[3] = 0.25; w.touched(3);
  w.strength = 0.5;
  const b = { ...base, weights: w.snapshot() };
  return { w, a, b };
}

describe('weights in the document', () => {
  it('a stroke is a document change; the same weights are not', () => {
    const { a, b } = painted();
    expect(sameDocument(a, b)).toBe(false);
    expect(sameDocument(b, { ...b })).toBe(true);
    expect(sameDocument(base, a)).toBe(false);
  });

  it('the autosave record and a session file keep them', () => {
    const { b } = painted();
    const back = fromSavedState(toSavedState(b, { ...DEFAULT_VIEW })).doc;
    expect(back.weights).toEqual(b.weights);
    const file = fromSavedState(decodeSessionFile(encodeSessionFile(toSavedState(b, { ...DEFAULT_VIEW })))).doc;
    expect(file.weights!.chunks.map((c) => Array.from(c))).toEqual(b.weights!.chunks.map((c) => Array.from(c)));
    expect(file.weights!.strength).toBe(0.5);
  });

  it('the stored history keeps the weights of each step, sharing the untouched chunks', () => {
    const { a, b } = painted();
    const history = new History<EditorDocument>();
    history.record('Paint weights', a, b, sameDocument);
    const saved = encodeHistory(b, history.steps());
    const steps = decodeHistory(b, saved);
    expect(steps.done[0]!.before.weights).toEqual(a.weights);
    expect(steps.done[0]!.after.weights).toEqual(b.weights);
    // the second chunk was not touched: one array in both steps (structured clone stores it once)
    expect(saved.done[0]!.before.weights!.chunks[1]).toBe(saved.done[0]!.after.weights!.chunks[1]);
  });
});
