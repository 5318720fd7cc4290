import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice } from '../../../src/core/index.js';
import { AnimationFiles } from '../../../src/app/files/animationFiles.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { SceneModel } from '../../../src/app/model/sceneModel.js';

describe('Export GLB (animated)', () => {
  it('refuses a scene with lattice stacks (its morph targets bake one lattice) with one error line, writing nothing', async () => {
    const lattice = fitLattice([0, 0, 0, 1, 1, 1], { counts: [2, 2, 2] });
    const animation = createAnimation({ lattice, keys: [{ time: 0, points: lattice.points }] });
    const events = createEditorEvents();
    const said: string[] = [];
    events.on('error', (t) => said.push(t));
    let exported = false;
    const model = { ref: { kind: 'builtin', name: 'teapot' }, stacked: true } as unknown as SceneModel;
    const files = new AnimationFiles({ model: () => model, animation: () => animation, withOwnLooks: async (w) => { exported = true; return w(); } }, events);
    await files.exportGlb();
    expect(said).toEqual(['Export GLB (animated): the scene has several lattices; only a one-lattice scene is baked (Export GLB writes the current pose)']);
    expect(exported).toBe(false);
  });
});
