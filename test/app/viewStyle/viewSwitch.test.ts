import { describe, expect, it } from 'vitest';
import { fitLattice, type Lattice } from '../../../src/core/index.js';
import { ViewSwitch } from '../../../src/app/viewStyle/viewSwitch.js';
import type { ViewStyle } from '../../../src/app/viewStyle/viewStyle.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

describe('ViewSwitch.mirrorAxis', () => {
  it('mirrors across the chosen axis on a box; on a cylinder or sphere across θ ↦ −θ (index axis 1, j around)', () => {
    const points = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1];
    let lattice: Lattice = fitLattice(points, { counts: [3, 3, 3] });
    const style = { settings: { mirror: true, mirrorAxis: 'y' } } as unknown as ViewStyle;
    const view = new ViewSwitch(style, { model: () => null, lattice: () => lattice, deformAll: () => {} }, createEditorEvents());
    expect(view.mirrorAxis).toBe(1);
    style.settings.mirrorAxis = 'z';
    lattice = fitLattice(points, { shape: 'cylinder' });
    expect(view.mirrorAxis).toBe(1);
    lattice = fitLattice(points, { shape: 'sphere' });
    expect(view.mirrorAxis).toBe(1);
    style.settings.mirror = false;
    expect(view.mirrorAxis).toBeNull();
  });
});
