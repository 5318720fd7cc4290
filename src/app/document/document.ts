import { sameWeights, type WeightsDoc } from './weightsDoc.js';

/**
 * The editor's one serializable document: everything an undo step can change. The live three.js scene is
 * derived from it; history stores snapshots of it; autosave writes it (plus view settings) to IndexedDB.
 * Snapshots are immutable values: replace, never mutate.
 */
export type ModelRef =
  | { kind: 'builtin'; name: string; detail?: number }
  | { kind: 'file'; name: string; bytes: ArrayBuffer };

export interface FitSettings {
  /** Fit to principal axes instead of world axes. */
  oriented: boolean;
  /** Fraction of the bounding diagonal added on every side. */
  padding: number;
}

export interface EditorDocument {
  model: ModelRef;
  /** Lattice JSON text (core stringifyLattice), the lattice in the model root's space. */
  lattice: string;
  /** Loop subdivision level 0..3 applied to the rest geometry before binding. */
  subdivision: number;
  fit: FitSettings;
  /** Surface-tool pins: flat xyz per pin, REST space of the model root (absent: none). */
  pins?: readonly number[];
  /** Per-point axis locks (pointEdit/locks.ts: one digit per point); absent when nothing is locked. */
  locks?: string;
  /**
   * The timeline's animation (core stringifyAnimation text, keys of the lattice's shape); absent until
   * the first key. Optional so documents and autosaves from before the timeline still load.
   */
  animation?: string;
  /** Per-vertex weights, strength and invert (weightsDoc.ts); absent: every vertex moves fully. */
  weights?: WeightsDoc;
}

export const DEFAULT_MODEL: ModelRef = { kind: 'builtin', name: 'teapot' };
export const DEFAULT_FIT: FitSettings = { oriented: false, padding: 0.05 };
/** Control points per axis the editor offers (the core and the CLI allow 64). */
export const EDITOR_MAX_COUNT = 16;
export const DEFAULT_COUNTS: [number, number, number] = [4, 4, 4];

export function sameModel(a: ModelRef, b: ModelRef): boolean {
  if (a.kind !== b.kind || a.name !== b.name) return false;
  if (a.kind === 'builtin' && b.kind === 'builtin') return (a.detail ?? 0) === (b.detail ?? 0);
  if (a.kind === 'file' && b.kind === 'file') return a.bytes === b.bytes;
  return false;
}

/** Whether two snapshots describe the same document (one undo step needs them to differ). */
export function sameDocument(a: EditorDocument, b: EditorDocument): boolean {
  return a.lattice === b.lattice && a.subdivision === b.subdivision && sameModel(a.model, b.model)
    && a.fit.oriented === b.fit.oriented && a.fit.padding === b.fit.padding && samePins(a.pins, b.pins)
    && (a.locks ?? '') === (b.locks ?? '') && a.animation === b.animation && sameWeights(a.weights, b.weights);
}

export function samePins(a: readonly number[] | undefined, b: readonly number[] | undefined): boolean {
  const x = a ?? [], y = b ?? [];
  return x.length === y.length && x.every((v, i) => v === y[i]);
}

/** What must be rebuilt to go from document a to document b. */
export function documentDiff(a: EditorDocument | null, b: EditorDocument): { model: boolean; lattice: boolean } {
  if (!a) return { model: true, lattice: true };
  const model = !sameModel(a.model, b.model) || a.subdivision !== b.subdivision;
  return { model, lattice: model || a.lattice !== b.lattice };
}

export function modelLabel(ref: ModelRef): string {
  return ref.kind === 'builtin' ? ref.name : ref.name.replace(/\.[^.]+$/, '');
}
