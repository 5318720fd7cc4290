// latticework/node: the Node-only layer (worker threads). The core stays platform-free.
export { ParallelEvaluator, evaluateParallel, defaultThreads } from './ParallelEvaluator.js';
export { ParallelBinding } from './ParallelBinding.js';
export { ParallelCageEvaluator, MIN_CAGE_CHUNK } from './ParallelCageEvaluator.js';
export { WorkerPoolError } from './workerPool.js';
export type { ParallelOptions } from './ParallelEvaluator.js';
export { sharedFloat32, sharedFloat64, isShared, canShareMemory } from '../parallel/sharedArrays.js';
