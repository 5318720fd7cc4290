import type { Lattice } from '../../core/index.js';
import type { DeformBackend } from '../../three/DeformBackend.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { JobQueue } from '../jobs/jobQueue.js';
import type { BoundModel } from '../scene/boundModel.js';
import type { Selection } from '../shared/selection.js';
import type { Timeline } from '../timeline/timeline.js';
import type { Viewport } from '../viewport/viewport.js';
import type { ViewSettings } from '../viewStyle/viewSettings.js';
import type { EditorDocument, FitSettings } from '../document/document.js';
import { DocumentHistory } from '../document/documentHistory.js';
import type { ImportedModels } from '../document/importedModels.js';
import { showProgressBox } from '../widgets/progressBox.js';
import { showSubdivisionProgress } from '../widgets/subdivisionProgress.js';
import { SceneLoader } from './sceneLoader.js';
import { Session } from './session.js';
import { StructureEdits } from './structureEdits.js';
import { LatticeStackEdits } from './latticeStackEdits.js';
import { restPositionsOf } from '../scene/sceneObjects.js';

/** What the document rooms share from the editor; each room gets its own narrow host built from this. */
export interface DocumentRoomsHost {
  readonly bound: BoundModel;
  readonly backend: DeformBackend;
  readonly jobs: Pick<JobQueue, 'run'>;
  readonly importedModels: ImportedModels;
  readonly viewport: Pick<Viewport, 'setCameraState' | 'cameraState'>;
  readonly selection: Pick<Selection, 'clear' | 'clamp'>;
  readonly timeline: Pick<Timeline, 'adoptText' | 'structureEdited' | 'documentText'>;
  fit(): FitSettings;
  setFit(fit: FitSettings): void;
  view(): ViewSettings;
  /** The live state as a document snapshot. */
  capture(): EditorDocument;
  /** An edit is running (undo/redo wait for it). */
  busy(): boolean;
  /** A document's pins and locks onto their rooms. */
  adoptExtras(doc: EditorDocument): void;
  /** "New": out of rest-lattice editing, view re-applied, no pins, no animation. */
  resetForNew(): void;
  /** The first model is in: first frame, frame loop, ready. */
  started(): void;
  working<T>(text: string, job: () => Promise<T> | T): Promise<T>;
  progress(text: string): void;
  frame(moveCamera: boolean): void;
}

export interface DocumentRooms {
  docs: DocumentHistory;
  loader: SceneLoader;
  structure: StructureEdits;
  session: Session;
  /** Several lattices and the objects' stacks: add, activate, delete, bind, reorder. */
  stacks: LatticeStackEdits;
  /** Rebinds to a lattice of another structure (the timeline's keys follow) as one undo step. */
  replace(lattice: Lattice, label: string): void;
}

/** Makes the document history, the scene loader, the structure edits and the session, wired to each other. */
export function createDocumentRooms(h: DocumentRoomsHost, events: EditorEventHub): DocumentRooms {
  const { fit, setFit } = h;
  const docs: DocumentHistory = new DocumentHistory({
    capture: () => h.capture(),
    show: async (d) => {
      await loader.show(d);
      h.adoptExtras(d);
      h.timeline.adoptText(d.animation);
    },
    busy: () => h.busy(),
  }, events);
  const loader: SceneLoader = new SceneLoader({
    bound: h.bound,
    get backend() { return h.backend; },
    docs, fit, setFit,
    working: (text, job) => h.working(text, job),
    progress: (t) => h.progress(t),
    progressBox: (options) => showProgressBox(options),
    subdivisionProgress: (level) => showSubdivisionProgress(level),
    clearSelection: () => h.selection.clear(),
    clampSelection: (n) => h.selection.clamp(n),
    frame: (moveCamera) => h.frame(moveCamera),
  }, events);
  const replace = (lattice: Lattice, label: string) => {
    loader.installLattice(lattice, false);
    h.timeline.structureEdited(lattice); // keys resampled / reshaped, or the edit keyed
    docs.commit(label);
  };
  const structure = new StructureEdits({
    lattice: () => h.bound.lattice,
    vertexCount: () => h.bound.model?.deformer.vertexCount ?? 0,
    // fitting fits the objects selected in the outliner (none: the whole scene)
    restPositions: () => (h.bound.model ? restPositionsOf(h.bound.model, session.objects.selected) : null),
    fit, setFit, replace,
    run: (job) => h.jobs.run(job),
    working: (text, job) => h.working(text, job),
    frame: () => h.frame(false),
  }, events);
  const session = new Session({
    run: (job) => h.jobs.run(job), loader, docs, importedModels: h.importedModels, viewport: h.viewport,
    model: () => h.bound.model, view: h.view, setFit,
    adoptAnimation: (text) => h.timeline.adoptText(text),
    adoptExtras: (d) => h.adoptExtras(d),
    resetForNew: () => h.resetForNew(),
    started: () => h.started(),
  }, events);
  const stacks = new LatticeStackEdits({
    bound: h.bound, loader, get timeline() { return h.timeline; }, fitNew: () => structure.fitNew(),
    selectedObjects: () => session.objects.selected, clearSelection: () => h.selection.clear(),
    run: (job) => h.jobs.run(job), commit: (label) => docs.commit(label),
  }, events);
  return { docs, loader, structure, session, stacks, replace };
}
