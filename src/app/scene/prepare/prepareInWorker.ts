import { runWorkerJob } from '../../jobs/workerJob.js';
import { parseLattice, type Lattice } from '../../../core/index.js';
import type { BindHints } from '../../../three/DeformBackend.js';
import type { ObjectDeformer } from '../../../three/ObjectDeformer.js';
import type { PrepareReply, PrepareRequest } from './protocol.js';

/** Below this many vertices fitting and binding on the page is quicker than starting a worker. */
export const PREPARE_IN_WORKER_VERTICES = 50_000;

export interface Prepared { lattice: Lattice; hints: (BindHints | undefined)[] | undefined }

/**
 * The lattice for `deformer`'s model (`lattice` JSON as given, or the fit) and, for a shader backend, the
 * per-mesh local coordinates, computed in a worker from a copy of the rest positions. Aborting `signal`
 * terminates it and rejects with `cancelled()`.
 */
export function prepareInWorker(deformer: ObjectDeformer, lattice: PrepareRequest['lattice'], signal: AbortSignal | undefined,
  cancelled: () => Error): Promise<Prepared> {
  const positions = deformer.restPositionsInRoot(); // a fresh copy: transferred
  const request: PrepareRequest = {
    positions, meshVertices: deformer.restPositionArrays().map((a) => a.length / 3), lattice, encode: deformer.inShader,
  };
  return runWorkerJob<PrepareReply, Prepared>({
    start: () => new Worker(new URL('./prepareWorker.ts', import.meta.url), { type: 'module', name: 'bind-prepare' }),
    request,
    transfer: [positions.buffer],
    signal,
    cancelled,
    what: 'bind',
    onReply: (reply) => reply.type === 'error'
      ? { error: new Error(reply.message) }
      : { value: { lattice: parseLattice(reply.lattice), hints: reply.local?.map((local) => ({ local })) } },
  });
}
