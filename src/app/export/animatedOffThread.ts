import type { LatticeAnimation } from '../../core/index.js';
import { stringifyAnimation } from '../../core/index.js';
import type { MorphTargetReport } from '../../io/morphTargets.js';
import type { SceneModel } from '../model/sceneModel.js';
import { ExportWorkerClient } from './exportWorkerClient.js';
import { describeScene, sceneTransferables } from '../assets/sceneArrays.js';
import { copyInSlices } from './sliceCopy.js';

export interface AnimatedExport { blob: Blob; report: MorphTargetReport; warnings: string[] }

/**
 * files/animatedExport.ts's exportAnimatedGlb with the long part in the export worker: the rest meshes
 * (or an imported glTF's own bytes) cross as plain arrays; the worker computes normals, writes the GLB,
 * bakes one morph target per key and encodes. The same bytes. `describe` runs the page's short part
 * (the rest copy under the model's own looks). Null without Worker; ExportCancelled when `signal` aborts.
 */
export async function exportAnimatedOffThread(model: SceneModel, animation: LatticeAnimation,
  describe: <T>(work: () => Promise<T>) => Promise<T>, signal?: AbortSignal): Promise<AnimatedExport | null> {
  if (typeof Worker === 'undefined') return null;
  const { ownGltfBytes, restCopy } = await import('./animatedExport.js');
  const client = new ExportWorkerClient(signal);
  try {
    const own = ownGltfBytes(model);
    const text = stringifyAnimation(animation);
    if (own) {
      const bytes = (await copyInSlices(own)).buffer as ArrayBuffer; // the document keeps its own
      return await client.bake({ type: 'animated', source: { bytes }, animation: text }, [bytes]);
    }
    const scene = await describe(async () => describeScene(restCopy(model, false)));
    return await client.bake({ type: 'animated', source: { scene }, animation: text }, sceneTransferables(scene));
  } finally {
    client.close();
  }
}
