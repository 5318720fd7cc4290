import { describe, expect, it } from 'vitest';
import { fromSavedState, toSavedState } from '../../../src/app/autosave/autosave.js';
import { sameDocument, type EditorDocument } from '../../../src/app/document/document.js';
import { DEFAULT_VIEW } from '../../../src/app/viewStyle/viewSettings.js';

const base: EditorDocument = { model: { kind: 'builtin', name: 'sphere' }, lattice: 'L', subdivision: 0, fit: { oriented: false, padding: 0.05 } };

describe('pins in the document', () => {
  it('are part of a snapshot: adding a pin is an undo step', () => {
    expect(sameDocument(base, { ...base, pins: [] })).toBe(true);
    expect(sameDocument(base, { ...base, pins: [1, 2, 3] })).toBe(false);
    expect(sameDocument({ ...base, pins: [1, 2, 3] }, { ...base, pins: [1, 2, 3] })).toBe(true);
  });

  it('survive autosave, and a state saved before pins existed loads with none', () => {
    const saved = toSavedState({ ...base, pins: [0.5, -0.25, 1] }, DEFAULT_VIEW);
    expect(fromSavedState(saved).doc.pins).toEqual([0.5, -0.25, 1]);
    const old = toSavedState(base, DEFAULT_VIEW);
    expect(old.settings.pins).toBeUndefined();
    expect(fromSavedState(old).doc.pins).toBeUndefined();
    // a damaged list is dropped, not half-read
    expect(fromSavedState({ ...saved, settings: { ...saved.settings, pins: [1, 'x', 3] } }).doc.pins).toBeUndefined();
    expect(fromSavedState({ ...saved, settings: { ...saved.settings, pins: [1, 2] } }).doc.pins).toBeUndefined();
  });
});
