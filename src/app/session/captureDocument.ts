import { stringifyLattice, type Lattice } from '../../core/index.js';
import type { SceneModel } from '../model/sceneModel.js';
import type { PinSet } from '../pins/pinSet.js';
import type { Timeline } from '../timeline/timeline.js';
import { sameModel, type EditorDocument, type FitSettings } from '../document/document.js';
import type { WeightsDoc } from '../document/weightsDoc.js';

/** What one document snapshot is read from. */
export interface CaptureSources {
  model: SceneModel | null;
  lattice: () => Lattice;
  fit: FitSettings;
  /** The document on screen before this capture (null before the first). */
  shown: EditorDocument | null;
  timeline: Pick<Timeline, 'clear' | 'follow' | 'documentText'>;
  pins: Pick<PinSet, 'count' | 'toArray'>;
  locksText: () => string;
  /** The model's weights as a snapshot (undefined: none). */
  weights?: WeightsDoc;
}

/** The live state as an EditorDocument: model ref, lattice text, subdivision, fit, pins, locks, animation. */
export function captureDocument(s: CaptureSources): EditorDocument {
  const model = s.model;
  if (!model) throw new Error('no model');
  const lattice = s.lattice();
  // the animation belongs to the lattice of one model: another model starts without one
  if (s.shown && !sameModel(s.shown.model, model.ref)) s.timeline.clear();
  else s.timeline.follow(lattice);
  const animation = s.timeline.documentText();
  const pins = s.pins.count > 0 ? { pins: s.pins.toArray() } : {};
  const locks = s.locksText();
  return {
    model: model.ref, lattice: stringifyLattice(lattice), subdivision: model.subdivision, fit: { ...s.fit },
    ...pins, ...(locks ? { locks } : {}), ...(animation !== undefined ? { animation } : {}), ...(s.weights ? { weights: s.weights } : {}),
  };
}
