import type * as THREE from 'three';
import { geometryFromArrays, geometryToSubdivisionMesh } from './geometryAdapter.js';
import { toGeometryArrays, transferablesOf, type AttributeLayout, type GeometryArrays } from './geometryArrays.js';
import { loopSubdivide } from './loopSubdivide.js';
import type { SubdivisionReply, SubdivisionRequest } from './protocol.js';
import { runWorkerJob } from '../../jobs/workerJob.js';
import {
  MAX_SUBDIVISION_LEVEL, SubdivisionCancelled, type SubdivisionMesh, type SubdivisionProgress, type SubdivisionSettings,
} from './types.js';

export interface SubdivideJobOptions {
  /** Fraction 0..1 of the whole job (all geometries), and the level being computed. */
  onProgress?: (progress: SubdivisionProgress) => void;
  /** Aborting rejects with SubdivisionCancelled and stops the worker at once (terminate). */
  signal?: AbortSignal;
  settings?: SubdivisionSettings;
  /** Force the synchronous path (Node, tests); the default uses a worker wherever `Worker` exists. */
  synchronous?: boolean;
}

/** Loop-subdivides one geometry in a Web Worker (input untouched); see `subdivideGeometriesInWorker`. */
export async function subdivideInWorker(geometry: THREE.BufferGeometry, level: number, options: SubdivideJobOptions = {}): Promise<THREE.BufferGeometry> {
  const [result] = await subdivideGeometriesInWorker([geometry], level, options);
  return result;
}

/**
 * Loop-subdivides each geometry to `level`, one after another in a Web Worker, with progress over the
 * whole list weighted by triangle count; the results come back in order. The inputs are copied into plain
 * arrays first (and those copies are transferred, not cloned). Without `Worker` (Node) it runs here,
 * synchronously between awaits: the same result, just on this thread.
 */
export async function subdivideGeometriesInWorker(geometries: readonly THREE.BufferGeometry[], level: number,
  options: SubdivideJobOptions = {}): Promise<THREE.BufferGeometry[]> {
  if (!Number.isInteger(level) || level < 0 || level > MAX_SUBDIVISION_LEVEL) {
    throw new RangeError(`subdivision level must be an integer 0..${MAX_SUBDIVISION_LEVEL}, got ${level}`);
  }
  const { signal, onProgress } = options;
  if (signal?.aborted) throw new SubdivisionCancelled();
  if (level === 0) return geometries.map((g) => g.clone());
  const weights = geometries.map((g) => (g.index ? g.index.count : g.getAttribute('position').count));
  const total = weights.reduce((s, w) => s + w, 0) || 1;
  const results: THREE.BufferGeometry[] = [];
  let before = 0;
  for (let i = 0; i < geometries.length; i++) {
    const { mesh, layout } = geometryToSubdivisionMesh(geometries[i]);
    const share = weights[i] / total;
    const progress = (p: SubdivisionProgress): void => onProgress?.({ fraction: before + share * p.fraction, level: p.level });
    const useWorker = !options.synchronous && typeof Worker !== 'undefined';
    const arrays = useWorker
      ? await runInWorker(mesh, layout, level, options.settings ?? {}, progress, signal)
      : toGeometryArrays(loopSubdivide(mesh, level, options.settings, { onProgress: progress, isCancelled: () => signal?.aborted ?? false }), layout);
    results.push(geometryFromArrays(arrays));
    before += share;
    if (signal?.aborted) {
      for (const r of results) r.dispose();
      throw new SubdivisionCancelled();
    }
  }
  return results;
}

function runInWorker(mesh: SubdivisionMesh, layout: AttributeLayout[], level: number, settings: SubdivisionSettings,
  onProgress: (p: SubdivisionProgress) => void, signal: AbortSignal | undefined): Promise<GeometryArrays> {
  const request: SubdivisionRequest = { mesh, layout, level, settings };
  return runWorkerJob<SubdivisionReply, GeometryArrays>({
    start: () => new Worker(new URL('./subdivisionWorker.ts', import.meta.url), { type: 'module', name: 'loop-subdivision' }),
    request,
    transfer: transferablesOf([mesh.positions, mesh.index, mesh.attributes, mesh.hardEdges, mesh.normals]),
    signal,
    cancelled: () => new SubdivisionCancelled(),
    what: 'subdivision',
    onReply: (reply) => {
      if (reply.type === 'progress') { onProgress(reply.progress); return undefined; }
      if (reply.type === 'done') return { value: reply.geometry };
      return { error: new Error(reply.message) };
    },
  });
}

export { SubdivisionCancelled };

/** For the editor: subdivides each distinct rest geometry of a model's sources; rest → result. */
export async function subdivideSourcesInWorker(sources: readonly { rest: THREE.BufferGeometry }[], level: number,
  options: SubdivideJobOptions = {}): Promise<Map<THREE.BufferGeometry, THREE.BufferGeometry>> {
  const rests = [...new Set(sources.map((s) => s.rest))];
  const results = await subdivideGeometriesInWorker(rests, level, options);
  return new Map(rests.map((r, i) => [r, results[i]] as const));
}
