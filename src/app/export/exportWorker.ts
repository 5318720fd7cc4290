// The export worker: the long parts of an export, off the page's main thread. One job per worker (the
// page terminates it to cancel): a full evaluation of the model's meshes (progress per chunk), then the
// three.js exporter over the rebuilt mesh-only tree; or, for an imported file in its own format, the
// src/io path (deformMeshBytes). Arrays are transferred back; files come back as Blobs.
import { parseAnimation, parseLattice } from '../../core/index.js';
import { evaluateMeshes } from './evaluateMeshes.js';
import { meshFormatOf } from '../../io/meshFormat.js';
import type { ExportReply, ExportRequest } from './protocol.js';
import { rebuildScene } from '../assets/sceneArrays.js';
import { writeModel } from './writeModel.js';
import { writeRestGlb } from './restGlb.js';
import { MIME_TYPES } from './formats.js';

/** The worker's global scope, typed narrowly (the project's lib is DOM, not webworker). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<ExportRequest>) => void) | null;
  postMessage(message: ExportReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;
const post = (reply: ExportReply, transfer: Transferable[] = []): void => scope.postMessage(reply, transfer);

scope.onmessage = (event: MessageEvent<ExportRequest>) => {
  void handle(event.data).catch((error: unknown) => post({ type: 'error', message: error instanceof Error ? error.message : String(error) }));
};

async function handle(request: ExportRequest): Promise<void> {
  switch (request.type) {
    case 'evaluate': {
      const targets = evaluateMeshes(request.lattice, request.meshes, (fraction) => post({ type: 'progress', fraction }));
      const buffers = targets.flatMap((t) => [t.positions.buffer, t.normals?.buffer]).filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
      post({ type: 'evaluated', targets }, buffers);
      return;
    }
    case 'scene': {
      const bytes = await writeModel(rebuildScene(request.scene), request.format);
      post({ type: 'written', blob: new Blob([bytes], { type: MIME_TYPES[request.format] }) });
      return;
    }
    case 'imported': {
      const { deformMeshBytes } = await import('../../io/meshBytes.js');
      const { bytes } = await deformMeshBytes(parseLattice(request.lattice), meshFormatOf(request.name), new Uint8Array(request.bytes), request.format);
      post({ type: 'written', blob: new Blob([bytes as Uint8Array<ArrayBuffer>], { type: MIME_TYPES[request.format] }) });
      return;
    }
    case 'animated': {
      const bytes = 'scene' in request.source ? await writeRestGlb(request.source.scene) : new Uint8Array(request.source.bytes);
      const { bakeAnimatedGlb } = await import('./animatedExport.js');
      const out = await bakeAnimatedGlb(bytes, parseAnimation(request.animation, 'animation'));
      post({ type: 'baked', blob: new Blob([out.bytes as Uint8Array<ArrayBuffer>], { type: MIME_TYPES.glb }), report: out.report, warnings: out.warnings });
      return;
    }
  }
}
