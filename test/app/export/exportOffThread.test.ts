// The off-thread export writes what the on-thread export writes, byte for byte: the worker's steps run
// here in-process (evaluateMeshes, the scene description through a structured clone as postMessage
// sends it, rebuildScene + writeModel, deformMeshBytes).
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, parseLattice, stringifyLattice, type Lattice } from '../../../src/core/index.js';
import { EXPORT_FORMATS, exportSceneModel, type ExportFormat } from '../../../src/app/export/exportSceneModel.js';
import { ExportCancelled, exportOffThread, type ExportProgress, type ExportRunner } from '../../../src/app/export/exportOffThread.js';
import { evaluateMeshes } from '../../../src/app/export/evaluateMeshes.js';
import { describeScene, rebuildScene } from '../../../src/app/assets/sceneArrays.js';
import { writeModel } from '../../../src/app/export/writeModel.js';
import { createBuiltinModel } from '../../../src/app/assets/builtinModels.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { disposeSceneModel, type SceneModel } from '../../../src/app/model/sceneModel.js';
import { createSceneModel } from '../../../src/app/scene/loadModel.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { deformMeshBytes } from '../../../src/io/meshBytes.js';
import { meshFormatOf } from '../../../src/io/meshFormat.js';
import { installNodeShims } from '../../assets/nodeShims.js';
import { createAnimation, parseAnimation, stringifyAnimation } from '../../../src/core/index.js';
import { bakeAnimatedGlb, exportAnimatedGlb, restCopy } from '../../../src/app/export/animatedExport.js';
import { writeRestGlb } from '../../../src/app/export/restGlb.js';

installNodeShims();

/** The worker's steps in-process; small chunks so the evaluation crosses chunk boundaries. */
function localRunner(onProgress: (fraction: number) => void = () => {}): ExportRunner & { requests: string[] } {
  const requests: string[] = [];
  return {
    requests,
    async evaluate(r) {
      requests.push(r.type);
      const c = structuredClone(r);
      return evaluateMeshes(c.lattice, c.meshes, onProgress, 997);
    },
    async write(r) {
      requests.push(r.type);
      const c = structuredClone(r);
      if (c.type === 'scene') return new Blob([await writeModel(rebuildScene(c.scene), c.format)]);
      const { bytes } = await deformMeshBytes(parseLattice(c.lattice), meshFormatOf(c.name), new Uint8Array(c.bytes), c.format);
      return new Blob([bytes as Uint8Array<ArrayBuffer>]);
    },
    close() {},
  };
}

/** Binds a fitted 4x4x4 lattice, then moves two points the way a drag does (incremental updates). */
function bent(model: SceneModel): Lattice {
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4], padding: 0.05 });
  model.deformer.bind(lattice);
  model.deformer.deform(lattice, true);
  for (const [q, d] of [[21, [0.3, -0.2, 0.25]], [42, [-0.1, 0.15, 0.05]]] as const) {
    const [x, y, z] = lattice.getPoint(q);
    lattice.setPoint(q, [x + d[0], y + d[1], z + d[2]]);
    model.deformer.update(lattice, [q]);
  }
  return lattice;
}

/** Two transformed meshes (one sharing the other's geometry), groups with two materials, colours, userData. */
function busyContent(): THREE.Group {
  const content = new THREE.Group();
  content.name = 'busy';
  content.rotation.set(0.3, -0.2, 0.1);
  const g = new THREE.TorusKnotGeometry(1, 0.3, 64, 12);
  g.clearGroups();
  const half = Math.floor(g.index!.count / 6) * 3;
  g.addGroup(0, half, 0);
  g.addGroup(half, g.index!.count - half, 1);
  const colours = new Float32Array(3 * g.getAttribute('position').count).map((_, i) => (i % 7) / 7);
  g.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  g.userData = { source: 'test', n: 3 };
  const physical = new THREE.MeshPhysicalMaterial({ color: new THREE.Color(0.123456, 0.7, 0.3), roughness: 0.37, clearcoat: 0.5, name: 'shiny' });
  physical.userData = { tag: 'x' };
  const standard = new THREE.MeshStandardMaterial({ color: 0x336699, metalness: 0.8, name: 'plain', side: THREE.DoubleSide });
  const a = new THREE.Mesh(g, [physical, standard]);
  a.name = 'a';
  a.position.set(0.5, 0.25, -0.3);
  const holder = new THREE.Group();
  holder.name = 'holder';
  holder.position.set(0, 2, 0);
  holder.scale.setScalar(0.5);
  const b = new THREE.Mesh(g, standard);
  b.name = 'b';
  b.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), 0.7);
  holder.add(b);
  content.add(a, holder);
  return content;
}

const glbJson = (b: Uint8Array): unknown => {
  const length = new DataView(b.buffer, b.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(b.subarray(20, 20 + length)));
};
const bytesOf = async (blob: Blob) => new Uint8Array(await blob.arrayBuffer());

describe('exportOffThread writes what exportSceneModel writes', () => {
  it.each(EXPORT_FORMATS.map((f) => [f]))('the teapot, bent by drag steps, as %s', async (format) => {
    const model = createSceneModel({ kind: 'builtin', name: 'teapot' }, createBuiltinModel('teapot'), 0, new CpuDeformBackend());
    const lattice = bent(model);
    let runner = localRunner();
    const progress: ExportProgress[] = [];
    const off = await exportOffThread(model, stringifyLattice(lattice), format as ExportFormat,
      { runner: (_, onProgress) => (runner = localRunner(onProgress)), onProgress: (p) => progress.push(p) });
    expect(runner.requests).toEqual(['evaluate', 'scene']);
    expect(progress.at(-1)).toEqual({ stage: 'writing', fraction: null });
    expect(progress.some((p) => p.stage === 'evaluating' && p.fraction === 1)).toBe(true);
    const on = await exportSceneModel(model, stringifyLattice(lattice), format as ExportFormat);
    expect(await bytesOf(off!)).toEqual(await bytesOf(on));
    disposeSceneModel(model);
  });

  it.each(EXPORT_FORMATS.map((f) => [f]))('transformed, shared, multi-material, coloured meshes under x-ray as %s (the own look is written)', async (format) => {
    const model = createSceneModel({ kind: 'builtin', name: 'busy' }, busyContent(), 0, new CpuDeformBackend());
    const lattice = bent(model);
    const text = stringifyLattice(lattice);
    const on = await bytesOf(await exportSceneModel(model, text, format as ExportFormat));
    // the view's x-ray on every material; the own look comes back through ownLook
    const own = new Map<THREE.Material, Record<string, unknown>>();
    for (const m of new Set([...model.materials.values()].flat())) {
      own.set(m, { opacity: m.opacity, transparent: m.transparent, depthWrite: m.depthWrite, wireframe: false });
      m.opacity = 0.3; m.transparent = true; m.depthWrite = false;
    }
    const off = await exportOffThread(model, text, format as ExportFormat, { runner: () => localRunner(), ownLook: (m) => own.get(m)! });
    const offBytes = await bytesOf(off!);
    if (format === 'glb') expect(glbJson(offBytes)).toEqual(glbJson(on));
    expect(offBytes).toEqual(on);
    disposeSceneModel(model);
  });

  it('an imported file in its own format goes through src/io in the worker, the same bytes', async () => {
    const name = 'cylinder.ply';
    const bytes = (await readFile(join('test/fixtures', name))).buffer.slice(0) as ArrayBuffer;
    const model = createSceneModel({ kind: 'file', name, bytes }, await importModel(name, bytes), 0, new CpuDeformBackend());
    const text = stringifyLattice(bent(model));
    const runner = localRunner();
    const off = await exportOffThread(model, text, 'ply', { runner: () => runner });
    expect(runner.requests).toEqual(['imported']);
    expect(await bytesOf(off!)).toEqual(await bytesOf(await exportSceneModel(model, text, 'ply')));
    expect(new Uint8Array((model.ref as { bytes: ArrayBuffer }).bytes).byteLength).toBe(bytes.byteLength); // the document's bytes stay
    disposeSceneModel(model);
  });

  it('cancelled: rejects with ExportCancelled and asks nothing more of the worker', async () => {
    const model = createSceneModel({ kind: 'builtin', name: 'teapot' }, createBuiltinModel('teapot'), 0, new CpuDeformBackend());
    const text = stringifyLattice(bent(model));
    const controller = new AbortController();
    const runner = localRunner();
    const evaluate = runner.evaluate.bind(runner);
    runner.evaluate = async (r) => { const t = await evaluate(r); controller.abort(); return t; };
    await expect(exportOffThread(model, text, 'obj', { runner: () => runner, signal: controller.signal })).rejects.toBeInstanceOf(ExportCancelled);
    expect(runner.requests).toEqual(['evaluate']);
    disposeSceneModel(model);
  });

  it('without Worker (Node) it declines, so the caller exports on its thread', async () => {
    const model = createSceneModel({ kind: 'builtin', name: 'teapot' }, createBuiltinModel('teapot'), 0, new CpuDeformBackend());
    expect(await exportOffThread(model, stringifyLattice(bent(model)), 'stl')).toBeNull();
    disposeSceneModel(model);
  });

  it('the animated GLB: the worker\'s steps (rest meshes described, normals computed there, baked from the animation text) write the same bytes', async () => {
    const model = createSceneModel({ kind: 'builtin', name: 'busy' }, busyContent(), 0, new CpuDeformBackend());
    const lattice = bent(model);
    const rest = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4], padding: 0.05 });
    const animation = createAnimation({ lattice, keys: [{ time: 0, points: rest.points }, { time: 1, points: lattice.points, name: 'bend' }] });
    const on = await exportAnimatedGlb(model, animation);
    const scene = structuredClone(describeScene(restCopy(model, false)));
    const off = await bakeAnimatedGlb(await writeRestGlb(scene), parseAnimation(stringifyAnimation(animation), 'animation'));
    expect(off.report).toEqual(on.report);
    expect(off.bytes).toEqual(on.bytes);
    disposeSceneModel(model);
  });
});
