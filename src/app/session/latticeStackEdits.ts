import type { Lattice } from '../../core/index.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { BoundModel } from '../scene/boundModel.js';
import type { Timeline } from '../timeline/timeline.js';
import type { SceneLoader } from './sceneLoader.js';

/** What the lattice and stack edits need from the editor. */
export interface LatticeStackHost {
  readonly bound: BoundModel;
  readonly loader: Pick<SceneLoader, 'installLattice'>;
  readonly timeline: Pick<Timeline, 'documentText' | 'adoptText'>;
  /** A lattice fitted to the objects selected in the outliner (none: the scene), or null without a model. */
  fitNew(): Lattice | null;
  selectedObjects(): readonly string[];
  clearSelection(): void;
  run<T>(job: () => Promise<T> | T): Promise<T>;
  commit(label: string): void;
}

/**
 * Several lattices and each object's modifier stack, as the panel and the outliner edit them, each one undo
 * step: add a lattice (fitted to the selected objects, which get it at the end of their stacks; it becomes
 * active), make one active (its control points are what the tools edit and the timeline keys; its
 * animation comes with it), delete one, and per object add, remove or move a lattice in its stack.
 */
export class LatticeStackEdits {
  constructor(private readonly host: LatticeStackHost, private readonly events: EditorEventHub) {}

  private get set() { return this.host.bound.lattices; }
  private objectIds(): string[] { return this.host.bound.model?.objects.map((o) => o.id) ?? []; }

  /** A new lattice around the selected objects (none selected: the scene, bound to every object), made active. */
  add(): Promise<void> {
    return this.host.run(() => {
      const h = this.host;
      const lattice = h.fitNew();
      if (!lattice) return;
      const ids = this.objectIds();
      const chosen = h.selectedObjects().length > 0 ? h.selectedObjects() : ids;
      const { id } = this.set.add(lattice, h.timeline.documentText(), ids, chosen);
      h.clearSelection();
      h.loader.installLattice(lattice, false);
      h.timeline.adoptText(undefined);
      h.commit('Add lattice');
      const cpu = h.bound.model?.deformer.inShader === false ? '; several lattices: the scene deforms on the CPU' : '';
      // the CPU fallback is a warning: it holds the line longer than plain news
      this.events.emit(cpu ? 'warning' : 'status', `Added ${this.nameOf(id)} (active), bound to ${chosen.length} object${chosen.length === 1 ? '' : 's'}${cpu}`);
    });
  }

  /** Makes lattice `id` the one the tools edit (one undo step). */
  activate(id: string): Promise<void> {
    return this.host.run(() => {
      const h = this.host;
      const next = this.set.activate(id, h.timeline.documentText(), this.objectIds());
      if (!next) return;
      h.clearSelection();
      h.loader.installLattice(next.lattice, false);
      h.timeline.adoptText(next.animation);
      h.commit(`Active lattice: ${this.nameOf(id)}`);
    });
  }

  /** Deletes lattice `id` (the stacks drop it); the active one hands over to the first other; the last one stays. */
  remove(id: string): Promise<void> {
    return this.host.run(async () => {
      const list = this.set.list();
      const name = this.nameOf(id);
      if (list.length === 1) { this.events.emit('status', `${name} is the scene's only lattice`); return; }
      if (id === this.set.activeId) {
        const next = this.set.activate(list.find((l) => l.id !== id)!.id, this.host.timeline.documentText(), this.objectIds());
        if (!next) return;
        this.host.clearSelection();
        this.host.loader.installLattice(next.lattice, false);
        this.host.timeline.adoptText(next.animation);
      }
      this.set.remove(id, this.objectIds());
      this.host.bound.restack();
      this.host.commit(`Delete ${name}`);
    });
  }

  /** Adds lattice `id` at the end of `objectId`'s stack. */
  bind(objectId: string, id: string): Promise<void> {
    return this.editStack(objectId, (s) => (s.includes(id) ? s : [...s, id]), `Bind to ${this.nameOf(id)}`);
  }

  /** Takes lattice `id` out of `objectId`'s stack. */
  unbind(objectId: string, id: string): Promise<void> {
    return this.editStack(objectId, (s) => s.filter((x) => x !== id), `Unbind ${this.nameOf(id)}`);
  }

  /** Moves lattice `id` one place earlier (-1) or later (+1) in `objectId`'s stack. */
  move(objectId: string, id: string, by: -1 | 1): Promise<void> {
    return this.editStack(objectId, (s) => {
      const i = s.indexOf(id), j = i + by;
      if (i < 0 || j < 0 || j >= s.length) return s;
      const out = [...s];
      [out[i], out[j]] = [out[j]!, out[i]!];
      return out;
    }, by < 0 ? `Move ${this.nameOf(id)} up` : `Move ${this.nameOf(id)} down`);
  }

  private editStack(objectId: string, edit: (stack: string[]) => string[], label: string): Promise<void> {
    return this.host.run(() => {
      if (!this.objectIds().includes(objectId)) return;
      const before = this.set.stackOf(objectId);
      const after = edit(before);
      if (after.length === before.length && after.every((x, i) => x === before[i])) return;
      for (const o of this.objectIds()) this.set.setStack(o, this.set.stackOf(o)); // the others' defaults written down
      this.set.setStack(objectId, after);
      this.host.bound.restack();
      this.host.commit(label);
    });
  }

  private nameOf(id: string): string {
    return this.set.list().find((l) => l.id === id)?.name ?? id;
  }
}
