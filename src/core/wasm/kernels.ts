/**
 * Which implementation of the kernels runs: the WebAssembly SIMD one where the platform has it,
 * else its plain-JS twin (same layout and contract, see tensorLayout.ts / dragLayout.ts). The cage
 * kernels are in cageKernels.ts, so that a lattice run does not load them.
 */
import { DragKernels } from './DragKernels.js';
import type { DragKernel } from './dragLayout.js';
import { ReferenceDragKernels } from './dragReference.js';
import { ReferenceTensorKernels } from './contractReference.js';
import { TensorKernels } from './TensorKernels.js';
import type { TensorContractor } from './tensorLayout.js';
import { VolumeKernels } from './VolumeKernels.js';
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
