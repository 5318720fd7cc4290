import type { Lattice } from '../../core/index.js';
import type { DeformResult } from '../../three/ObjectDeformer.js';
import { EventHub, type ListenerErrorHandler } from './eventHub.js';

/**
 * What the editor's rooms tell each other. Hosts say what a room may read or do; everything a room
 * announces travels here, and any number of listeners (main.ts, the panel, the toolbar, the autosave,
 * other rooms) subscribe.
 */
export interface EditorEvents {
  /** Something the panel and the toolbar show may have changed. */
  changed: void;
  /** A document step was recorded (or the document replaced): the autosave saves, volume is kept; a `changed` follows. */
  committed: void;
  /** A setting the autosave keeps but no undo step holds changed: the camera, a tool setting. */
  settingsChanged: void;
  /** What the timeline strip shows changed (time, keys, play state, toggles). */
  timelineChanged: void;
  /** A one-line message for the person (the message line). */
  status: string;
  /** A one-line failure for the person (the message line, as an error). */
  error: string;
  /**
   * A one-line warning (the message line, marked): no plain `status` of the same task replaces it, so a
   * tool's own "done" after the edit cannot hide what the edit did not do.
   */
  warning: string;
  /** The view needs a new frame (drawn on the next animation frame, once however often asked). */
  renderRequested: void;
  /**
   * An edit that changed control points of the live lattice is complete, its undo step next: the timeline
   * makes it the key under the playhead, auto-keys it, or warns that it is not keyed. Every way of editing
   * points emits it: PointEditor's drags and one-step edits (pointer, gizmo, modal G/R/S, the centre
   * fields), the surface tool's drag; Reset and a loaded lattice of the same shape reach the timeline
   * through `structureEdited`.
   */
  pointsEdited: void;
  /** These control points of the live lattice moved (the bound model tells the deformer on its next update). */
  latticeMoved: readonly number[];
  /** A model or a lattice of another structure came in (the bound model's): style it before its first deform. */
  modelInstalled: void;
  /** The model's vertex or mesh count, or the lattice's point count, changed (the stats line). */
  sizesChanged: void;
  /** The deformer ran over `lattice` (`result` undefined with no model): helpers, gizmo and stats follow. */
  deformed: { lattice: Lattice; result: DeformResult | undefined };
  /** The selected control points changed (the new selection, ascending). */
  selectionChanged: readonly number[];
}

export type EditorEventHub = EventHub<EditorEvents>;

export function createEditorEvents(onError?: ListenerErrorHandler): EditorEventHub {
  return new EventHub<EditorEvents>(onError);
}
