// Panel labels that name their key ("mirror (M)"), read off the keymap like the tooltips (keyNames.ts),
// so a key change renames them instead of leaving them wrong.
import type { KeyAction } from './keymap.js';
import { keysOf, keyText } from './keyNames.js';

export interface KeyLabel {
  /** What the control is, without the key. */
  readonly text: string;
  readonly action: KeyAction;
  /** "mirror (M)": the text and the first key that does the action (just the text if none does). */
  readonly label: string;
}

function keyLabel(text: string, action: KeyAction): KeyLabel {
  const key = keysOf(action)[0];
  return { text, action, label: key ? `${text} (${key.name})` : text };
}

/** Every panel control whose label names a key. */
export const KEY_LABELS = {
  boxMode: keyLabel('box select', 'boxSelect'),
  mirror: keyLabel('mirror', 'toggleMirror'),
  frame: keyLabel('Frame lattice', 'frameSelected'),
  help: keyLabel('Shortcuts', 'toggleHelp'),
  proportional: keyLabel('proportional', 'toggleProportional'),
  lockX: keyLabel('lock x', 'lockX'),
  lockY: keyLabel('lock y', 'lockY'),
  lockZ: keyLabel('lock z', 'lockZ'),
  surfaceTool: keyLabel('surface tool', 'toggleSurfaceTool'),
} as const satisfies Record<string, KeyLabel>;

/** The status bar's hint (right of the stats). */
export const STATUS_HINT = `Click a point · drag it or use the gizmo · Shift+drag: box select · ${keyText('toggleHelp')} shortcuts`;
