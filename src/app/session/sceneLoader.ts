import type * as THREE from 'three';
import { parseLattice, stringifyLattice, type Lattice } from '../../core/index.js';
import type { DeformBackend } from '../../three/DeformBackend.js';
import { shapeKey as latticeStructureKey } from '../../core/shapeKey.js';
import { ImportCancelled } from '../import/importModel.js';
import type { ProgressPanel } from '../widgets/subdivisionProgress.js';
import { yieldToBrowser } from '../jobs/pause.js';
import type { ProgressBox, ProgressBoxOptions } from '../widgets/progressBox.js';
import { SubdivisionCancelled, subdivideSourcesInWorker } from '../assets/subdivision/subdivideInWorker.js';
import { errorText } from '../shared/errorText.js';
import { copyPoints } from '../shared/latticeEdits.js';
import { disposeSceneModel, type SceneModel } from '../model/sceneModel.js';
import { applySubdivision, prepareScene, prepareSubdivision } from '../scene/loadModel.js';
import { reuseContents } from '../scene/sceneObjects.js';
import type { BoundModel } from '../scene/boundModel.js';
import { DEFAULT_MODEL, FIRST_OBJECT_ID, documentDiff, documentObjects, objectsDiff, sameModel, type EditorDocument, type FitSettings, type ModelRef, type SceneObjectEntry } from '../document/document.js';
import type { DocumentHistory } from '../document/documentHistory.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** What loading models and showing documents needs from the editor. */
export interface SceneLoaderHost {
  readonly bound: BoundModel;
  readonly backend: DeformBackend;
  readonly docs: Pick<DocumentHistory, 'doc' | 'commit' | 'adopt'>;
  fit(): FitSettings;
  setFit(fit: FitSettings): void;
  /** Runs blocking work behind "working" feedback. */
  working<T>(text: string, job: () => Promise<T> | T): Promise<T>;
  /** Progress text inside a working job. */
  progress(text: string): void;
  /** Shows a progress box with Cancel (a file's import); the loader updates and closes it. */
  progressBox(options: ProgressBoxOptions): ProgressBox;
  /** Shows the subdivision's progress box with Cancel; the loader updates and closes it. */
  subdivisionProgress(level: number): ProgressPanel;
  clearSelection(): void;
  /** Drops selected indices at or past `count`. */
  clampSelection(count: number): void;
  frame(moveCamera: boolean): void;
}

/**
 * Changes what model and lattice the scene shows: loading (built-in or imported), subdivision, start-up,
 * and showing a document from the history (rebuilding only what differs). A load that fails leaves the
 * scene as it was. The caller serializes these jobs.
 */
export class SceneLoader {
  private readonly host: SceneLoaderHost;
  private readonly events: EditorEventHub;

  constructor(host: SceneLoaderHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
  }

  /**
   * Loads `ref` (subdivided, bound to `latticeText` or a fresh fit) into the scene. Throws; scene untouched.
   * A file shows the progress box; with `cancellable` its Cancel (or Escape) rejects with ImportCancelled
   * up to the moment the model goes in, leaving model, lattice, history and list as they were.
   */
  load(ref: ModelRef, subdivision: number, latticeText: string | null, cancellable = false): Promise<SceneModel> {
    return this.loadScene([{ id: FIRST_OBJECT_ID, ref, visible: true }], subdivision, latticeText, cancellable);
  }

  /**
   * `load` for a scene of several objects; the objects the live scene holds too (by id) move over instead of
   * loading again. They move once every new object has loaded; a failure after that (in the bind, which
   * the live lattice already passed for them) leaves the live scene without them. The first new object
   * names the progress box.
   */
  async loadScene(entries: readonly SceneObjectEntry[], subdivision: number, latticeText: string | null, cancellable = false): Promise<SceneModel> {
    const h = this.host;
    const live = h.bound.model;
    const kept = live ? entries.map((e) => e.id).filter((id) => {
      const o = live.objects.find((x) => x.id === id);
      return o && sameModel(o.ref, entries.find((e) => e.id === id)!.ref);
    }) : [];
    // a restored or undone-to lattice the backend refuses (a shape the GPU does not take yet): load onto one
    // that takes it; a fresh fit (a box) goes back to the GPU a shaped lattice moved off
    h.bound.backendFor?.(latticeText !== null ? parseLattice(latticeText) : null);
    const reuse = live && kept.length > 0 ? reuseContents(live, kept) : undefined;
    const prepare = (status: (text: string, fraction?: number) => void, signal?: AbortSignal) =>
      prepareScene(entries, subdivision, latticeText, h.fit(), h.backend, status, signal, reuse);
    const fresh = entries.filter((e) => !reuse?.has(e.id));
    const ref = (fresh.find((e) => e.ref.kind === 'file') ?? fresh[0] ?? entries[0]!).ref;
    if (ref.kind !== 'file') {
      const { model, lattice } = await h.working(`Loading ${ref.name}…`, () => prepare((t) => h.progress(t)));
      await this.installModel(model, lattice, false, latticeText === null);
      return model;
    }
    const box = h.progressBox({
      id: 'import-progress', label: `Importing ${ref.name}`, barLabel: 'Import progress',
      cancelTitle: 'Stop importing and keep the model as it was',
    });
    const cancel = box.element.querySelector('button')!;
    cancel.disabled = !cancellable;
    let last = 0;
    const status = (text: string, fraction?: number): void => {
      last = fraction ?? last;
      box.update(text, last);
    };
    try {
      status(`Loading ${ref.name}… 0%`, 0);
      const { model, lattice } = await prepare(status, cancellable ? box.signal : undefined);
      if (box.signal.aborted && cancellable && !entries.some((e) => reuse?.has(e.id))) {
        disposeSceneModel(model);
        throw new ImportCancelled();
      }
      // from here on the model goes in: too late to cancel
      cancel.disabled = true;
      status(`Showing ${ref.name}…`, 1);
      await this.installModel(model, lattice, true, latticeText === null);
      return model;
    } finally {
      box.close();
    }
  }

  /**
   * Puts the prepared model in; `inSteps`: framing it (the grid reads the deformed shape) is a task of its own.
   * `fresh` (a fitted lattice, the scene replaced): back to one lattice, every object bound to it.
   */
  private async installModel(model: SceneModel, lattice: Lattice, inSteps = false, fresh = false): Promise<void> {
    const h = this.host;
    h.clearSelection();
    if (fresh) h.bound.lattices.reset();
    h.bound.install(model, lattice);
    if (inSteps) await yieldToBrowser();
    this.events.emit('sizesChanged');
    h.frame(true);
  }

  /** The default model with a fitted lattice, taken as the document (no history step). */
  async loadDefault(): Promise<void> {
    await this.load(DEFAULT_MODEL, 0, null);
    this.host.docs.adopt();
  }

  /** Switches the lattice for one of another structure: rebinds the model and redraws. */
  installLattice(lattice: Lattice, frame: boolean): void {
    const h = this.host;
    const old = h.bound.latticeOrNull;
    // indices name other points after a count change: drop the selection rather than jump around
    if (old && old.counts.every((c, a) => c === lattice.counts[a])) h.clampSelection(lattice.count);
    else h.clearSelection();
    h.bound.rebind(lattice);
    if (frame) h.frame(false);
    this.events.emit('sizesChanged');
  }

  /** Switches to another model as one undo step named `label`; errors name the model, scene untouched. */
  async switchModel(ref: ModelRef, label: string): Promise<void> {
    try {
      const model = await this.load(ref, 0, null, true);
      this.host.docs.commit(label);
      this.events.emit('status', `${label}: ${ref.name} (${model.deformer.vertexCount.toLocaleString('en-US')} vertices)`);
    } catch (error) {
      if (error instanceof ImportCancelled) {
        this.events.emit('status', `${label} cancelled: the model is as it was`);
        return;
      }
      const m = errorText(error);
      this.events.emit('error', m.startsWith(ref.name) ? m : `${ref.name}: ${m}`);
    }
  }

  async setSubdivision(level: number): Promise<void> {
    const h = this.host;
    const model = h.bound.model;
    if (!model || model.subdivision === level) return;
    try {
      const ready = await subdivideWithProgress(h, model, level);
      await h.working(`Subdividing (level ${level})…`, async () => {
        // the arrays came from the worker: wrapping them is cheap; the scene keeps the old geometry and its
        // bound deformer until the new ones are bound, then swaps them in within one task
        const prepared = prepareSubdivision(model, level, h.backend, ready);
        await yieldToBrowser();
        await h.bound.installSubdivision(prepared, yieldToBrowser);
        this.events.emit('sizesChanged');
      });
      h.docs.commit('Subdivision');
    } catch (error) {
      if (error instanceof SubdivisionCancelled) this.events.emit('status', 'Subdivision cancelled: the model is as it was');
      else this.events.emit('error', `Subdivision failed: ${errorText(error)}`);
      this.events.emit('changed');
    }
  }

  /** Makes the scene show document `d` (rebuilding only what differs), without recording history. */
  async show(d: EditorDocument): Promise<void> {
    const h = this.host;
    const shown = h.docs.doc;
    const model = h.bound.model;
    const diff = documentDiff(shown, d);
    const objects = objectsDiff(shown, d);
    h.setFit({ ...d.fit });
    if (!model || !shown || objects.objects) {
      await this.loadScene(documentObjects(d), d.subdivision, d.lattice);
    } else if (diff.model) {
      const ready = await subdivideWithProgress(h, model, d.subdivision);
      await h.working('Subdividing…', () => {
        applySubdivision(model, d.subdivision, h.backend, ready);
        this.installLattice(parseLattice(d.lattice), true);
      });
    } else if (diff.lattice) {
      const next = parseLattice(d.lattice);
      const live = h.bound.lattice;
      if (latticeStructureKey(next) === latticeStructureKey(live)) {
        h.bound.moved(copyPoints(live, next));
        h.bound.deformPending();
      } else {
        this.installLattice(next, false);
      }
    }
    if (objects.visibility) this.showObjects(documentObjects(d));
    h.docs.adopt(d);
    this.events.emit('sizesChanged');
    this.events.emit('committed');
  }

  /** Shows or hides each object as `entries` say (by id). */
  private showObjects(entries: readonly SceneObjectEntry[]): void {
    for (const o of this.host.bound.model?.objects ?? []) {
      const e = entries.find((x) => x.id === o.id);
      if (e) o.holder.visible = e.visible;
    }
    this.events.emit('renderRequested');
  }

  /**
   * Puts `entries` in the scene in place of its objects, bound to the live lattice (kept objects move
   * over), as one undo step named `label`; errors name the model, scene untouched where the load failed.
   */
  async changeObjects(entries: readonly SceneObjectEntry[], label: string, status: string): Promise<boolean> {
    const h = this.host;
    try {
      const model = await this.loadScene(entries, h.bound.model?.subdivision ?? 0, h.bound.latticeOrNull ? stringifyLattice(h.bound.lattice) : null, true);
      h.docs.commit(label);
      this.events.emit('status', `${status} (${model.objects.length} objects, ${model.deformer.vertexCount.toLocaleString('en-US')} vertices)`);
      return true;
    } catch (error) {
      if (error instanceof ImportCancelled) {
        this.events.emit('status', `${label} cancelled: the scene is as it was`);
        return false;
      }
      const m = errorText(error);
      this.events.emit('error', `${label} failed: ${m}`);
      return false;
    }
  }
}

/**
 * Loop subdivision of the model's rest geometry in a worker, with a progress box and Cancel
 * (SubdivisionCancelled; nothing in the scene has changed then). Only installing the result blocks.
 */
async function subdivideWithProgress(host: SceneLoaderHost, model: SceneModel, level: number): Promise<Map<THREE.BufferGeometry, THREE.BufferGeometry> | undefined> {
  if (level === 0) return undefined;
  const progress = host.subdivisionProgress(level);
  try {
    return await subdivideSourcesInWorker(model.sources, level, { onProgress: progress.update, signal: progress.signal });
  } finally {
    progress.close();
  }
}
