import type { HistoryStep } from './history.js';
import type { EditorDocument, FitSettings, ModelRef, SceneObjectEntry } from './document.js';
import { weightsFromRecord, type WeightsDoc } from './weightsDoc.js';
import { latticesProblem } from './latticesDoc.js';

/**
 * The undo history as the autosave stores it: every document of every step as a diff against the one
 * before it in a fixed walk outwards from the current document (see HistoryCodec), so a step that moved
 * three control points costs three lines of lattice text, not the whole lattice.
 *
 * The lattice text (core stringifyLattice) has one control point per line, so the diff is by line: a
 * structure change (counts, basis, frame) changes the line count and is stored whole. Model refs are
 * stored as they are: an imported file's ArrayBuffer is the same object in every step, and IndexedDB's
 * structured clone keeps one copy of a buffer referenced many times in one record.
 */
export interface PersistedHistory {
  version: 1;
  /** Steps oldest first (as History keeps them); the last of `undone` is the next redo. */
  done: PersistedStep[];
  undone: PersistedStep[];
}

export interface PersistedStep {
  label: string;
  before: DocumentPatch;
  after: DocumentPatch;
}

export interface DocumentPatch {
  model: ModelRef;
  /** The scene's objects (as they are, like `model`); absent for a one-object document. */
  objects?: readonly SceneObjectEntry[];
  subdivision: number;
  fit: FitSettings;
  lattice: LatticePatch;
  /**
   * The step's weights as they are: their chunks are the documents' own Float32Arrays, shared between
   * steps, which structured clone stores once per record (absent: none).
   */
  weights?: WeightsDoc;
  /** The other lattices and the active one's id, as they are (absent: one lattice). */
  lattices?: EditorDocument['lattices'];
  activeLattice?: string;
}

/** The document's lattice-set fields, as a patch holds them. */
function latticeFields(d: Pick<EditorDocument, 'lattices' | 'activeLattice'>): Pick<EditorDocument, 'lattices' | 'activeLattice'> {
  return { ...(d.lattices ? { lattices: d.lattices } : {}), ...(d.activeLattice !== undefined ? { activeLattice: d.activeLattice } : {}) };
}

/** Whole text, or [line index, line text] pairs to change in the previous document's lattice. */
export type LatticePatch = { text: string } | { lines: [number, string][] };

/** The most lattice text (characters) the stored history holds; older steps are dropped first. */
export const HISTORY_BUDGET_CHARS = 1_500_000;

export function diffLattice(previous: string, next: string): LatticePatch {
  if (previous === next) return { lines: [] };
  const a = previous.split('\n');
  const b = next.split('\n');
  if (a.length !== b.length) return { text: next };
  const lines: [number, string][] = [];
  for (let i = 0; i < b.length; i++) if (a[i] !== b[i]) lines.push([i, b[i]!]);
  // more than half changed: the whole text is as small and simpler to read back
  return lines.length * 2 > b.length ? { text: next } : { lines };
}

export function applyLatticePatch(previous: string, patch: LatticePatch): string {
  if ('text' in patch) return patch.text;
  if (patch.lines.length === 0) return previous;
  const a = previous.split('\n');
  for (const [i, line] of patch.lines) {
    if (!Number.isInteger(i) || i < 0 || i >= a.length) throw new RangeError(`history: lattice line ${i} is out of range`);
    a[i] = line;
  }
  return a.join('\n');
}

function patchSize(p: DocumentPatch): number {
  const l = p.lattice;
  return 'text' in l ? l.text.length : l.lines.reduce((n, [, t]) => n + t.length + 8, 0);
}

type Steps = { done: readonly HistoryStep<EditorDocument>[]; undone: readonly HistoryStep<EditorDocument>[] };

/**
 * Encodes and decodes the history. The walk starts at the current document and goes outwards: undone
 * steps from the next redo on (before, then after), done steps from the newest (after, then before).
 * Each document is diffed against the one before it in the walk, so the link between neighbouring steps
 * (the same document, normally the same string) costs nothing and the diff inside a step — the only real
 * work, a line split of the lattice text — is cached per step: a save after one more edit diffs one step.
 */
export class HistoryCodec {
  private readonly inside = new WeakMap<HistoryStep<EditorDocument>, LatticePatch>();

  /** Keeps the newest `done` steps that fit `budget` characters of lattice text (all `undone` steps first). */
  encode(current: EditorDocument, steps: Steps, budget = HISTORY_BUDGET_CHARS): PersistedHistory {
    let prev = current;
    const patch = (d: EditorDocument, lattice: LatticePatch): DocumentPatch => ({
      model: d.model, ...(d.objects ? { objects: d.objects } : {}), subdivision: d.subdivision, fit: { ...d.fit }, lattice, ...(d.weights ? { weights: d.weights } : {}), ...latticeFields(d),
    });
    const undone: PersistedStep[] = [];
    let used = 0;
    for (let i = steps.undone.length - 1; i >= 0; i--) {
      const s = steps.undone[i]!;
      const before = patch(s.before, diffLattice(prev.lattice, s.before.lattice));
      const after = patch(s.after, this.cached(s, () => diffLattice(s.before.lattice, s.after.lattice)));
      used += patchSize(before) + patchSize(after);
      undone.unshift({ label: s.label, before, after });
      prev = s.after;
    }
    prev = current;
    const done: PersistedStep[] = [];
    for (let i = steps.done.length - 1; i >= 0; i--) {
      const s = steps.done[i]!;
      const after = patch(s.after, diffLattice(prev.lattice, s.after.lattice));
      const before = patch(s.before, this.cached(s, () => diffLattice(s.after.lattice, s.before.lattice)));
      used += patchSize(before) + patchSize(after);
      if (used > budget) break;
      done.unshift({ label: s.label, before, after });
      prev = s.before;
    }
    return { version: 1, done, undone };
  }

  /** The inverse of encode, given the same current document. Throws on a malformed record. */
  decode(current: EditorDocument, h: PersistedHistory): { done: HistoryStep<EditorDocument>[]; undone: HistoryStep<EditorDocument>[] } {
    if (h?.version !== 1 || !Array.isArray(h.done) || !Array.isArray(h.undone)) throw new TypeError('history: not a version 1 record');
    const dec = (p: DocumentPatch, base: string): EditorDocument => {
      if (typeof p?.model?.name !== 'string' || typeof p.subdivision !== 'number' || typeof p.fit?.padding !== 'number') {
        throw new TypeError('history: a step is missing its model, subdivision or fit');
      }
      if (p.objects !== undefined && !(Array.isArray(p.objects) && p.objects.every((o) => typeof o?.id === 'string' && typeof o.ref?.name === 'string' && typeof o.visible === 'boolean'))) {
        throw new TypeError('history: a step\'s objects are not a list of objects with id, model and visibility');
      }
      const weights = weightsFromRecord(p.weights);
      if (p.lattices !== undefined && latticesProblem(p.lattices)) throw new TypeError(`history: a step's ${latticesProblem(p.lattices)}`);
      return {
        model: p.model, ...(p.objects ? { objects: p.objects } : {}), subdivision: p.subdivision, fit: { ...p.fit },
        lattice: applyLatticePatch(base, p.lattice), ...(weights ? { weights } : {}), ...latticeFields(p),
      };
    };
    let prev = current;
    const undone: HistoryStep<EditorDocument>[] = [];
    for (let i = h.undone.length - 1; i >= 0; i--) {
      const s = h.undone[i]!;
      const before = dec(s.before, prev.lattice);
      const after = dec(s.after, before.lattice);
      const step = { label: String(s.label), before, after };
      this.inside.set(step, s.after.lattice); // the next save need not diff it again
      undone.unshift(step);
      prev = after;
    }
    prev = current;
    const done: HistoryStep<EditorDocument>[] = [];
    for (let i = h.done.length - 1; i >= 0; i--) {
      const s = h.done[i]!;
      const after = dec(s.after, prev.lattice);
      const before = dec(s.before, after.lattice);
      const step = { label: String(s.label), before, after };
      this.inside.set(step, s.before.lattice);
      done.unshift(step);
      prev = before;
    }
    return { done, undone };
  }

  private cached(step: HistoryStep<EditorDocument>, make: () => LatticePatch): LatticePatch {
    let p = this.inside.get(step);
    if (!p) {
      p = make();
      this.inside.set(step, p);
    }
    return p;
  }
}

/** One-off encode (no cache between calls). */
export function encodeHistory(current: EditorDocument, steps: Steps, budget = HISTORY_BUDGET_CHARS): PersistedHistory {
  return new HistoryCodec().encode(current, steps, budget);
}

export function decodeHistory(current: EditorDocument, h: PersistedHistory): { done: HistoryStep<EditorDocument>[]; undone: HistoryStep<EditorDocument>[] } {
  return new HistoryCodec().decode(current, h);
}
