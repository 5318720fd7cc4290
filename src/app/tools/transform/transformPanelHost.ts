import type { Lattice } from '../../../core/index.js';
import type { TransformPanelHost } from './transformPanel.js';
import { effectiveRadius } from './transformSettings.js';
import type { TransformTools } from './transformTools.js';

/** The panel's Transform folder over the transform kit: settings, the radius in use, locks. */
export function transformPanelHost(
  tools: Pick<TransformTools, 'settings' | 'isLocked' | 'setLock'>,
  lattice: () => Lattice | null,
  hasSelection: () => boolean,
  settingsChanged: () => void,
): TransformPanelHost {
  return {
    settings: tools.settings,
    radius: () => {
      const l = lattice();
      return l ? effectiveRadius(tools.settings, l.frame) : 1;
    },
    settingsChanged,
    isLocked: (axis) => tools.isLocked(axis),
    setLock: (axis, on) => tools.setLock(axis, on),
    hasSelection,
  };
}
