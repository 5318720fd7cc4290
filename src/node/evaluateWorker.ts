// The pool's worker (piscina): one chunk per task, into the shared target. No state kept between
// tasks, so any worker can take any chunk.
import { evaluateChunk, type ChunkTask } from '../parallel/chunkTask.js';

export default function evaluate(task: ChunkTask): void {
  evaluateChunk(task);
}
