/** What a key press asks the editor to do. */
export type KeyAction =
  | 'undo' | 'redo' | 'toggleHelp' | 'escape' | 'selectAll' | 'selectNone'
  | 'gizmoTranslate' | 'gizmoRotate' | 'gizmoScale' | 'boxSelect' | 'toggleMirror' | 'frame'
  | 'toggleSurfaceTool' | 'pinHovered'
  | 'modalGrab' | 'modalRotate' | 'modalScale' | 'toggleProportional' | 'lockX' | 'lockY' | 'lockZ'
  | 'viewFront' | 'viewBack' | 'viewRight' | 'viewLeft' | 'viewTop' | 'viewBottom' | 'toggleOrtho' | 'frameSelected'

  | TimelineKeyAction;

/** The timeline's keys (Blender's): Space play/pause, ←/→ a frame, K or I set key, Alt+K or Delete delete it. */
export type TimelineKeyAction = 'playPause' | 'stepBack' | 'stepForward' | 'setKey' | 'deleteKey';

/** The parts of a KeyboardEvent the mapping reads (so it is testable without a DOM). */
export interface KeyPress {
  key: string;
  code: string;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
  altKey: boolean;
  target?: { tagName?: string; isContentEditable?: boolean; type?: string } | null;
}

export interface KeyBinding {
  action: KeyAction;
  /** The browser's own meaning of the key (its undo, Alt menus) must not run as well. */
  preventDefault: boolean;
}

/**
 * Letter keys by physical position (Alt+A types 'å' on a Mac; layouts differ), like Blender's keymap.
 * G / R / S are Blender's modal grab/rotate/scale; the gizmo modes sit on Maya's W / E with scale moved
 * one key right to T (R is rotate).
 */
const LETTERS: Readonly<Record<string, KeyAction>> = {
  a: 'selectAll', g: 'modalGrab', r: 'modalRotate', s: 'modalScale', w: 'gizmoTranslate', e: 'gizmoRotate',
  t: 'gizmoScale', b: 'boxSelect', m: 'toggleMirror', f: 'frameSelected', o: 'toggleProportional',
  d: 'toggleSurfaceTool', p: 'pinHovered', // D: direct (surface) tool; P: pin the hovered surface point
  k: 'setKey', i: 'setKey', // timeline: key the lattice at the playhead
};

/** Alt+X / Y / Z toggle the axis lock of the selected points. */
const ALT_LETTERS: Readonly<Record<string, KeyAction>> = { a: 'selectNone', x: 'lockX', y: 'lockY', z: 'lockZ' };

/** Numpad views (Blender): 1 front, 3 right, 7 top; Ctrl for the opposite side; 5 ortho; . frame selected. */
const NUMPAD: Readonly<Record<string, [KeyAction, KeyAction]>> = {
  Numpad1: ['viewFront', 'viewBack'], Numpad3: ['viewRight', 'viewLeft'], Numpad7: ['viewTop', 'viewBottom'],
  Numpad5: ['toggleOrtho', 'toggleOrtho'], NumpadDecimal: ['frameSelected', 'frameSelected'],
};

/** Named keys (KeyboardEvent.key) without modifiers; Space and arrows must not scroll or press a button. */
const NAMED: Readonly<Record<string, KeyAction>> = {
  ' ': 'playPause', ArrowLeft: 'stepBack', ArrowRight: 'stepForward', Delete: 'deleteKey',
};

function isTextField(t: KeyPress['target']): boolean {
  if (!t) return false;
  return t.tagName === 'TEXTAREA' || !!t.isContentEditable
    || (t.tagName === 'INPUT' && !['checkbox', 'button', 'range'].includes(t.type ?? ''));
}

/** The editor's shortcut for a key press, or null when the key is not the editor's. */
export function keyBinding(e: KeyPress): KeyBinding | null {
  // typing a number in the panel: keys belong to the field (its own undo too)
  if (isTextField(e.target)) return null;
  const key = e.key;
  const ctrl = e.ctrlKey || e.metaKey;
  // a focused dropdown uses letters to pick options: only the Ctrl shortcuts and Escape reach the editor
  if (e.target?.tagName === 'SELECT' && !ctrl && key !== 'Escape') return null;
  const pad = NUMPAD[e.code];
  if (pad) return { action: pad[ctrl ? 1 : 0], preventDefault: true };
  if (ctrl && (key === 'z' || key === 'Z')) return { action: e.shiftKey ? 'redo' : 'undo', preventDefault: true };
  if (ctrl && (key === 'y' || key === 'Y')) return { action: 'redo', preventDefault: true };
  if (ctrl) return null;
  if (key === '?') return { action: 'toggleHelp', preventDefault: false };
  if (key === 'Escape') return { action: 'escape', preventDefault: false };
  const k = e.code.startsWith('Key') ? e.code.slice(3).toLowerCase() : key.toLowerCase();
  if (e.altKey) {
    const alt = ALT_LETTERS[k];
    if (alt) return { action: alt, preventDefault: true };
    return k === 'k' ? { action: 'deleteKey', preventDefault: true } : null;
  }
  const named = NAMED[key];
  if (named) return { action: named, preventDefault: true };
  const action = LETTERS[k];
  return action ? { action, preventDefault: false } : null;
}
