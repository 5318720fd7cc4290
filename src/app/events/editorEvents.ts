import { EventHub, type ListenerErrorHandler } from './eventHub.js';

/**
 * What the editor's rooms tell each other. Hosts say what a room may read or do; everything a room
 * announces travels here, and any number of listeners (main.ts, the panel, the toolbar, the autosave,
 * other rooms) subscribe.
 */
export interface EditorEvents {
  /** Something the panel and the toolbar show may have changed. */
  changed: void;
  /** Something the autosave keeps changed: a committed document step, the camera, a view or tool setting. */
  committed: void;
  /** A one-line message for the person (the message line). */
  status: string;
  /** A one-line failure for the person (the message line, as an error). */
  error: string;
  /** The view needs a new frame (drawn on the next animation frame, once however often asked). */
  renderRequested: void;
  /** These control points of the live lattice moved (the deformer brings the model after them). */
  latticeMoved: readonly number[];
  /** The model took the lattice's shape (an update ran). */
  deformed: void;
  /** The selected control points changed (the new selection, ascending). */
  selectionChanged: readonly number[];
}

export type EditorEventHub = EventHub<EditorEvents>;

export function createEditorEvents(onError?: ListenerErrorHandler): EditorEventHub {
  return new EventHub<EditorEvents>(onError);
}
