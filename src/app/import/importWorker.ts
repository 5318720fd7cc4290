// The Web Worker that imports a model file off the main thread: three's loader, the mesh checks, normals,
// bounds and src/io's readability check, then the scene's arrays transferred back (see protocol.ts). One
// request per worker; Cancel terminates it (importInWorker.ts).
import { ModelImportError } from './modelImportError.js';
import { checkReadableByIo, finishMeshes, parseModelBytes } from './parseModel.js';
import type { ImportReply, ImportRequest } from './protocol.js';
import { describeScene, sceneTransferables } from '../assets/sceneArrays.js';

/** The worker's global scope, typed narrowly (the project's lib is DOM, as in subdivisionWorker.ts). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<ImportRequest>) => void) | null;
  postMessage(message: ImportReply, transfer: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

scope.onmessage = async (event: MessageEvent<ImportRequest>) => {
  const { fileName, extension, bytes, mode } = event.data;
  const post = (reply: ImportReply, transfer: ArrayBuffer[] = []): void => scope.postMessage(reply, transfer);
  try {
    if (mode === 'check') {
      await checkReadableByIo(fileName, extension, bytes);
      post({ type: 'done', scene: null });
      return;
    }
    post({ type: 'progress', fraction: 0.05 });
    const root = await parseModelBytes(fileName, extension, bytes);
    post({ type: 'progress', fraction: 0.5 });
    await finishMeshes(fileName, root);
    post({ type: 'progress', fraction: 0.65 });
    await checkReadableByIo(fileName, extension, bytes);
    post({ type: 'progress', fraction: 0.9 });
    // the parse is this worker's own: its arrays cross as they are; bounds go along so the page need not
    // compute them; interleaved glTF attributes cross as plain float32 arrays for the editor
    const scene = describeScene(root, { owned: 'all', bounds: true, interleavedAsFloat32: true });
    post({ type: 'done', scene }, sceneTransferables(scene));
  } catch (error) {
    post(error instanceof ModelImportError
      ? { type: 'error', message: error.message, problem: error.problem }
      : { type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
