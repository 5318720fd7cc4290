import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice } from '../../../src/core/index.js';
import { createSceneModel, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { backendRequestFrom } from '../../../src/app/scene/backendChoice.js';
import { ViewStyle } from '../../../src/app/viewStyle/viewStyle.js';
import { EvaluationPointsHelper } from '../../../src/three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../../../src/three/LatticeHelper.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { GpuDeformBackend } from '../../../src/three/backends/gpu/GpuDeformBackend.js';
import { LOCAL_ATTRIBUTE } from '../../../src/three/backends/gpu/materialPatcher.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

async function setup() {
  const ref = { kind: 'builtin', name: 'teapot' } as const;
  const model = createSceneModel(ref, await loadModelContent(ref), 0, new GpuDeformBackend());
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
  model.deformer.bind(lattice);
  const style = new ViewStyle({ lattice: new LatticeHelper(), evalPoints: new EvaluationPointsHelper(4) });
  const events = createEditorEvents();
  const bound = new BoundModel(new THREE.Scene(), events);
  events.on('modelInstalled', () => style.apply(bound.model, bound.latticeOrNull));
  bound.install(model, lattice);
  return { model, lattice, style, bound };
}

describe('view style on the GPU backend', () => {
  it('styles the patched copies (x-ray, wireframe, volume colours) and gives exports the own look', async () => {
    const { model, lattice, style } = await setup();
    const [mesh, original] = [...model.materials][0]!;
    const own = original as THREE.MeshStandardMaterial;
    expect(mesh.material).not.toBe(own);
    expect(mesh.material).toBe(model.deformer.materialFor(mesh, own));
    Object.assign(style.settings, { opacity: 0.35, wireframe: true });
    style.apply(model, lattice);
    const shown = mesh.material as THREE.MeshStandardMaterial;
    expect(shown).toBe(model.deformer.materialFor(mesh, own)); // still the deforming copy
    expect([shown.opacity, shown.transparent, shown.depthWrite, shown.wireframe]).toEqual([0.35, true, false, true]);
    style.settings.volumeColors = true;
    style.apply(model, lattice);
    const volume = mesh.material as THREE.MeshStandardMaterial;
    expect(volume).not.toBe(shown);
    expect(volume.vertexColors).toBe(true); // a patched copy of the volume-colour material
    expect(volume.opacity).toBeCloseTo(0.35, 9);
    style.restoreOwnLooks(model);
    expect(mesh.material).toBe(shown); // exports: the copy, with the model's own look
    expect([shown.opacity, shown.transparent, shown.wireframe]).toEqual([1, false, false]);
    style.dispose();
  });

  it('switchBackend rebuilds the model on the CPU from its rest geometry, same shape', async () => {
    const { model, lattice, bound } = await setup();
    bound.moved(moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(1, 2, 1)], [0.3, 0.2, -0.1]));
    bound.deformPending();
    const gpuShape = model.deformer.deformedPositionsInRoot();
    bound.switchBackend(new CpuDeformBackend());
    expect(model.deformer.inShader).toBe(false);
    const [mesh] = [...model.materials][0]!;
    expect(mesh.geometry.getAttribute(LOCAL_ATTRIBUTE)).toBeUndefined();
    expect(model.deformer.deformedPositionsInRoot()).toEqual(gpuShape); // the CPU's full evaluation, bit for bit
    bound.switchBackend(new GpuDeformBackend());
    expect(model.deformer.deformedPositionsInRoot()).toEqual(gpuShape);
  });

  it('reads ?backend=cpu|gpu; anything else is auto', () => {
    expect(backendRequestFrom('?testHook&backend=cpu')).toBe('cpu');
    expect(backendRequestFrom('?backend=gpu')).toBe('gpu');
    expect(backendRequestFrom('?backend=webgpu')).toBe('auto');
    expect(backendRequestFrom('')).toBe('auto');
  });
});
