// Tooltips and the `?` overlay name the keys the keymap gives an action today (issue item 17: the
// toolbar's Move/Rotate/Scale said G/R/S after those became modal transforms and the gizmo moved to W/E/T).
import { describe, expect, it } from 'vitest';
import { keyBinding, type KeyAction, type KeyPress } from '../../../src/app/keyboard/keymap.js';
import { allKeyNames, keyGroup, keysOf, keyText } from '../../../src/app/keyboard/keyNames.js';
import { KeyboardShortcuts, type ShortcutTarget } from '../../../src/app/keyboard/keyboard.js';
import { editorToolbarItems, type ToolbarHost } from '../../../src/app/ui/editorToolbar.js';
import { helpKeys, SHORTCUTS } from '../../../src/app/overlays/help.js';
import { TIPS } from '../../../src/app/ui/tips.js';

type Call = [string, unknown[]];

/** An object whose every method records its call (and returns undefined). */
function recorder<T>(calls: Call[]): T {
  return new Proxy({}, { get: (_, name) => (...args: unknown[]) => { calls.push([String(name), args]); } }) as T;
}

/** What pressing `press` asks of the editor, through the real listener. */
function pressed(press: KeyPress): Call[] {
  const calls: Call[] = [];
  const target = new EventTarget();
  const shortcuts = new KeyboardShortcuts(target, recorder<ShortcutTarget>(calls));
  const { target: _ignored, ...fields } = press;
  target.dispatchEvent(Object.assign(new Event('keydown'), fields));
  shortcuts.dispose();
  // the same request under the toolbar host's name (B starts box mode; F frames the lattice with none selected)
  return calls.map(([name, args]): Call =>
    name === 'startBoxSelect' ? ['setBoxMode', [true]] : name === 'frameSelected' ? ['frame', []] : [name, args]);
}

/** Every KeyAction (the type's members; a new one must be added here to be checked). */
const ACTIONS = (['undo', 'redo', 'toggleHelp', 'escape', 'selectAll', 'selectNone', 'gizmoTranslate', 'gizmoRotate', 'gizmoScale', 'boxSelect',
    'toggleMirror', 'frame', 'toggleSurfaceTool', 'pinHovered', 'modalGrab', 'modalRotate', 'modalScale', 'toggleProportional',
    'lockX', 'lockY', 'lockZ', 'viewFront', 'viewBack', 'viewRight', 'viewLeft', 'viewTop', 'viewBottom', 'toggleOrtho', 'frameSelected',
    'playPause', 'stepBack', 'stepForward', 'setKey', 'deleteKey'] as const satisfies readonly KeyAction[]);

describe('keysOf', () => {
  it('lists exactly keys the keymap maps to the action', () => {
    for (const action of ACTIONS) {
      for (const k of keysOf(action)) expect(keyBinding(k.press)?.action, `${k.name} does ${action}`).toBe(action);
    }
    expect(keyText('gizmoTranslate')).toBe('W');
    expect(keyGroup(['modalGrab', 'modalRotate', 'modalScale'])).toBe('G / R / S');
    expect(keyGroup(['lockX', 'lockY', 'lockZ'])).toBe('Alt+X / Y / Z');
    expect(keyText('frame'), 'the toolbar-only "frame the lattice" has no key').toBe('');
  });
});

describe('toolbar tooltips', () => {
  const calls: Call[] = [];
  const items = editorToolbarItems(recorder<ToolbarHost>(calls), {} as HTMLElement);
  const buttons = items.flatMap((item) => ('caption' in item ? [] : [item]));
  // what a click asks for, without the state it reads first (boxMode() before toggling it, ...)
  const READS = new Set(['boxMode', 'gizmoMode', 'hasEdits', 'undoLabel', 'redoLabel']);
  const clicked = (run: () => void): Call[] => { calls.length = 0; run(); return calls.filter(([name]) => !READS.has(name)); };

  it('every button whose click does what a key does names that action, and its tooltip names the key', () => {
    const byKey = ACTIONS.flatMap((action) => keysOf(action).map((k) => ({ action, name: k.name, does: pressed(k.press) })));
    for (const b of buttons) {
      const does = clicked(b.run);
      const same = byKey.filter((k) => k.does.length > 0 && JSON.stringify(k.does) === JSON.stringify(does));
      if (same.length === 0) {
        expect(b.action, `${b.label}: no key does what it does`).toBeUndefined();
        continue;
      }
      expect(b.action, `${b.label} does what ${same.map((k) => k.name).join(', ')} does`).toBeDefined();
      expect(same.map((k) => k.action), `${b.label}'s action is the one its keys do`).toContain(b.action);
      expect(b.title, `${b.label}'s tooltip`).toContain(`(${keyText(b.action!)}`);
    }
  });

  it('Move / Rotate / Scale name the gizmo keys, not the modal G / R / S', () => {
    const title = (label: string) => buttons.find((b) => b.label === label)!.title;
    expect(title('Move')).toContain(`(${keyText('gizmoTranslate')})`);
    expect(title('Rotate')).toContain(`(${keyText('gizmoRotate')})`);
    expect(title('Scale')).toContain(`(${keyText('gizmoScale')})`);
    for (const label of ['Move', 'Rotate', 'Scale']) expect(title(label)).not.toMatch(/\((G|R|S)\)/);
  });

  it('panel tooltips with a key take it from the keymap', () => {
    expect(TIPS.boxMode).toContain(`key ${keyText('boxSelect')};`);
    expect(TIPS.mirror).toContain(`(key ${keyText('toggleMirror')})`);
    expect(TIPS.frame).toContain(`(${keyText('frameSelected')} `);
  });
});

describe('the ? overlay', () => {
  const names = new Set(allKeyNames());

  it('every entry\'s keys are its actions\' keys from the keymap; gestures name no keymap key', () => {
    for (const e of SHORTCUTS) {
      for (const a of e.actions ?? []) expect(keyText(a), `${e.what}: ${a} has a key`).not.toBe('');
      const fromKeymap = e.alternatives ? (e.actions ?? []).map(keyText).join(' or ') : keyGroup(e.actions ?? []);
      expect(helpKeys(e)).toBe([e.gesture, fromKeymap].filter(Boolean).join(' or '));
      for (const word of (e.gesture ?? '').split(/[\s/]+/)) expect(names.has(word), `"${e.gesture}" spells the key ${word} itself`).toBe(false);
    }
  });

  it('lists every key of the keymap', () => {
    const listed = new Set(SHORTCUTS.flatMap((e) => e.actions ?? []));
    for (const action of ACTIONS) if (keysOf(action).length > 0) expect(listed.has(action), `${action} (${keyText(action)}) is in the help`).toBe(true);
  });
});
