/**
 * The modal transform's state machine (Blender's G / R / S), pure: which transform, which constraint,
 * the typed number, and what a key press does to them. The tool (modalTransform.ts) feeds it keys and
 * turns the state plus the mouse into a matrix (modalMath.ts).
 */
export type ModalKind = 'grab' | 'rotate' | 'scale';
export type ConstraintSpace = 'world' | 'local';

/** An axis (move along / rotate about / scale along it) or a plane (the two axes other than `axis`). */
export interface Constraint {
  axis: 0 | 1 | 2;
  plane: boolean;
  space: ConstraintSpace;
}

export interface ModalState {
  kind: ModalKind;
  constraint: Constraint | null;
  /** What the user typed ('' for none): digits, one '.', a leading '-'. */
  typed: string;
}

export interface ModalKey {
  code: string;
  key: string;
  shiftKey: boolean;
}

export type ModalEffect = 'update' | 'confirm' | 'cancel' | 'radius-up' | 'radius-down' | 'ignored';

export function startModal(kind: ModalKind): ModalState {
  return { kind, constraint: null, typed: '' };
}

const AXIS_CODES: Readonly<Record<string, 0 | 1 | 2>> = { KeyX: 0, KeyY: 1, KeyZ: 2 };
const KIND_CODES: Readonly<Record<string, ModalKind>> = { KeyG: 'grab', KeyR: 'rotate', KeyS: 'scale' };

/**
 * Blender's cycle: X -> world X -> (X again) lattice-local X -> (again) no constraint. Shift+X does the
 * same for the plane normal to X. Another axis or plane starts over at world.
 */
export function cycleConstraint(current: Constraint | null, axis: 0 | 1 | 2, plane: boolean): Constraint | null {
  if (!current || current.axis !== axis || current.plane !== plane) return { axis, plane, space: 'world' };
  return current.space === 'world' ? { axis, plane, space: 'local' } : null;
}

/** Typing: digits, '.', '-' (toggles the sign, anywhere), Backspace. Returns the new text or null (not a number key). */
export function typeKey(typed: string, key: string): string | null {
  if (key === 'Backspace') return typed.slice(0, -1);
  if (key === '-') return typed.startsWith('-') ? typed.slice(1) : `-${typed}`;
  if (key === '.' || key === ',') return typed.includes('.') ? typed : `${typed === '' || typed === '-' ? `${typed}0` : typed}.`;
  if (/^[0-9]$/.test(key)) return typed + key;
  return null;
}

/** The typed amount, or null while nothing usable is typed ('' or '-'). */
export function typedValue(typed: string): number | null {
  if (typed === '' || typed === '-') return null;
  const v = Number(typed.endsWith('.') ? typed.slice(0, -1) : typed);
  return Number.isFinite(v) ? v : null;
}

/** One key during a modal transform: the new state and what the tool should do. */
export function modalKey(state: ModalState, e: ModalKey): { state: ModalState; effect: ModalEffect } {
  if (e.key === 'Enter' || e.code === 'NumpadEnter') return { state, effect: 'confirm' };
  if (e.key === 'Escape') return { state, effect: 'cancel' };
  if (e.key === ']' || e.code === 'BracketRight' || e.key === 'PageUp') return { state, effect: 'radius-up' };
  if (e.key === '[' || e.code === 'BracketLeft' || e.key === 'PageDown') return { state, effect: 'radius-down' };
  const axis = AXIS_CODES[e.code];
  if (axis !== undefined) return { state: { ...state, constraint: cycleConstraint(state.constraint, axis, e.shiftKey) }, effect: 'update' };
  const kind = KIND_CODES[e.code];
  if (kind !== undefined) return kind === state.kind ? { state, effect: 'ignored' } : { state: { ...state, kind, typed: '' }, effect: 'update' };
  const key = e.code === 'NumpadSubtract' ? '-' : e.code === 'NumpadDecimal' ? '.' : e.key;
  const typed = typeKey(state.typed, key);
  if (typed !== null) return { state: { ...state, typed }, effect: 'update' };
  return { state, effect: 'ignored' };
}

const VERB: Record<ModalKind, string> = { grab: 'Grab', rotate: 'Rotate', scale: 'Scale' };
const AXES = ['X', 'Y', 'Z'];

export function constraintText(c: Constraint | null): string {
  if (!c) return 'free';
  const name = c.plane ? `plane ${AXES.filter((_, a) => a !== c.axis).join('')}` : `along ${AXES[c.axis]}`;
  return `${name} (${c.space === 'world' ? 'world' : 'lattice'})`;
}

/**
 * The header/status line: verb, constraint, the amount (typed text with a caret while typing, else what
 * the mouse gives), and the keys.
 */
export function modalHeader(state: ModalState, amount: string, proportional: { radius: number } | null): string {
  const value = state.typed !== '' ? `[${state.typed}|]` : amount;
  const prop = proportional ? ` · proportional r=${proportional.radius.toFixed(3)} ([ ] or wheel)` : '';
  return `${VERB[state.kind]} ${constraintText(state.constraint)}: ${value}${prop}`
    + ' · X/Y/Z axis (again: lattice), Shift+X/Y/Z plane · type a number · Ctrl snap · Enter done · Esc cancel';
}
