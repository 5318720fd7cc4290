import type { EditorDocument, SceneObjectEntry } from './document.js';

/**
 * Several lattices in one document (Blender's lattice objects and each object's modifier stack). The
 * document's `lattice` and `animation` stay the ACTIVE lattice's (what the tools edit and the timeline keys),
 * so everything that knows one lattice reads the active one unchanged; the other lattices ride in
 * `lattices` with their own text and animation. A document from before several lattices has one lattice,
 * FIRST_LATTICE_ID, and every object bound to it: that case is also written exactly as before (no
 * `lattices`, no `stack`), so old autosaves, session files and history steps load as they did.
 */
export interface LatticeEntry {
  /** Stable id ("L1", "L2", ...): stacks name lattices by it. */
  id: string;
  name: string;
  /** Lattice JSON text; absent on the active entry (its text is the document's `lattice`). */
  lattice?: string;
  /** Its timeline animation text; absent on the active entry (the document's `animation`) or when unkeyed. */
  animation?: string;
}

export const FIRST_LATTICE_ID = 'L1';
export const FIRST_LATTICE_NAME = 'Lattice';

type LatticeFields = Pick<EditorDocument, 'lattices' | 'activeLattice' | 'objects' | 'model'>;

/** The document's lattices in order (a document from before several lattices: its one lattice, L1). */
export function documentLattices(d: Pick<EditorDocument, 'lattices'>): readonly LatticeEntry[] {
  return d.lattices && d.lattices.length > 0 ? d.lattices : [{ id: FIRST_LATTICE_ID, name: FIRST_LATTICE_NAME }];
}

/** The id of the lattice the document's `lattice` text is (the active one). */
export function activeLatticeId(d: Pick<EditorDocument, 'lattices' | 'activeLattice'>): string {
  const all = documentLattices(d);
  return d.activeLattice !== undefined && all.some((l) => l.id === d.activeLattice) ? d.activeLattice : all[0]!.id;
}

/** An object's stack: the lattice ids it is bound to, applied first to last (absent: the first lattice). */
export function objectStack(o: Pick<SceneObjectEntry, 'stack'>, d: Pick<EditorDocument, 'lattices'>): readonly string[] {
  const ids = documentLattices(d).map((l) => l.id);
  return o.stack ? o.stack.filter((id) => ids.includes(id)) : [ids[0]!];
}

/** Whether lattice ids list `ids` is one lattice and every stack in `stacks` is exactly it (the case from before). */
export function isSingleLatticeScene(ids: readonly string[], stacks: readonly (readonly string[])[]): boolean {
  return ids.length === 1 && stacks.every((s) => s.length === 1 && s[0] === ids[0]);
}

/** A fresh lattice id not in `taken` ("L2", "L3", ...). */
export function newLatticeId(taken: readonly { id: string }[]): string {
  let n = taken.length + 1;
  while (taken.some((l) => l.id === `L${n}`)) n++;
  return `L${n}`;
}

function sameStack(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((x, i) => x === b[i]);
}

/** The stacks of the document's objects in object order (absent objects: the one model's). */
export function documentStacks(d: LatticeFields): string[][] {
  const objects = d.objects && d.objects.length > 0 ? d.objects : [{ stack: undefined }];
  return objects.map((o) => [...objectStack(o, d)]);
}

/** Whether two documents hold the same lattices (ids, names, texts, animations), active one and stacks. */
export function sameLatticeSet(a: LatticeFields, b: LatticeFields): boolean {
  const la = documentLattices(a), lb = documentLattices(b);
  if (la.length !== lb.length || activeLatticeId(a) !== activeLatticeId(b)) return false;
  if (!la.every((l, i) => l.id === lb[i]!.id && l.name === lb[i]!.name && l.lattice === lb[i]!.lattice && l.animation === lb[i]!.animation)) return false;
  const sa = documentStacks(a), sb = documentStacks(b);
  return sa.length === sb.length && sa.every((s, i) => sameStack(s, sb[i]!));
}

/** Why `value` (a saved `lattices` list) is not one, or undefined: ids unique and non-empty, texts strings. */
export function latticesProblem(value: unknown): string | undefined {
  if (!Array.isArray(value) || value.length === 0) return 'lattices is not a non-empty array';
  const ids = new Set<string>();
  for (const [i, l] of value.entries()) {
    if (typeof l !== 'object' || l === null) return `lattices[${i}] is not an object`;
    const e = l as Record<string, unknown>;
    if (typeof e.id !== 'string' || e.id === '' || ids.has(e.id)) return `lattices[${i}].id is not a unique non-empty string`;
    ids.add(e.id);
    if (typeof e.name !== 'string') return `lattices[${i}].name is not a string`;
    if (e.lattice !== undefined && typeof e.lattice !== 'string') return `lattices[${i}].lattice is not a string`;
    if (e.animation !== undefined && typeof e.animation !== 'string') return `lattices[${i}].animation is not a string`;
  }
  return undefined;
}

/** Why a saved object's `stack` is not a list of lattice ids, or undefined. */
export function stackProblem(value: unknown, where: string): string | undefined {
  if (value === undefined) return undefined;
  if (!Array.isArray(value) || !value.every((v) => typeof v === 'string')) return `${where}.stack is not a list of lattice ids`;
  return undefined;
}
