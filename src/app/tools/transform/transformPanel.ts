import type GUI from 'lil-gui';
import { FALLOFF_SHAPES, type FalloffShape } from '../../pointEdit/falloff.js';
import type { LockAxis } from '../../pointEdit/locks.js';
import { PIVOT_MODES, type Orientation, type PivotMode, type TransformSettings } from './transformSettings.js';

/** What the panel's Transform folder reads and changes. */
export interface TransformPanelHost {
  readonly settings: TransformSettings;
  /** The radius in use (the set one or the default for this lattice). */
  radius(): number;
  settingsChanged(): void;
  isLocked(axis: LockAxis): boolean;
  setLock(axis: LockAxis, on: boolean): void;
  hasSelection(): boolean;
}

/**
 * The panel's "Transform" folder: proportional editing (on, falloff, radius), pivot, gizmo orientation,
 * and the x / y / z locks of the selected points; `labels` names the controls that carry a key (the
 * panel reads them off the keymap). Returns its refresh.
 */
export function addTransformFolder(gui: GUI, host: TransformPanelHost,
  labels: { proportional: string; lockX: string; lockY: string; lockZ: string }): () => void {
  const p = {
    proportional: false, falloff: 'smooth' as FalloffShape, radius: 1, pivot: 'median' as PivotMode,
    orientation: 'world' as Orientation, lockX: false, lockY: false, lockZ: false,
  };
  const f = gui.addFolder('Transform');
  const set = (changes: Partial<TransformSettings>) => { Object.assign(host.settings, changes); host.settingsChanged(); };
  f.add(p, 'proportional').name(labels.proportional).onChange((v: boolean) => set({ proportional: v }));
  f.add(p, 'falloff', [...FALLOFF_SHAPES]).name('falloff').onChange((v: FalloffShape) => set({ falloff: v }));
  const radius = f.add(p, 'radius', 0.001, 100).name('falloff radius').decimals(3)
    .onFinishChange((v: number) => { if (v > 0) set({ radius: v }); });
  radius.domElement.title = 'Mouse wheel or [ / ] during a transform';
  f.add(p, 'pivot', [...PIVOT_MODES]).name('pivot').onChange((v: PivotMode) => set({ pivot: v }));
  f.add(p, 'orientation', ['world', 'local']).name('gizmo axes').onChange((v: Orientation) => set({ orientation: v }));
  const locks = (['lockX', 'lockY', 'lockZ'] as const).map((key, axis) =>
    f.add(p, key).name(labels[key]).onChange((v: boolean) => host.setLock(axis as LockAxis, v)));
  f.close();
  return () => {
    Object.assign(p, {
      proportional: host.settings.proportional, falloff: host.settings.falloff, radius: host.radius(),
      pivot: host.settings.pivot, orientation: host.settings.orientation,
      lockX: host.isLocked(0), lockY: host.isLocked(1), lockZ: host.isLocked(2),
    });
    for (const c of locks) c.disable(!host.hasSelection());
    for (const c of f.controllers) c.updateDisplay();
  };
}
