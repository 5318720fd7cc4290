import { applyPoseAt, parseAnimation, parseLattice, stringifyLattice, type Lattice, type LatticeAnimation } from '../../core/index.js';
import type { EditorDocument, SceneObjectEntry } from '../document/document.js';
import {
  activeLatticeId, documentLattices, FIRST_LATTICE_ID, FIRST_LATTICE_NAME, isSingleLatticeScene, newLatticeId, objectStack, type LatticeEntry,
} from '../document/latticesDoc.js';
import type { BindHints } from '../../three/DeformBackend.js';
import { objectMeshRange, type SceneModel } from '../model/sceneModel.js';
import type { StackHints } from './latticeStack.js';

/**
 * A lattice that is not the active one: its live copy (drawn faintly, read by the stacks), text and animation
 * (`keys`: the animation parsed, on first pose; null when it does not parse or is not of this lattice's shape).
 */
interface Inactive { lattice: Lattice; text: string; animation?: string; keys?: LatticeAnimation | null }

/** One of the scene's lattices: its live points (the pose when it has no keys) and its keys. */
export interface AnimatedLattice { id: string; lattice: Lattice; animation: LatticeAnimation | null }

/**
 * The scene's lattices and each object's stack, live. The ACTIVE lattice is BoundModel's own (`active()`,
 * what the tools edit); the others are kept here. An object this set has no stack for yet (just added)
 * is bound to the active lattice; a capture writes its stack down. One lattice with every object bound to
 * it is the case from before several lattices: no stack hints, the deformer binds as it always did.
 */
export class LatticeSet {
  private order: { id: string; name: string }[] = [{ id: FIRST_LATTICE_ID, name: FIRST_LATTICE_NAME }];
  private inactive = new Map<string, Inactive>();
  private stacks = new Map<string, string[]>();
  activeId = FIRST_LATTICE_ID;

  constructor(private readonly active: () => Lattice | null) {}

  /** Back to one lattice, every object bound to it (a scene replaced with a fresh fit). */
  reset(): void {
    this.order = [{ id: FIRST_LATTICE_ID, name: FIRST_LATTICE_NAME }];
    this.inactive.clear();
    this.stacks.clear();
    this.activeId = FIRST_LATTICE_ID;
  }

  /** The lattices in order, with whether each is the active one. */
  list(): { id: string; name: string; active: boolean }[] {
    return this.order.map((l) => ({ ...l, active: l.id === this.activeId }));
  }

  get activeName(): string { return this.order.find((l) => l.id === this.activeId)?.name ?? this.activeId; }

  /** The live lattice `id` (the active one: BoundModel's), or null for an unknown id. */
  latticeOf(id: string): Lattice | null {
    return id === this.activeId ? this.active() : this.inactive.get(id)?.lattice ?? null;
  }

  /** The lattices other than the active one (drawn faintly). */
  others(): Lattice[] { return [...this.inactive.values()].map((l) => l.lattice); }

  /** `objectId`'s stack (ids, first applied first). */
  stackOf(objectId: string): string[] { return [...(this.stacks.get(objectId) ?? [this.activeId])]; }

  setStack(objectId: string, stack: readonly string[]): void {
    this.stacks.set(objectId, stack.filter((id, i) => this.order.some((l) => l.id === id) && stack.indexOf(id) === i));
  }

  /** Whether the scene of `objectIds` is the one-lattice case (then the deformer needs no stacks). */
  single(objectIds: readonly string[]): boolean {
    return isSingleLatticeScene(this.order.map((l) => l.id), objectIds.map((id) => this.stackOf(id)));
  }

  /** Per mesh of `model` its stack as StackHints (merged over `base`), or undefined in the one-lattice case. */
  hints(model: SceneModel, base?: readonly (BindHints | undefined)[]): StackHints[] | undefined {
    if (this.single(model.objects.map((o) => o.id))) return undefined;
    const out: StackHints[] = [];
    for (const o of model.objects) {
      const [start, end] = objectMeshRange(model, o.id)!;
      const ids = this.stackOf(o.id);
      const stack = () => ids.map((id) => this.latticeOf(id)).filter((l): l is Lattice => l !== null);
      for (let m = start; m < end; m++) out.push({ ...base?.[m], stack });
    }
    return out;
  }

  /**
   * Adds `lattice` as a new lattice, made active (the active one so far, `animation` its timeline text,
   * goes to the others); the objects `bindTo` get it at the end of their stacks. Returns its id.
   */
  add(lattice: Lattice, animation: string | undefined, objectIds: readonly string[], bindTo: readonly string[]): { id: string; previous: Lattice | null } {
    for (const id of objectIds) this.stacks.set(id, this.stackOf(id)); // write the current defaults down first
    const id = newLatticeId(this.order);
    this.order.push({ id, name: `Lattice ${id.slice(1)}` });
    const previous = this.park(animation);
    this.activeId = id;
    for (const o of bindTo) this.setStack(o, [...this.stackOf(o), id]);
    return { id, previous };
  }

  /** Makes `id` active: returns its live lattice and animation (null when unknown or already active). */
  activate(id: string, animation: string | undefined, objectIds: readonly string[]): Inactive | null {
    const next = this.inactive.get(id);
    if (!next || id === this.activeId) return null;
    for (const o of objectIds) this.stacks.set(o, this.stackOf(o));
    this.park(animation);
    this.inactive.delete(id);
    this.activeId = id;
    return next;
  }

  /** Takes an inactive lattice out (stacks drop it); the active one is activated away from first. */
  remove(id: string, objectIds: readonly string[]): boolean {
    if (id === this.activeId || !this.inactive.has(id)) return false;
    for (const o of objectIds) this.stacks.set(o, this.stackOf(o).filter((x) => x !== id));
    this.inactive.delete(id);
    this.order = this.order.filter((l) => l.id !== id);
    return true;
  }

  /** The other lattices' animations (those that parse and fit their lattice): the timeline plays over them too. */
  otherAnimations(): LatticeAnimation[] {
    return [...this.inactive.values()].map((l) => keysOf(l)).filter((a): a is LatticeAnimation => a !== null);
  }

  /** The lattices in order, live, each with its keys (the active one's: `active`, the timeline's). */
  animated(active: LatticeAnimation | null): AnimatedLattice[] {
    return this.list().map((l) => ({ id: l.id, lattice: this.latticeOf(l.id)!, animation: l.active ? active : this.animationOf(l.id) }));
  }

  /** Inactive lattice `id`'s keys (null: the active one, whose keys are the timeline's, none, or unplayable). */
  animationOf(id: string): LatticeAnimation | null {
    const l = this.inactive.get(id);
    return l ? keysOf(l) : null;
  }

  /**
   * Poses every other lattice with keys at time `t` from its own animation (the live copy's points; its text,
   * what the document stores, stays: its pose comes from its keys). Returns whether any was posed.
   */
  poseOthersAt(t: number): boolean {
    let posed = false;
    for (const l of this.inactive.values()) {
      const keys = keysOf(l);
      if (keys) { applyPoseAt(l.lattice, keys, t); posed = true; }
    }
    return posed;
  }

  /** The document's lattice fields and the objects with their stacks (nothing new in the one-lattice case). */
  capture(objects: readonly SceneObjectEntry[]): Pick<EditorDocument, 'lattices' | 'activeLattice'> & { objects: SceneObjectEntry[] } {
    if (this.single(objects.map((o) => o.id))) return { objects: [...objects] };
    const lattices: LatticeEntry[] = this.order.map((l) => {
      const other = this.inactive.get(l.id);
      return { ...l, ...(other ? { lattice: other.text } : {}), ...(other?.animation !== undefined ? { animation: other.animation } : {}) };
    });
    return { lattices, activeLattice: this.activeId, objects: objects.map((o) => ({ ...o, stack: this.stackOf(o.id) })) };
  }

  /** Takes document `d`'s lattices, active one and stacks (lattice texts met before keep their live copies). */
  adopt(d: EditorDocument, objects: readonly SceneObjectEntry[]): void {
    const entries = documentLattices(d);
    const activeId = activeLatticeId(d);
    const inactive = new Map<string, Inactive>();
    for (const e of entries) {
      if (e.id === activeId) continue;
      const text = e.lattice ?? d.lattice; // a malformed entry without text: a copy of the active one
      const known = this.inactive.get(e.id);
      inactive.set(e.id, { lattice: known && known.text === text ? known.lattice : parseLattice(text), text, ...(e.animation !== undefined ? { animation: e.animation } : {}) });
    }
    this.order = entries.map((e) => ({ id: e.id, name: e.name }));
    this.inactive = inactive;
    this.activeId = activeId;
    this.stacks = new Map(objects.map((o) => [o.id, [...objectStack(o, d)]]));
  }

  /** What the deformer's bindings depend on beside the active lattice's points (a change means: bind again). */
  signature(objectIds: readonly string[]): string {
    return JSON.stringify([this.activeId, this.order.map((l) => [l.id, this.inactive.get(l.id)?.text ?? '']), objectIds.map((id) => this.stackOf(id))]);
  }

  /** The active lattice goes to the others (its text now, `animation` its timeline text). */
  private park(animation: string | undefined): Lattice | null {
    const live = this.active();
    if (live) this.inactive.set(this.activeId, { lattice: live, text: stringifyLattice(live), ...(animation !== undefined ? { animation } : {}) });
    return live;
  }
}

/** `l`'s animation parsed once (null: none, or one that does not parse or does not fit the lattice: not played). */
function keysOf(l: Inactive): LatticeAnimation | null {
  if (l.keys === undefined) {
    try {
      const a = l.animation === undefined ? null : parseAnimation(l.animation, 'a lattice\'s animation');
      l.keys = a && a.shape.points.length === l.lattice.points.length ? a : null;
    } catch {
      l.keys = null;
    }
  }
  return l.keys;
}
