import type * as THREE from 'three';
import { latticeOptionsOf } from '../../parallel/chunkTask.js';
import type { SceneModel } from '../model/sceneModel.js';
import { ownFormatExport } from './exportSceneModel.js';
import { ExportCancelled, ExportWorkerClient } from './exportWorkerClient.js';
import type { ExportFormat } from './formats.js';
import { describeScene, hasTexture, sceneTransferables, type TypedArray } from '../assets/sceneArrays.js';
import { copyInSlices } from './sliceCopy.js';
import { meshOnlyCopy } from './writeModel.js';

export { ExportCancelled };

/** Where an export is: the full evaluation (with its fraction) or the writing (no fraction). */
export interface ExportProgress { stage: 'evaluating' | 'writing'; fraction: number | null }

/** The worker side of an export as the page sees it (ExportWorkerClient; tests run it in-process). */
export type ExportRunner = Pick<ExportWorkerClient, 'evaluate' | 'write' | 'close'>;

export interface OffThreadExport {
  signal?: AbortSignal;
  /** Makes the runner (default: an ExportWorkerClient, where Worker exists). */
  runner?(signal: AbortSignal | undefined, onProgress: (fraction: number) => void): ExportRunner;
  onProgress?(progress: ExportProgress): void;
  /** The model's own look of a material (opacity, transparency, wireframe) under the editor's view style. */
  ownLook?(material: THREE.Material): Record<string, unknown>;
}

/**
 * exportSceneModel's steps with the long ones in a worker, so the page never freezes: the imported
 * file's own bytes deformed through src/io there; otherwise the full evaluation of the meshes there, then
 * (on the page, briefly) the mesh-only tree copied into plain arrays, then three.js's exporter there.
 * The same bytes as exportSceneModel. Resolves to null where it cannot run off the page (no Worker, a
 * model never deformed, a glTF with textures: images do not cross to a worker) and the caller exports
 * here; rejects with ExportCancelled when `signal` aborts (the worker is stopped, nothing else changes).
 */
export async function exportOffThread(model: SceneModel, latticeText: string, format: ExportFormat, job: OffThreadExport = {}): Promise<Blob | null> {
  if (!job.runner && typeof Worker === 'undefined') return null;
  // the worker evaluates the lattice alone: with weights or lattice stacks the page's bindings (which have them) export
  if (model.weights?.bindOptions() || model.stacked) return null;
  const inputs = model.deformer.exportInputs();
  const own = ownFormatExport(model, format);
  if (!own && !inputs.lattice) return null;
  if (!own && format === 'glb' && [...model.materials.values()].flat().some(hasTexture)) return null;
  let stage: ExportProgress['stage'] = 'writing';
  const onFraction = (fraction: number): void => job.onProgress?.({ stage, fraction });
  const client = job.runner ? job.runner(job.signal, onFraction) : new ExportWorkerClient(job.signal, onFraction);
  try {
    if (own && model.ref.kind === 'file') {
      job.onProgress?.({ stage, fraction: null });
      // the document keeps its own: a copy is transferred, made a slice per task
      const bytes = (await copyInSlices(new Uint8Array(model.ref.bytes))).buffer as ArrayBuffer;
      return await client.write({ type: 'imported', name: model.ref.name, bytes, lattice: latticeText, format }, [bytes]);
    }
    stage = 'evaluating';
    job.onProgress?.({ stage, fraction: 0 });
    // the rest arrays stay the deformer's: copies go, a slice per task (a 500k-vertex mesh is 12 MB)
    const meshes = [];
    for (const m of inputs.meshes) meshes.push({ positions: await copyInSlices(m.positions), normals: m.normals ? await copyInSlices(m.normals) : null });
    const evaluating = client.evaluate({ type: 'evaluate', lattice: latticeOptionsOf(inputs.lattice!), meshes });
    evaluating.catch(() => {}); // observed below; a cancel meanwhile is not an unhandled rejection
    // meanwhile, the arrays the evaluation does not change (indices, uvs), also a slice per task
    const copies = await staticCopies(model.root);
    const targets = await evaluating;
    if (job.signal?.aborted) throw new ExportCancelled();
    // the exporters read the model's own materials, whatever the view shows (volume colours, x-ray)
    const materialOf = (mesh: THREE.Mesh) => model.materials.get(mesh) ?? mesh.material;
    // synchronous inside: the evaluated shape is swapped in and out within this task, no frame sees it
    const scene = await model.deformer.withExportGeometry(async () => {
      const copy = meshOnlyCopy(model.root, materialOf);
      if (!copy) throw new Error(`nothing to export: '${model.root.name || 'model'}' contains no mesh`);
      // the evaluated arrays are this export's own: they cross to the worker without a copy
      const owned = new Set(targets.flatMap((t) => [t.positions.buffer, t.normals?.buffer]).filter((b) => b !== undefined));
      return describeScene(copy, { ownLook: job.ownLook, owned, copies });
    }, targets);
    stage = 'writing';
    job.onProgress?.({ stage, fraction: null });
    return await client.write({ type: 'scene', scene, format }, sceneTransferables(scene));
  } finally {
    client.close();
  }
}

/** Copies of each mesh's index and uv arrays (unchanged by the deformation), made a slice per task. */
async function staticCopies(root: THREE.Object3D): Promise<Map<ArrayLike<number>, TypedArray>> {
  const copies = new Map<ArrayLike<number>, TypedArray>();
  const arrays: TypedArray[] = [];
  root.traverse((o) => {
    const g = (o as THREE.Mesh).isMesh ? (o as THREE.Mesh).geometry : null;
    if (!g) return;
    if (g.index) arrays.push(g.index.array as TypedArray);
    for (const [name, a] of Object.entries(g.attributes)) {
      if (/^uv\d*$/.test(name) && !(a as THREE.InterleavedBufferAttribute).isInterleavedBufferAttribute) arrays.push(a.array as TypedArray);
    }
  });
  for (const a of arrays) if (!copies.has(a)) copies.set(a, await copyInSlices(a));
  return copies;
}
