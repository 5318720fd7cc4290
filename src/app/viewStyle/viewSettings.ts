/** What the View folder (and M for mirror) sets: not part of the document, not undoable, autosaved. */
export interface ViewSettings {
  wireframe: boolean;
  /** Model opacity; below 1 the model is see-through (x-ray) so points inside stay visible. */
  opacity: number;
  volumeColors: boolean;
  evalPoints: boolean;
  evalSpans: number;
  restGhost: boolean;
  latticeLines: boolean;
  pointSize: number;
  mirror: boolean;
  mirrorAxis: 'x' | 'y' | 'z';
}

export const DEFAULT_VIEW: ViewSettings = {
  wireframe: false, opacity: 1, volumeColors: false, evalPoints: false, evalSpans: 16,
  restGhost: false, latticeLines: true, pointSize: 11, mirror: false, mirrorAxis: 'x',
};

/** log2(det J) that maps to full blue/orange: 0.5 means full colour at ~0.71x / ~1.41x volume. */
export const VOLUME_COLOR_RANGE = 0.5;
