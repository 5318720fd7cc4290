import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice } from '../../../src/core/index.js';
import { createSceneModel, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { BackendSwitch, bindRefusal } from '../../../src/app/scene/backendSwitch.js';
import { GpuDeformBackend } from '../../../src/three/backends/gpu/GpuDeformBackend.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { BackendRequest } from '../../../src/app/scene/backendChoice.js';

/** A WebGL2 renderer's capabilities as gpuDeformSupport reads them (no GL context in Node). */
const renderer = { capabilities: { isWebGL2: true, maxVertexTextures: 16, maxTextureSize: 4096 } } as unknown as THREE.WebGLRenderer;

async function setup(request: BackendRequest) {
  const events = createEditorEvents();
  const status: string[] = [];
  events.on('status', (t) => status.push(t));
  const bound = new BoundModel(new THREE.Scene(), events);
  const stats = { backend: '' };
  const run = async (job: () => Promise<void>) => job();
  const switcher = new BackendSwitch({ renderer, bound, stats, run, working: async (_t, job) => job() }, events, request);
  const ref = { kind: 'builtin', name: 'box' } as const;
  const model = createSceneModel(ref, await loadModelContent(ref), 0, switcher.backend);
  const rest = model.deformer.restPositionsInRoot();
  const box = fitLattice(rest, { counts: [3, 3, 3] });
  model.deformer.bind(box);
  bound.install(model, box);
  return { bound, switcher, stats, status, rest, box };
}

describe('BackendSwitch with shaped lattices', () => {
  it('a cylinder the GPU refuses deforms on the CPU (status line); a box again goes back to the GPU', async () => {
    const { bound, switcher, stats, status, rest, box } = await setup('auto');
    expect(switcher.backend.name).toBe('gpu');
    const cylinder = fitLattice(rest, { shape: 'cylinder' });
    cylinder.setPoint(5, cylinder.getPoint(5).map((v) => v + 0.3) as [number, number, number]);
    // once the shader takes cylinders the model simply stays on the GPU
    const refused = bindRefusal(new GpuDeformBackend(), cylinder) !== null;
    bound.rebind(cylinder);
    const on = refused ? 'cpu' : 'gpu';
    expect([switcher.backend.name, stats.backend, bound.model!.deformer.inShader]).toEqual([on, on, !refused]);
    if (refused) expect(status.at(-1)).toMatch(/^Deforming the cylinder lattice on the CPU \(the GPU backend refuses it: shape "cylinder"/);
    // the model is deformed by the cylinder (on the CPU): against the core's evaluation
    const got = bound.model!.deformer.deformedPositionsInRoot();
    let worst = 0;
    for (let i = 0; i < rest.length; i += 3) {
      const e = cylinder.evaluate([rest[i]!, rest[i + 1]!, rest[i + 2]!]);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[i + c]! - e[c]!));
    }
    expect(worst).toBeLessThan(1e-5);
    bound.rebind(box);
    expect([switcher.backend.name, stats.backend, bound.model!.deformer.inShader]).toEqual(['gpu', 'gpu', true]);
    if (refused) expect(status.at(-1)).toBe('Back on the GPU: it takes this lattice');
    // a model loaded with a fresh fit (a box: null) after a shaped lattice moved it off the GPU goes back there
    bound.rebind(cylinder);
    expect(switcher.backendFor(null)?.name).toBe(refused ? 'gpu' : undefined);
    expect(switcher.backend.name).toBe('gpu');
  });

  it('asked for the CPU, a shaped lattice stays there silently; asking for the GPU then keeps it on the CPU and says why', async () => {
    const { bound, switcher, status, rest } = await setup('cpu');
    bound.rebind(fitLattice(rest, { shape: 'sphere' }));
    expect(switcher.backend.name).toBe('cpu');
    expect(status).toEqual([]);
    await switcher.switchTo('gpu');
    if (bindRefusal(new GpuDeformBackend(), bound.lattice) === null) return; // the shader takes spheres: nothing to fall back from
    expect(switcher.backend.name).toBe('cpu');
    expect(status.at(-1)).toMatch(/^The sphere lattice stays on the CPU/);
    // the GPU was asked for: a box goes there
    bound.rebind(fitLattice(rest, { counts: [3, 3, 3] }));
    expect(switcher.backend.name).toBe('gpu');
  });
});
