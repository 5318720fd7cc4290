import { stringifyLattice, type Lattice } from '../../core/index.js';
import { objectEntries, type SceneModel } from '../model/sceneModel.js';
import type { PinSet } from '../pins/pinSet.js';
import type { Timeline } from '../timeline/timeline.js';
import { documentObjects, FIRST_OBJECT_ID, sameModel, type EditorDocument, type FitSettings } from '../document/document.js';
import type { WeightsDoc } from '../document/weightsDoc.js';
import type { LatticeSet } from '../scene/latticeSet.js';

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
  /** The scene's lattices and stacks (absent: the one lattice, every object bound to it). */
  lattices?: Pick<LatticeSet, 'capture'>;
}

/** The live state as an EditorDocument: model ref, lattice text, subdivision, fit, pins, locks, animation. */
export function captureDocument(s: CaptureSources): EditorDocument {
  const model = s.model;
  if (!model) throw new Error('no model');
  const lattice = s.lattice();
  const set = s.lattices?.capture(objectEntries(model));
  const objects = set?.objects ?? objectEntries(model);
  const several = set?.lattices ? { lattices: set.lattices, activeLattice: set.activeLattice } : {};
  // the animation belongs to the lattice of one scene: a scene that kept none of the shown objects starts without one
  if (s.shown && !documentObjects(s.shown).some((o) => objects.some((x) => x.id === o.id && sameModel(x.ref, o.ref)))) s.timeline.clear();
  else s.timeline.follow(lattice);
  const animation = s.timeline.documentText();
  const pins = s.pins.count > 0 ? { pins: s.pins.toArray() } : {};
  const locks = s.locksText();
  // a scene of the one first object, shown where it was loaded, is written as before scenes
  const one = objects.length === 1 && objects[0]!.id === FIRST_OBJECT_ID && objects[0]!.visible && !objects[0]!.offset && !objects[0]!.stack;
  return {
    model: model.ref, ...(one ? {} : { objects }), lattice: stringifyLattice(lattice), ...several, subdivision: model.subdivision, fit: { ...s.fit },
    ...pins, ...(locks ? { locks } : {}), ...(animation !== undefined ? { animation } : {}), ...(s.weights ? { weights: s.weights } : {}),
  };
}
