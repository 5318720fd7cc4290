import { MODEL_SIZE } from '../assets/builtinModels.js';
import type { ModelRef, SceneObjectEntry } from '../document/document.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import { objectEntries, type SceneModel } from '../model/sceneModel.js';
import { newObjectId } from '../scene/sceneObjects.js';
import type { SceneLoader } from './sceneLoader.js';

/** What the scene's object edits need from the editor. */
export interface SceneObjectsHost {
  run<T>(job: () => Promise<T> | T): Promise<T>;
  loader: Pick<SceneLoader, 'changeObjects'>;
  model(): SceneModel | null;
  /** Records the live state as one undo step. */
  commit(label: string): void;
}

/** One outliner row. */
export interface OutlinerRow { id: string; name: string; visible: boolean; selected: boolean }

/**
 * The scene's objects as the outliner edits them: add, remove and show/hide (each one undo step, all bound
 * to the one lattice), and the objects' selection (not a document edit: fitting a lattice reads it).
 */
export class SceneObjects {
  private chosen: string[] = [];

  constructor(private readonly host: SceneObjectsHost, private readonly events: EditorEventHub) {
    events.on('modelInstalled', () => this.prune());
  }

  /** The outliner's rows, in scene order. */
  rows(): OutlinerRow[] {
    return (this.host.model()?.objects ?? []).map((o) => ({ id: o.id, name: o.name, visible: o.holder.visible, selected: this.chosen.includes(o.id) }));
  }

  /** The selected objects' ids (in scene order). */
  get selected(): readonly string[] {
    return this.chosen;
  }

  /**
   * Puts `refs` into the scene beside its objects, bound to the live lattice (one undo step; the new ones
   * selected). A built-in goes to the right of the scene's rest bounds (they are all centred at the
   * origin), each next one to the right of the last; a file where it was made.
   */
  add(...refs: ModelRef[]): Promise<void> {
    const h = this.host;
    return h.run(async () => {
      const model = h.model();
      const entries = model ? objectEntries(model) : [];
      const added: SceneObjectEntry[] = [];
      let x = model ? besideX(model) : 0;
      for (const ref of refs) {
        const entry: SceneObjectEntry = { id: newObjectId([...entries, ...added]), ref, visible: true };
        if (ref.kind === 'builtin' && model) {
          entry.offset = [x, 0, 0];
          x += 1.15 * MODEL_SIZE;
        }
        added.push(entry);
      }
      const what = refs.length === 1 ? refs[0]!.name : `${refs.length} objects`;
      if (await h.loader.changeObjects([...entries, ...added], 'Add object', `Added ${what} to the scene`)) this.chosen = added.map((e) => e.id);
      this.events.emit('changed');
    });
  }

  /** Takes an object out of the scene (one undo step); the last object stays (the lattice needs one). */
  remove(id: string): Promise<void> {
    const h = this.host;
    return h.run(async () => {
      const model = h.model();
      const o = model?.objects.find((x) => x.id === id);
      if (!model || !o) return;
      if (model.objects.length === 1) {
        this.events.emit('status', `${o.name} is the scene's only object: import or pick a model to replace it`);
        return;
      }
      await h.loader.changeObjects(objectEntries(model).filter((e) => e.id !== id), 'Remove object', `Removed ${o.name} from the scene`);
    });
  }

  /** Shows or hides an object (one undo step; a hidden object is still bound and deformed). */
  setVisible(id: string, visible: boolean): void {
    void this.host.run(() => {
      const o = this.host.model()?.objects.find((x) => x.id === id);
      if (!o || o.holder.visible === visible) return;
      o.holder.visible = visible;
      this.events.emit('renderRequested');
      this.host.commit(visible ? `Show ${o.name}` : `Hide ${o.name}`);
    });
  }

  /** Selects `id` alone, or with `extend` adds it to (or takes it off) the selection. */
  select(id: string, extend = false): void {
    if (!this.host.model()?.objects.some((o) => o.id === id)) return;
    if (!extend) this.chosen = [id];
    else this.chosen = this.chosen.includes(id) ? this.chosen.filter((x) => x !== id) : [...this.chosen, id];
    this.order();
    this.events.emit('changed');
  }

  clearSelection(): void {
    this.chosen = [];
    this.events.emit('changed');
  }

  /** Drops selected ids the scene no longer holds. */
  private prune(): void {
    const ids = new Set((this.host.model()?.objects ?? []).map((o) => o.id));
    this.chosen = this.chosen.filter((id) => ids.has(id));
  }

  private order(): void {
    const ids = (this.host.model()?.objects ?? []).map((o) => o.id);
    this.chosen = ids.filter((id) => this.chosen.includes(id));
  }
}

/** Where a built-in (centred at the origin, MODEL_SIZE across) goes to sit right of the scene's rest bounds. */
function besideX(model: SceneModel): number {
  let maxX = -Infinity;
  for (const a of model.deformer.restPositionArrays()) for (let i = 0; i < a.length; i += 3) if (a[i]! > maxX) maxX = a[i]!;
  if (!Number.isFinite(maxX)) return 0;
  return maxX + 0.15 * MODEL_SIZE + MODEL_SIZE / 2;
}
