import { describe, expect, it } from 'vitest';
import { keyBinding, type KeyPress } from '../../../src/app/keyboard/keymap.js';

function press(key: string, extra: Partial<KeyPress> = {}): KeyPress {
  const code = /^[a-z]$/i.test(key) ? `Key${key.toUpperCase()}` : '';
  return { key, code, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, target: { tagName: 'CANVAS' }, ...extra };
}

describe('keyBinding', () => {
  it('maps the letter shortcuts by physical key', () => {
    expect(keyBinding(press('a'))?.action).toBe('selectAll');
    expect(keyBinding(press('g'))?.action).toBe('modalGrab');
    expect(keyBinding(press('r'))?.action).toBe('modalRotate');
    expect(keyBinding(press('s'))?.action).toBe('modalScale');
    expect(keyBinding(press('w'))?.action).toBe('gizmoTranslate');
    expect(keyBinding(press('e'))?.action).toBe('gizmoRotate');
    expect(keyBinding(press('t'))?.action).toBe('gizmoScale');
    expect(keyBinding(press('o'))?.action).toBe('toggleProportional');
    expect(keyBinding(press('b'))?.action).toBe('boxSelect');
    expect(keyBinding(press('m'))?.action).toBe('toggleMirror');
    expect(keyBinding(press('F'))?.action).toBe('frameSelected');
    // another layout types another character on the same physical key
    expect(keyBinding({ ...press('a'), key: 'q' })?.action).toBe('selectAll');
    expect(keyBinding(press('x'))).toBeNull();
  });

  it('Ctrl/Cmd+Z undoes, with Shift redoes, Ctrl+Y redoes, and the browser default is stopped', () => {
    expect(keyBinding(press('z', { ctrlKey: true }))).toEqual({ action: 'undo', preventDefault: true });
    expect(keyBinding(press('Z', { metaKey: true, shiftKey: true }))).toEqual({ action: 'redo', preventDefault: true });
    expect(keyBinding(press('y', { ctrlKey: true }))).toEqual({ action: 'redo', preventDefault: true });
    expect(keyBinding(press('a', { ctrlKey: true }))).toBeNull(); // Ctrl+A stays the browser's
  });

  it('Alt+A (which types å on a Mac) selects none; other Alt keys are left alone', () => {
    expect(keyBinding({ ...press('a', { altKey: true }), key: 'å' })).toEqual({ action: 'selectNone', preventDefault: true });
    expect(keyBinding(press('g', { altKey: true }))).toBeNull();
  });

  it('Alt+X / Y / Z toggle the axis locks', () => {
    expect(keyBinding(press('x', { altKey: true }))).toEqual({ action: 'lockX', preventDefault: true });
    expect(keyBinding(press('y', { altKey: true }))?.action).toBe('lockY');
    expect(keyBinding(press('z', { altKey: true }))?.action).toBe('lockZ');
  });

  it('numpad views by code (Ctrl: the opposite side), 5 ortho, . frame selected; the digit row is not a view', () => {
    const pad = (code: string, ctrlKey = false) => keyBinding({ ...press('1'), code, ctrlKey });
    expect(pad('Numpad1')).toEqual({ action: 'viewFront', preventDefault: true });
    expect(pad('Numpad1', true)?.action).toBe('viewBack');
    expect(pad('Numpad3')?.action).toBe('viewRight');
    expect(pad('Numpad3', true)?.action).toBe('viewLeft');
    expect(pad('Numpad7')?.action).toBe('viewTop');
    expect(pad('Numpad7', true)?.action).toBe('viewBottom');
    expect(pad('Numpad5')?.action).toBe('toggleOrtho');
    expect(pad('NumpadDecimal')?.action).toBe('frameSelected');
    expect(pad('Digit1')).toBeNull();
  });

  it('? and Escape', () => {
    expect(keyBinding(press('?', { shiftKey: true }))?.action).toBe('toggleHelp');
    expect(keyBinding(press('Escape'))?.action).toBe('escape');
  });

  it('leaves keys to text fields, and letters to a focused dropdown', () => {
    const input = { tagName: 'INPUT', type: 'text' };
    expect(keyBinding(press('a', { target: input }))).toBeNull();
    expect(keyBinding(press('z', { ctrlKey: true, target: input }))).toBeNull(); // the field's own undo
    expect(keyBinding(press('a', { target: { tagName: 'TEXTAREA' } }))).toBeNull();
    expect(keyBinding(press('a', { target: { tagName: 'DIV', isContentEditable: true } }))).toBeNull();
    // checkboxes and buttons are not text fields: shortcuts still work after clicking one
    expect(keyBinding(press('a', { target: { tagName: 'INPUT', type: 'checkbox' } }))?.action).toBe('selectAll');
    const select = { tagName: 'SELECT' };
    expect(keyBinding(press('g', { target: select }))).toBeNull();
    expect(keyBinding(press('Escape', { target: select }))?.action).toBe('escape');
    expect(keyBinding(press('z', { ctrlKey: true, target: select }))?.action).toBe('undo');
  });
});

describe('timeline keys', () => {
  it('Space plays, arrows step, K and I key, Alt+K and Delete delete; all keep the browser out', () => {
    expect(keyBinding(press(' '))).toEqual({ action: 'playPause', preventDefault: true });
    expect(keyBinding(press('ArrowLeft'))?.action).toBe('stepBack');
    expect(keyBinding(press('ArrowRight'))?.action).toBe('stepForward');
    expect(keyBinding(press('k'))?.action).toBe('setKey');
    expect(keyBinding(press('i'))?.action).toBe('setKey');
    expect(keyBinding(press('k', { altKey: true }))).toEqual({ action: 'deleteKey', preventDefault: true });
    expect(keyBinding(press('Delete'))?.action).toBe('deleteKey');
  });

  it('leaves them to text fields and dropdowns', () => {
    expect(keyBinding(press(' ', { target: { tagName: 'INPUT', type: 'number' } }))).toBeNull();
    expect(keyBinding(press('ArrowLeft', { target: { tagName: 'INPUT', type: 'text' } }))).toBeNull();
    expect(keyBinding(press('ArrowLeft', { target: { tagName: 'SELECT' } }))).toBeNull();
  });
});
