import type { EditorEventHub } from '../events/editorEvents.js';
import { errorText } from '../shared/errorText.js';
import { sameDocument, type EditorDocument } from './document.js';
import { History } from './history.js';
import { HistoryCodec, type PersistedHistory } from './historyCodec.js';

/** What the document's history needs from the editor. */
export interface DocumentHost {
  /** The document the scene shows now. */
  capture(): EditorDocument;
  /** Makes the scene show `doc` (rebuilding what differs); rejects when it could not, scene unchanged. */
  show(doc: EditorDocument): Promise<void>;
  /** True mid-drag: undo waits for the release. */
  busy(): boolean;
}

export type Direction = 'undo' | 'redo';

/**
 * The current document and its undo history: `commit` records one step per completed action, `step`
 * walks it either way (undo and redo are one function: they differ only in which end of the step they
 * show and which way a failure is put back).
 */
export class DocumentHistory {
  readonly history: History<EditorDocument>;
  private readonly host: DocumentHost;
  private current: EditorDocument | null = null;
  /** Caches each step's diff between saves. */
  private readonly codec = new HistoryCodec();

  private readonly events: EditorEventHub;

  /** Emits `committed` after each recorded step, `status` / `error` / `changed` from undo and redo. */
  constructor(host: DocumentHost, events: EditorEventHub, limit?: number) {
    this.host = host;
    this.events = events;
    this.history = new History<EditorDocument>(limit);
  }

  /** The last committed (or shown) document; null before the first model is in. */
  get doc(): EditorDocument | null {
    return this.current;
  }

  /** Records the scene's state as one undo step named `label` (nothing when it did not change). */
  commit(label: string): void {
    const after = this.host.capture();
    if (this.current) this.history.record(label, this.current, after, sameDocument);
    this.current = after;
    this.events.emit('committed');
  }

  /** Takes the scene's state as the document without a history step (start-up, after showing one). */
  adopt(doc: EditorDocument = this.host.capture()): void {
    this.current = doc;
  }

  /** Starts over at the scene's state: no history. */
  restart(): void {
    this.history.clear();
    this.adopt();
  }

  /** The history as the autosave stores it (diffs against the current document); undefined before one. */
  persisted(): PersistedHistory | undefined {
    return this.current ? this.codec.encode(this.current, this.history.steps()) : undefined;
  }

  /** Puts a saved history back over the current document (after a reload). Throws on a malformed record. */
  restorePersisted(saved: PersistedHistory): void {
    if (!this.current) throw new Error('no document to restore a history onto');
    const steps = this.codec.decode(this.current, saved);
    this.history.restore(steps.done, steps.undone);
  }

  async step(direction: Direction): Promise<void> {
    if (this.host.busy()) return;
    const undo = direction === 'undo';
    const step = undo ? this.history.undo() : this.history.redo();
    if (!step) return;
    const name = undo ? 'Undo' : 'Redo';
    try {
      await this.host.show(undo ? step.before : step.after);
      this.events.emit('status', `${name}: ${step.label}`);
    } catch (error) {
      // put the step back: the scene still shows the old state
      if (undo) this.history.redo();
      else this.history.undo();
      this.events.emit('error', `${name} failed: ${errorText(error)}`);
      this.events.emit('changed');
    }
  }
}
