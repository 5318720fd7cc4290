import type { HistoryStep } from './history.js';
import type { EditorDocument, FitSettings, ModelRef } from './document.js';

/**
 * The undo history as the autosave stores it: every document of every step as a diff against the one
 * before it in a fixed walk (the current document, then each step's before and after, oldest first), so
 * a step that moved three control points costs three lines of lattice text, not the whole lattice.
 *
 * The lattice text (core stringifyLattice) has one control point per line, so the diff is by line: a
 * structure change (counts, basis, frame) changes the line count and is stored whole. Model refs are
 * stored as they are: an imported file's ArrayBuffer is the same object in every step, and IndexedDB's
 * structured clone keeps one copy of a buffer referenced many times in one record.
 */
export interface PersistedHistory {
  version: 1;
  /** Steps oldest first; the last of `undone` is the next redo. */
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
  subdivision: number;
  fit: FitSettings;
  lattice: LatticePatch;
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

/**
 * Encodes `steps` walking from `current`. Keeps the newest `done` steps that fit `budget` characters of
 * lattice text (all `undone` steps are kept first: they are what redo needs right now).
 */
export function encodeHistory(current: EditorDocument, steps: { done: readonly HistoryStep<EditorDocument>[]; undone: readonly HistoryStep<EditorDocument>[] },
  budget = HISTORY_BUDGET_CHARS): PersistedHistory {
  // the walk: current, undone steps in stored order, then done steps newest first (so the budget drops
  // the oldest); decodeHistory walks the same way
  let prev = current;
  const enc = (d: EditorDocument): DocumentPatch => {
    const patch = { model: d.model, subdivision: d.subdivision, fit: { ...d.fit }, lattice: diffLattice(prev.lattice, d.lattice) };
    prev = d;
    return patch;
  };
  const undone = steps.undone.map((s) => ({ label: s.label, before: enc(s.before), after: enc(s.after) }));
  let used = undone.reduce((n, s) => n + patchSize(s.before) + patchSize(s.after), 0);
  const doneNewestFirst: PersistedStep[] = [];
  for (let i = steps.done.length - 1; i >= 0; i--) {
    const s = steps.done[i]!;
    const saved = prev;
    const step = { label: s.label, before: enc(s.before), after: enc(s.after) };
    used += patchSize(step.before) + patchSize(step.after);
    if (used > budget) { prev = saved; break; }
    doneNewestFirst.push(step);
  }
  return { version: 1, done: doneNewestFirst.reverse(), undone };
}

/** The inverse of encodeHistory, given the same current document. Throws on a malformed record. */
export function decodeHistory(current: EditorDocument, h: PersistedHistory): { done: HistoryStep<EditorDocument>[]; undone: HistoryStep<EditorDocument>[] } {
  if (h.version !== 1 || !Array.isArray(h.done) || !Array.isArray(h.undone)) throw new TypeError('history: not a version 1 record');
  let prev = current;
  const dec = (p: DocumentPatch): EditorDocument => {
    if (typeof p?.model?.name !== 'string' || typeof p.subdivision !== 'number' || typeof p.fit?.padding !== 'number') {
      throw new TypeError('history: a step is missing its model, subdivision or fit');
    }
    const d: EditorDocument = { model: p.model, subdivision: p.subdivision, fit: { ...p.fit }, lattice: applyLatticePatch(prev.lattice, p.lattice) };
    prev = d;
    return d;
  };
  const step = (s: PersistedStep): HistoryStep<EditorDocument> => ({ label: String(s.label), before: dec(s.before), after: dec(s.after) });
  const undone = h.undone.map(step);
  // done was encoded newest first
  const done = [...h.done].reverse().map(step).reverse();
  return { done, undone };
}
