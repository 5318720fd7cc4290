import { describe, expect, it } from 'vitest';
import { DEFAULT_FIT, sameDocument, type EditorDocument } from '../../../src/app/document/document.js';
import { activeLatticeId, documentLattices, documentStacks, latticesProblem, objectStack, sameLatticeSet } from '../../../src/app/document/latticesDoc.js';
import { encodeHistory, decodeHistory } from '../../../src/app/document/historyCodec.js';
import { fromSavedState, toSavedState } from '../../../src/app/autosave/autosave.js';
import { stateProblem } from '../../../src/app/autosave/persistence.js';
import { DEFAULT_VIEW } from '../../../src/app/viewStyle/viewSettings.js';

const old: EditorDocument = {
  model: { kind: 'builtin', name: 'teapot' },
  objects: [{ id: 'o1', ref: { kind: 'builtin', name: 'teapot' }, visible: true }, { id: 'o2', ref: { kind: 'builtin', name: 'sphere' }, visible: true }],
  lattice: 'L1-TEXT', subdivision: 0, fit: { ...DEFAULT_FIT },
};
const several: EditorDocument = {
  ...old,
  lattice: 'L2-TEXT',
  lattices: [{ id: 'L1', name: 'Lattice', lattice: 'L1-TEXT', animation: 'ANIM' }, { id: 'L2', name: 'Lattice 2' }],
  activeLattice: 'L2',
  objects: [{ ...old.objects![0]!, stack: ['L1'] }, { ...old.objects![1]!, stack: ['L1', 'L2'] }],
};

describe('several lattices in the document', () => {
  it('a document from before several lattices reads as one lattice L1 with every object bound to it', () => {
    expect(documentLattices(old)).toEqual([{ id: 'L1', name: 'Lattice' }]);
    expect(activeLatticeId(old)).toBe('L1');
    expect(documentStacks(old)).toEqual([['L1'], ['L1']]);
    expect(documentStacks({ model: old.model })).toEqual([['L1']]);
  });

  it('stacks name only lattices the document has; an unknown active id falls back to the first', () => {
    expect(objectStack({ stack: ['L2', 'L9', 'L1'] }, several)).toEqual(['L2', 'L1']);
    expect(activeLatticeId({ ...several, activeLattice: 'L9' })).toBe('L1');
  });

  it('a stack order, the active lattice or another lattice\'s text makes another document (another undo step)', () => {
    expect(sameDocument(several, { ...several })).toBe(true);
    expect(sameDocument(old, several)).toBe(false);
    const reordered = { ...several, objects: [several.objects![0]!, { ...several.objects![1]!, stack: ['L2', 'L1'] }] };
    expect(sameLatticeSet(several, reordered)).toBe(false);
    expect(sameLatticeSet(several, { ...several, activeLattice: 'L1' })).toBe(false);
    expect(sameLatticeSet(several, { ...several, lattices: [{ ...several.lattices![0]!, lattice: 'MOVED' }, several.lattices![1]!] })).toBe(false);
    // the old form and its explicit spelling are the same document
    expect(sameLatticeSet(old, { ...old, lattices: [{ id: 'L1', name: 'Lattice' }], objects: old.objects!.map((o) => ({ ...o, stack: ['L1'] })) })).toBe(true);
  });

  it('the autosave record keeps lattices, active one and stacks; an old record (none) still loads and validates', () => {
    const state = toSavedState(several, { ...DEFAULT_VIEW });
    expect(stateProblem(state)).toBeUndefined();
    const back = fromSavedState(state).doc;
    expect(back.lattices).toEqual(several.lattices);
    expect(back.activeLattice).toBe('L2');
    expect(back.objects!.map((o) => o.stack)).toEqual([['L1'], ['L1', 'L2']]);
    const before = toSavedState(old, { ...DEFAULT_VIEW });
    expect('lattices' in before || before.objects!.some((o) => 'stack' in o)).toBe(false);
    expect(fromSavedState(before).doc.lattices).toBeUndefined();
    expect(stateProblem({ ...state, lattices: [{ id: 'L1', name: 'x' }, { id: 'L1', name: 'y' }] })).toBe('lattices[1].id is not a unique non-empty string');
    expect(stateProblem({ ...state, objects: [{ ...state.objects![0]!, stack: 'L1' }] })).toBe('objects[0].stack is not a list of lattice ids');
    expect(latticesProblem([])).toBe('lattices is not a non-empty array');
  });

  it('the stored undo history keeps each step\'s lattices and active one', () => {
    const steps = { done: [{ label: 'Add lattice', before: old, after: several }], undone: [] };
    const { done } = decodeHistory(several, encodeHistory(several, steps));
    expect(done[0]!.before.lattices).toBeUndefined();
    expect(done[0]!.after.lattices).toEqual(several.lattices);
    expect(done[0]!.after.activeLattice).toBe('L2');
    expect(done[0]!.after.objects!.map((o) => o.stack)).toEqual([['L1'], ['L1', 'L2']]);
  });
});
