// The names of the keys that do an action, read off the keymap itself (keyBinding over every key it could
// mean), so tooltips and the help overlay name today's keys and cannot drift from them again.
import { keyBinding, type KeyAction, type KeyPress } from './keymap.js';

/** One key that does an action: how the help writes it, and the press it stands for. */
export interface KeyName {
  readonly name: string;
  readonly press: KeyPress;
}

const LETTERS = [...'abcdefghijklmnopqrstuvwxyz'];
const NAMED: readonly [string, string][] = [
  [' ', 'Space'], ['ArrowLeft', '←'], ['ArrowRight', '→'], ['ArrowUp', '↑'], ['ArrowDown', '↓'], ['Delete', 'Delete'],
  ['Backspace', 'Backspace'], ['Enter', 'Enter'], ['Tab', 'Tab'], ['Escape', 'Escape'], ['?', '?'],
];
const NUMPAD: readonly [string, string][] = [
  ...[...'0123456789'].map((d): [string, string] => [`Numpad${d}`, d]), ['NumpadDecimal', '.'],
];

function press(key: string, code: string, mods: Partial<KeyPress> = {}): KeyPress {
  return { key, code, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, target: null, ...mods };
}

/**
 * Every key the keymap could read, in the order the help lists alternatives. A press with a modifier is
 * listed only where the modifier changes the action (Shift+G is G; Ctrl+Shift+Z is not Ctrl+Z).
 */
function candidates(): { name: string; press: KeyPress; without?: KeyPress }[] {
  const out: { name: string; press: KeyPress; without?: KeyPress }[] = [];
  for (const l of LETTERS) out.push({ name: l.toUpperCase(), press: press(l, `Key${l.toUpperCase()}`) });
  for (const l of LETTERS) {
    out.push({ name: `Alt+${l.toUpperCase()}`, press: press(l, `Key${l.toUpperCase()}`, { altKey: true }), without: press(l, `Key${l.toUpperCase()}`) });
  }
  for (const l of LETTERS) {
    const ctrl = press(l, `Key${l.toUpperCase()}`, { ctrlKey: true });
    out.push({ name: `Ctrl+Shift+${l.toUpperCase()}`, press: press(l.toUpperCase(), `Key${l.toUpperCase()}`, { ctrlKey: true, shiftKey: true }), without: ctrl });
    out.push({ name: `Ctrl+${l.toUpperCase()}`, press: ctrl, without: press(l, `Key${l.toUpperCase()}`) });
  }
  for (const [code, digit] of NUMPAD) {
    const plain = press(digit, code);
    out.push({ name: `Numpad ${digit}`, press: plain });
    out.push({ name: `Ctrl+Numpad ${digit}`, press: press(digit, code, { ctrlKey: true }), without: plain });
  }
  for (const [key, name] of NAMED) out.push({ name, press: press(key, '') });
  return out;
}

function buildIndex(): ReadonlyMap<KeyAction, readonly KeyName[]> {
  const index = new Map<KeyAction, KeyName[]>();
  for (const c of candidates()) {
    const action = keyBinding(c.press)?.action;
    if (!action) continue;
    if (c.without && keyBinding(c.without)?.action === action) continue;
    const list = index.get(action) ?? [];
    list.push({ name: c.name, press: c.press });
    index.set(action, list);
  }
  return index;
}

/** Built once from the keymap (which does not change while the page runs). */
const INDEX = buildIndex();

/** The keys that do `action` (none for an action only a button or the mouse starts). */
export function keysOf(action: KeyAction): readonly KeyName[] {
  return INDEX.get(action) ?? [];
}

/** "W", "F or Numpad .", "" for an action without a key. */
export function keyText(action: KeyAction): string {
  return keysOf(action).map((k) => k.name).join(' or ');
}

/**
 * Keys of parallel actions ("grab / rotate / scale"): "G / R / S", "Alt+X / Y / Z", "Numpad 1 / 3 / 7" —
 * a prefix all of them share is written once.
 */
export function keyGroup(actions: readonly KeyAction[]): string {
  const texts = actions.map(keyText);
  if (texts.length < 2 || actions.some((a) => keysOf(a).length !== 1)) return texts.join(' / ');
  const first = texts[0]!;
  let cut = 0;
  for (let i = 0; i < first.length; i++) {
    if ((first[i] === ' ' || first[i] === '+') && texts.every((t) => t.startsWith(first.slice(0, i + 1)))) cut = i + 1;
  }
  return [first, ...texts.slice(1).map((t) => t.slice(cut))].join(' / ');
}

/** Every key name the keymap knows (a tooltip naming one of these must take it from here). */
export function allKeyNames(): readonly string[] {
  return [...INDEX.values()].flat().map((k) => k.name);
}
