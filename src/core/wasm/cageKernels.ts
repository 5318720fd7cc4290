/**
 * Which implementation of the cage kernels runs: the WebAssembly SIMD one where the platform has it,
 * else its plain-JS twin (same layout and contract, see mvcLayout.ts / greenLayout.ts).
 */
import { GreenKernels } from './GreenKernels.js';
import type { GreenKernel } from './greenLayout.js';
import { GreenTwin } from './greenTwin.js';
import { MvcKernels } from './MvcKernels.js';
import type { MvcKernel } from './mvcLayout.js';
import { MvcTwin } from './mvcTwin.js';

/** The fast mean value kernel: wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createMvcKernel(): MvcKernel {
  return MvcKernels.create() ?? new MvcTwin();
}

/** The fast Green kernel (full pass): wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createGreenKernel(): GreenKernel {
  return GreenKernels.create() ?? new GreenTwin();
}
