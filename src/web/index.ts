// latticework/web: browser-only helpers (Web Workers). The core stays platform-free.
export { WebParallelEvaluator } from './WebParallelEvaluator.js';
export type { WebParallelOptions } from './WebParallelEvaluator.js';
export { canShareMemory, sharedFloat32, sharedFloat64, isShared } from '../parallel/sharedArrays.js';
