import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice } from '../../../src/core/index.js';
import { AnimationFiles } from '../../../src/app/files/animationFiles.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { SceneModel } from '../../../src/app/model/sceneModel.js';

describe('Export GLB (animated)', () => {
  it('refuses a scene with lattice stacks when its host gives no stacks to bake through, with one error line, writing nothing', async () => {
    const lattice = fitLattice([0, 0, 0, 1, 1, 1], { counts: [2, 2, 2] });
    const animation = createAnimation({ lattice, keys: [{ time: 0, points: lattice.points }] });
    const events = createEditorEvents();
    const said: string[] = [];
    events.on('error', (t) => said.push(t));
    let exported = false;
    const model = { ref: { kind: 'builtin', name: 'teapot' }, stacked: true } as unknown as SceneModel;
    const files = new AnimationFiles({ model: () => model, animation: () => animation, withOwnLooks: async (w) => { exported = true; return w(); } }, events);
    await files.exportGlb();
    expect(said).toEqual(['Export GLB (animated): the scene has several lattices and this editor cannot read its stacks (Export GLB writes the current pose)']);
    expect(exported).toBe(false);
  });

  it('a stacked scene with no keys on any lattice says so; nothing is baked', async () => {
    const lattice = fitLattice([0, 0, 0, 1, 1, 1], { counts: [2, 2, 2] });
    const events = createEditorEvents();
    const said: string[] = [];
    events.on('status', (t) => said.push(t));
    events.on('error', (t) => said.push(t));
    let exported = false;
    const model = { ref: { kind: 'builtin', name: 'teapot' }, stacked: true } as unknown as SceneModel;
    const files = new AnimationFiles({
      model: () => model, animation: () => null, withOwnLooks: async (w) => { exported = true; return w(); },
      stacks: () => ({ lattices: [{ id: 'L1', lattice, animation: null }, { id: 'L2', lattice, animation: null }], stackOf: () => ['L1', 'L2'] }),
    }, events);
    await files.exportGlb();
    expect(said).toEqual(['No animation yet: set keys (K) first; Export GLB in the File folder writes the current pose']);
    expect(exported).toBe(false);
  });
});
