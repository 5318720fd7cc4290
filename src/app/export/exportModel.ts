import type * as THREE from 'three';
import type { LatticeAnimation } from '../../core/index.js';
import type { SceneModel } from '../model/sceneModel.js';
import type { AnimatedExport } from './animatedOffThread.js';
import type { AnimatedLattice } from '../scene/latticeSet.js';
import { ExportCancelled, exportOffThread, type ExportProgress } from './exportOffThread.js';
import { exportSceneModel } from './exportSceneModel.js';

import type { ExportFormat } from './formats.js';

export { EXPORT_FORMATS, type ExportFormat } from './formats.js';
export { ExportCancelled, type AnimatedExport, type ExportProgress };

/** What an export needs from the editor besides the model. */
export interface ExportOptions {
  /** Aborting rejects with ExportCancelled (the worker is stopped, nothing else changes). */
  signal?: AbortSignal;
  onProgress?(progress: ExportProgress): void;
  /** A material's own look (the values the view style overrides), for the worker path that only reads it. */
  ownLook?(material: THREE.Material): Record<string, unknown>;
  /** Runs `work` with the model's own materials (no x-ray, no volume colours): the page path writes them. */
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
}

/**
 * The front of export: the deformed model as `format`. The long work runs in a worker where it can
 * (exportOffThread); with no worker, or a textured glTF (images stay on the page), the same steps run
 * here (exportSceneModel). The same bytes either way.
 */
export async function exportModel(model: SceneModel, latticeText: string, format: ExportFormat, options: ExportOptions): Promise<Blob> {
  const { signal, onProgress, ownLook } = options;
  const blob = await exportOffThread(model, latticeText, format, { signal, onProgress, ownLook })
    ?? await options.withOwnLooks(() => exportSceneModel(model, latticeText, format));
  if (signal?.aborted) throw new ExportCancelled();
  return blob;
}

/**
 * The front of the animated export: a GLB with one morph target per key and the timeline as a weights
 * animation. In the export worker where there is one (the page stays responsive); else here, the same
 * bytes. Both paths are chunks of their own, loaded on the first animated export.
 */
export async function exportAnimated(model: SceneModel, animation: LatticeAnimation,
  options: Pick<ExportOptions, 'signal' | 'withOwnLooks'>): Promise<AnimatedExport> {
  const { signal, withOwnLooks } = options;
  const { exportAnimatedOffThread } = await import('./animatedOffThread.js');
  const out = await exportAnimatedOffThread(model, animation, (work) => withOwnLooks(work), signal)
    ?? await withOwnLooks(async () => {
      const { exportAnimatedGlb } = await import('./animatedExport.js');
      const glb = await exportAnimatedGlb(model, animation);
      return { ...glb, blob: new Blob([glb.bytes as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }) };
    });
  if (signal?.aborted) throw new ExportCancelled();
  return out;
}

/**
 * The animated export of a scene with lattice stacks: one morph target per frame, each mesh through its
 * stack (stackedAnimated.ts), on the page (the stack is evaluated by the page's CPU bindings; the worker
 * bakes one lattice). Its own chunk, as the one-lattice bake.
 */
export async function exportStackedAnimated(model: SceneModel, lattices: readonly AnimatedLattice[], stackOf: (objectId: string) => readonly string[],
  options: Pick<ExportOptions, 'signal' | 'withOwnLooks'>): Promise<AnimatedExport & { frames: number }> {
  const { signal, withOwnLooks } = options;
  const out = await withOwnLooks(async () => {
    const { exportStackedAnimatedGlb } = await import('./stackedAnimated.js');
    const glb = await exportStackedAnimatedGlb(model, lattices, stackOf);
    return { ...glb, blob: new Blob([glb.bytes as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }) };
  });
  if (signal?.aborted) throw new ExportCancelled();
  return out;
}
