import { sameLatticeSet, type LatticeEntry } from './latticesDoc.js';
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

/**
 * One object of the scene: its model, a stable id (the outliner's row, undo matches objects by it), whether
 * it is shown, and where it sits in the model root (a built-in added beside the others is moved there).
 */
export interface SceneObjectEntry {
  id: string;
  ref: ModelRef;
  visible: boolean;
  /** Translation of the object in root space; absent: [0, 0, 0]. */
  offset?: readonly [number, number, number];
  /** The lattice ids it is bound to, applied in order (latticesDoc.ts); absent: the first lattice. */
  stack?: readonly string[];
}

export interface EditorDocument {
  /** The first object's model (what single-object documents and autosaves hold). */
  model: ModelRef;
  /**
   * Every object in the scene, all bound to the one lattice; absent: one object, `model`, shown (documents
   * from before scenes). When present, objects[0].ref is `model`.
   */
  objects?: readonly SceneObjectEntry[];
  /** Lattice JSON text (core stringifyLattice), the lattice in the model root's space: the active lattice's. */
  lattice: string;
  /** Every lattice in order (latticesDoc.ts); absent: one lattice, every object bound to it. */
  lattices?: readonly LatticeEntry[];
  /** The id of the active lattice (whose text `lattice` is); absent: the first. */
  activeLattice?: string;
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

/** The id the one object of a document without `objects` has. */
export const FIRST_OBJECT_ID = 'o1';

/** The document's objects (a document from before scenes: its one model, shown). */
export function documentObjects(d: Pick<EditorDocument, 'model' | 'objects'>): readonly SceneObjectEntry[] {
  return d.objects && d.objects.length > 0 ? d.objects : [{ id: FIRST_OBJECT_ID, ref: d.model, visible: true }];
}

function sameOffset(a: SceneObjectEntry['offset'], b: SceneObjectEntry['offset']): boolean {
  const x = a ?? [0, 0, 0], y = b ?? [0, 0, 0];
  return x[0] === y[0] && x[1] === y[1] && x[2] === y[2];
}

/** Whether two object lists hold the same objects (ids, models, offsets) in the same order; visibility aside. */
export function sameObjects(a: readonly SceneObjectEntry[], b: readonly SceneObjectEntry[]): boolean {
  return a.length === b.length && a.every((o, i) => o.id === b[i]!.id && sameModel(o.ref, b[i]!.ref) && sameOffset(o.offset, b[i]!.offset));
}

/** Whether two object lists show the same objects (after sameObjects). */
export function sameVisibility(a: readonly SceneObjectEntry[], b: readonly SceneObjectEntry[]): boolean {
  return a.length === b.length && a.every((o, i) => o.visible === b[i]!.visible);
}

/** Whether two snapshots describe the same document (one undo step needs them to differ). */
export function sameDocument(a: EditorDocument, b: EditorDocument): boolean {
  const oa = documentObjects(a), ob = documentObjects(b);
  return a.lattice === b.lattice && a.subdivision === b.subdivision && sameModel(a.model, b.model)
    && sameObjects(oa, ob) && sameVisibility(oa, ob)
    && a.fit.oriented === b.fit.oriented && a.fit.padding === b.fit.padding && samePins(a.pins, b.pins)
    && (a.locks ?? '') === (b.locks ?? '') && a.animation === b.animation && sameWeights(a.weights, b.weights)
    && sameLatticeSet(a, b);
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

/** What differs in the scene's objects from document a to b: the set (ids, models, offsets, order), or only what is shown. */
export function objectsDiff(a: EditorDocument | null, b: EditorDocument): { objects: boolean; visibility: boolean } {
  if (!a) return { objects: true, visibility: true };
  const oa = documentObjects(a), ob = documentObjects(b);
  const objects = !sameObjects(oa, ob);
  return { objects, visibility: objects || !sameVisibility(oa, ob) };
}

export function modelLabel(ref: ModelRef): string {
  return ref.kind === 'builtin' ? ref.name : ref.name.replace(/\.[^.]+$/, '');
}
