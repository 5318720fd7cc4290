import { describe, expect, it } from 'vitest';
import { constraintText, cycleConstraint, modalHeader, modalKey, startModal, typedValue, typeKey, type ModalState } from '../../../../src/app/tools/modal/modalState.js';

const key = (code: string, k = '', shiftKey = false) => ({ code, key: k, shiftKey });
function run(state: ModalState, keys: { code: string; key: string; shiftKey: boolean }[]) {
  let s = state;
  const effects: string[] = [];
  for (const k of keys) { const r = modalKey(s, k); s = r.state; effects.push(r.effect); }
  return { state: s, effects };
}

describe('modal transform state', () => {
  it('X cycles world -> lattice-local -> off; Shift+X is the plane; another axis starts over', () => {
    let c = cycleConstraint(null, 0, false);
    expect(c).toEqual({ axis: 0, plane: false, space: 'world' });
    c = cycleConstraint(c, 0, false);
    expect(c).toEqual({ axis: 0, plane: false, space: 'local' });
    expect(cycleConstraint(c, 0, false)).toBeNull();
    expect(cycleConstraint(c, 1, false)).toEqual({ axis: 1, plane: false, space: 'world' });
    expect(cycleConstraint(c, 0, true)).toEqual({ axis: 0, plane: true, space: 'world' });
    expect(constraintText({ axis: 2, plane: true, space: 'world' })).toBe('plane XY (world)');
    expect(constraintText({ axis: 1, plane: false, space: 'local' })).toBe('along Y (lattice)');
  });

  it('number entry: digits, one point, minus toggles the sign, backspace', () => {
    expect(typeKey('', '5')).toBe('5');
    expect(typeKey('', '.')).toBe('0.');
    expect(typeKey('0.5', '.')).toBe('0.5');
    expect(typeKey('0.5', '-')).toBe('-0.5');
    expect(typeKey('-0.5', '-')).toBe('0.5');
    expect(typeKey('-', '.')).toBe('-0.');
    expect(typeKey('12', 'Backspace')).toBe('1');
    expect(typeKey('12', 'a')).toBeNull();
    expect(typedValue('')).toBeNull();
    expect(typedValue('-')).toBeNull();
    expect(typedValue('0.')).toBe(0);
    expect(typedValue('-2.5')).toBe(-2.5);
  });

  it('G X 0 . 5 Enter: constraint, typed 0.5, confirm; Esc cancels; [ ] the radius; R switches kind', () => {
    const r = run(startModal('grab'), [key('KeyX', 'x'), key('Digit0', '0'), key('Period', '.'), key('Digit5', '5'), key('Enter', 'Enter')]);
    expect(r.state).toEqual({ kind: 'grab', constraint: { axis: 0, plane: false, space: 'world' }, typed: '0.5' });
    expect(r.effects).toEqual(['update', 'update', 'update', 'update', 'confirm']);
    expect(modalKey(r.state, key('Escape', 'Escape')).effect).toBe('cancel');
    expect(modalKey(r.state, key('NumpadEnter', 'Enter')).effect).toBe('confirm');
    expect(modalKey(r.state, key('BracketRight', ']')).effect).toBe('radius-up');
    expect(modalKey(r.state, key('BracketLeft', '[')).effect).toBe('radius-down');
    expect(modalKey(r.state, key('NumpadSubtract', '-')).state.typed).toBe('-0.5');
    const switched = modalKey(r.state, key('KeyR', 'r'));
    expect(switched.state.kind).toBe('rotate');
    expect(switched.state.typed).toBe('');
    expect(modalKey(r.state, key('KeyG', 'g')).effect).toBe('ignored');
    expect(modalKey(r.state, key('KeyQ', 'q')).effect).toBe('ignored');
    const plane = run(startModal('scale'), [key('KeyZ', 'Z', true)]);
    expect(plane.state.constraint).toEqual({ axis: 2, plane: true, space: 'world' });
  });

  it('the header shows the verb, the constraint and the typed amount with a caret', () => {
    const s: ModalState = { kind: 'grab', constraint: { axis: 0, plane: false, space: 'world' }, typed: '0.5' };
    expect(modalHeader(s, 'D 0 0 0', null)).toMatch(/^Grab along X \(world\): \[0\.5\|\]/);
    expect(modalHeader({ ...s, typed: '' }, 'D 1 2 3', { radius: 0.5 })).toMatch(/: D 1 2 3 · proportional r=0\.500/);
  });
});
