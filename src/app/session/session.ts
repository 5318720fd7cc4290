import { parseAnimation } from '../../core/index.js';
import type { SavedExtras } from '../autosave/autosave.js';
import { errorText } from '../shared/errorText.js';
import type { SceneModel } from '../model/sceneModel.js';
import type { Viewport } from '../viewport/viewport.js';
import { DEFAULT_VIEW, type ViewSettings } from '../viewStyle/viewSettings.js';
import { DEFAULT_FIT, DEFAULT_MODEL, documentObjects, sameModel, type EditorDocument, type FitSettings, type ModelRef } from '../document/document.js';
import type { DocumentHistory } from '../document/documentHistory.js';
import type { ImportedModels } from '../document/importedModels.js';
import type { SceneLoader } from './sceneLoader.js';
import { SceneObjects } from './sceneObjectEdits.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** A saved session to restore at start-up: the document, the view, and the autosave's extras. */
export type RestoredSession = { doc: EditorDocument; view?: Partial<ViewSettings> } & SavedExtras;

/** What the session lifecycle needs from the editor (no reference to the Editor itself). */
export interface SessionHost {
  run<T>(job: () => Promise<T> | T): Promise<T>;
  loader: Pick<SceneLoader, 'load' | 'loadScene' | 'loadDefault' | 'switchModel' | 'setSubdivision' | 'changeObjects'>;
  docs: Pick<DocumentHistory, 'adopt' | 'restorePersisted' | 'persisted' | 'history' | 'doc' | 'commit'>;
  importedModels: ImportedModels;
  viewport: Pick<Viewport, 'setCameraState' | 'cameraState'>;
  model(): SceneModel | null;
  view(): ViewSettings;
  setFit(fit: FitSettings): void;
  /** The document's animation text onto the timeline (before its model loads). */
  adoptAnimation(text: string | undefined): void;
  /** The document's pins and locks onto their rooms (after its model is in). */
  adoptExtras(doc: EditorDocument): void;
  /** "New": out of rest-lattice editing, view re-applied, no pins, no animation. */
  resetForNew(): void;
  /** The first model is in: first frame, frame loop, ready. */
  started(): void;
}

/**
 * The session lifecycle: start-up (the default or a restored document), "New", the model list
 * (built-ins, imports, removal), subdivision, and what the autosave keeps beside the document.
 * Every model change is one job and one undo step.
 */
export class Session {
  /** Whether an import or a model picked from the list goes into the scene beside the others (else replaces it). */
  addToScene = false;
  /** The scene objects selected in the outliner (fitting a lattice fits them; none: all). */
  readonly objects: SceneObjects;

  constructor(private readonly host: SessionHost, private readonly events: EditorEventHub) {
    this.objects = new SceneObjects({ run: (job) => host.run(job), loader: host.loader, model: () => host.model(), commit: (label) => host.docs.commit(label) }, events);
  }

  /**
   * Loads the default (or a restored) document at start-up. Returns why the restored document could not
   * be loaded (the default scene starts then): the caller keeps the record and says so.
   */
  async init(restored?: RestoredSession): Promise<string | undefined> {
    const h = this.host;
    let failure: string | undefined;
    await h.run(async () => {
      if (restored) {
        h.importedModels.replaceAll(restored.imported ?? []);
        try {
          // a saved animation that does not read fails the restore as a bad lattice does: the record is
          // kept aside whole rather than restored without it and then overwritten by the next autosave
          if (restored.doc.animation !== undefined) parseAnimation(restored.doc.animation, 'the saved animation');
          h.adoptAnimation(restored.doc.animation);
          Object.assign(h.view(), restored.view ?? {});
          h.setFit({ ...restored.doc.fit });
          await h.loader.loadScene(documentObjects(restored.doc), restored.doc.subdivision, restored.doc.lattice);
          h.adoptExtras(restored.doc);
          h.docs.adopt();
          if (restored.camera) h.viewport.setCameraState(restored.camera);
        } catch (error) {
          failure = errorText(error);
          // the default scene starts clean: nothing of the record that failed (it is kept aside, whole)
          h.importedModels.replaceAll([]);
          h.adoptAnimation(undefined);
          Object.assign(h.view(), DEFAULT_VIEW);
          h.setFit({ ...DEFAULT_FIT });
        }
        if (restored.history && h.docs.doc) {
          try {
            h.docs.restorePersisted(restored.history);
          } catch (error) {
            console.warn('latticework: the saved undo history could not be read; starting without it', error);
          }
        }
      }
      if (!h.model()) await h.loader.loadDefault();
      h.started();
    });
    return failure;
  }

  /** Back to the default model, fit and view: one undo step ("New"), so Ctrl+Z brings the work back. */
  newDocument(): Promise<void> {
    const h = this.host;
    return h.run(async () => {
      Object.assign(h.view(), DEFAULT_VIEW);
      h.setFit({ ...DEFAULT_FIT });
      h.resetForNew();
      await h.loader.switchModel(DEFAULT_MODEL, 'New');
      this.events.emit('status', 'New: the default teapot (Ctrl+Z brings your work back)');
    });
  }

  /** Whether there is work a "New" would replace: undoable steps, or another scene than the default model. */
  hasEdits(): boolean {
    const model = this.host.model();
    return this.host.docs.history.canUndo || (!!model && (model.objects.length > 1 || !sameModel(model.ref, DEFAULT_MODEL)));
  }

  /** What the autosave stores beside the document: history (as diffs), camera, imported-model list. */
  persisted(): SavedExtras {
    return {
      history: this.host.docs.persisted(),
      camera: this.host.viewport.cameraState(),
      imported: this.host.importedModels.all,
    };
  }

  /**
   * Switches to a built-in model, or with `add` puts it into the scene beside the others (one undo step);
   * a new scene gets a fitted 4x4x4 lattice, an added object the live one.
   */
  setModel(name: string, options: { detail?: number; add?: boolean } = {}): Promise<void> {
    const ref: ModelRef = options.detail ? { kind: 'builtin', name, detail: options.detail } : { kind: 'builtin', name };
    if (options.add) return this.objects.add(ref);
    return this.host.run(() => this.host.loader.switchModel(ref, 'Switch model'));
  }

  /**
   * Imports a file (one undo step), replacing the scene or with `add` (default: the "add to scene" choice)
   * beside its objects. Errors name the file; the current scene and edits stay untouched.
   */
  importFile(name: string, bytes: ArrayBuffer, add = this.addToScene): Promise<void> {
    const h = this.host;
    const ref: ModelRef = { kind: 'file', name, bytes };
    const keep = (): void => {
      if (!h.model()?.objects.some((o) => o.ref.kind === 'file' && o.ref.bytes === bytes)) return;
      h.importedModels.add(name, bytes);
      this.events.emit('committed');
    };
    if (add) return this.objects.add(ref).then(() => h.run(keep));
    return h.run(async () => {
      await h.loader.switchModel(ref, 'Import model');
      keep();
    });
  }

  /**
   * Shows a model-list entry (a built-in or a kept import) as one undo step: in place of the scene (nothing
   * when the scene is that one model), or with `add` (default: the "add to scene" choice) beside its objects.
   */
  pickModel(entry: string, add = this.addToScene): void {
    const h = this.host;
    const model = h.model();
    const file = h.importedModels.get(entry);
    const ref: ModelRef = file ? { kind: 'file', name: file.name, bytes: file.bytes } : { kind: 'builtin', name: entry };
    if (add) { void this.objects.add(ref); return; }
    if (model && model.objects.length === 1 && model.ref.name === entry) return;
    if (file) void h.run(() => h.loader.switchModel(ref, 'Switch model'));
    else void this.setModel(entry);
  }

  /** Takes an imported file off the model list; if it is on screen, the default model replaces it (undoable). */
  removeImportedModel(entry: string): void {
    const h = this.host;
    if (!h.importedModels.remove(entry)) return;
    const model = h.model();
    const shown = model?.objects.filter((o) => o.ref.kind === 'file' && o.ref.name === entry) ?? [];
    if (model && shown.length === model.objects.length) {
      void h.run(() => h.loader.switchModel(DEFAULT_MODEL, 'Remove model'));
    } else {
      for (const o of shown) void this.objects.remove(o.id);
    }
    this.events.emit('status', `Removed ${entry} from the model list`);
    this.events.emit('committed');
  }

  setSubdivision(level: number): Promise<void> {
    return this.host.run(() => this.host.loader.setSubdivision(level));
  }
}
