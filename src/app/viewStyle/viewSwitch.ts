import type { Lattice } from '../../core/index.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { SceneModel } from '../model/sceneModel.js';
import type { Axis } from '../shared/latticeEdits.js';
import type { ViewSettings } from './viewSettings.js';
import type { ViewStyle } from './viewStyle.js';

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;

/** What switching the view reads and does. */
export interface ViewSwitchHost {
  model(): SceneModel | null;
  lattice(): Lattice | null;
  /** Evaluates every point again (volume colours come from the full evaluation). */
  deformAll(): void;
}

/**
 * The view settings as the person switches them (not undoable, autosaved): applies them over the scene,
 * re-styles each model that comes in, and lends exports the model's own looks for a while.
 */
export class ViewSwitch {
  constructor(private readonly style: ViewStyle, private readonly host: ViewSwitchHost, private readonly events: EditorEventHub) {
    events.on('modelInstalled', () => this.apply());
  }

  get settings(): ViewSettings { return this.style.settings; }

  /**
   * The mirror plane's axis when mirror editing is on, else null. On a cylinder or sphere the mirror is
   * θ ↦ −θ (shapedMirror.ts) whatever axis is chosen: 1, the index axis it reverses (j around).
   */
  get mirrorAxis(): Axis | null {
    if (!this.settings.mirror) return null;
    if ((this.host.lattice()?.shape.kind ?? 'box') !== 'box') return 1;
    return AXIS_INDEX[this.settings.mirrorAxis];
  }

  apply(): void {
    this.style.apply(this.host.model(), this.host.lattice());
    this.events.emit('renderRequested');
  }

  /** Weight paint mode's heat map on or off (not a saved setting: the mode itself is not saved). */
  setHeat(on: boolean): void {
    if (this.style.heat === on) return;
    this.style.heat = on;
    this.apply();
  }

  /** Changes view settings; emits `committed` (the autosave keeps them, the panel shows them). */
  set(changes: Partial<ViewSettings>): void {
    const colorsBefore = this.settings.volumeColors;
    Object.assign(this.settings, changes);
    this.apply();
    if (this.settings.volumeColors !== colorsBefore && this.host.model()) this.host.deformAll();
    this.events.emit('committed');
  }

  /** Runs `work` (an export) with each material's own look, then puts the view style back. */
  async withOwnLooks<T>(work: () => Promise<T>): Promise<T> {
    const model = this.host.model();
    if (model) this.style.restoreOwnLooks(model);
    try { return await work(); } finally { this.apply(); }
  }

  dispose(): void {
    this.style.dispose();
  }
}
