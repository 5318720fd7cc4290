/**
 * Which implementation of the kernels runs: the WebAssembly SIMD one where the platform has it,
 * else its plain-JS twin (same layout and contract, see tensorLayout.ts / dragLayout.ts).
 */
import { DragKernels } from './DragKernels.js';
import type { DragKernel } from './dragLayout.js';
import { ReferenceDragKernels } from './dragReference.js';
import { ReferenceTensorKernels } from './contractReference.js';
import { TensorKernels } from './TensorKernels.js';
import type { TensorContractor } from './tensorLayout.js';
import { VolumeKernels } from './VolumeKernels.js';
import { MvcKernels } from './MvcKernels.js';
import type { MvcKernel } from './mvcLayout.js';
import { MvcTwin } from './mvcTwin.js';
import { GreenKernels } from './GreenKernels.js';
import type { GreenKernel } from './greenLayout.js';
import { GreenTwin } from './greenTwin.js';
import type { VolumeScatter } from './volumeLayout.js';
import { ReferenceVolumeScatter } from './volumeScatterReference.js';

/** The tensor kernels: wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createTensorContractor(): TensorContractor {
  return TensorKernels.create() ?? new ReferenceTensorKernels();
}

/** The drag kernels: wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createDragKernel(): DragKernel {
  return DragKernels.create() ?? new ReferenceDragKernels();
}

/** The volume-gradient scatter: wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createVolumeScatter(): VolumeScatter {
  return VolumeKernels.create() ?? new ReferenceVolumeScatter();
}

/** The fast mean value kernel: wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createMvcKernel(): MvcKernel {
  return MvcKernels.create() ?? new MvcTwin();
}

/** The fast Green kernel (full pass): wasm where WebAssembly SIMD is available, else the plain-JS twin. */
export function createGreenKernel(): GreenKernel {
  return GreenKernels.create() ?? new GreenTwin();
}
