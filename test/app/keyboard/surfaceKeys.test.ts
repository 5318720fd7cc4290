import { describe, expect, it } from 'vitest';
import { keyBinding, type KeyPress } from '../../../src/app/keyboard/keymap.js';

const press = (key: string, extra: Partial<KeyPress> = {}): KeyPress => ({
  key, code: `Key${key.toUpperCase()}`, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, target: { tagName: 'CANVAS' }, ...extra,
});

describe('surface tool keys', () => {
  it('D toggles the surface tool, P pins the hovered point, by physical key', () => {
    expect(keyBinding(press('d'))?.action).toBe('toggleSurfaceTool');
    expect(keyBinding(press('D'))?.action).toBe('toggleSurfaceTool');
    expect(keyBinding(press('p'))?.action).toBe('pinHovered');
    expect(keyBinding({ ...press('π'), code: 'KeyP' })?.action).toBe('pinHovered');
  });

  it('leaves them to text fields and to Ctrl', () => {
    expect(keyBinding(press('d', { target: { tagName: 'INPUT', type: 'text' } }))).toBeNull();
    expect(keyBinding(press('p', { ctrlKey: true }))).toBeNull();
  });
});
