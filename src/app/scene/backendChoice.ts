import type * as THREE from 'three';
import { CpuDeformBackend, type DeformBackend } from '../../three/DeformBackend.js';
import { GpuDeformBackend, gpuDeformSupport } from '../../three/backends/gpu/GpuDeformBackend.js';
import { StackBackend } from './latticeStack.js';

/** The deformation backends the editor offers. */
export type BackendName = 'cpu' | 'gpu';
export const BACKEND_NAMES: readonly BackendName[] = Object.freeze(['gpu', 'cpu']);

/** What the page asks for: a backend by name, or the best one this renderer can run. */
export type BackendRequest = BackendName | 'auto';

/** `?backend=cpu|gpu` in a page URL's query string; anything else (or nothing) is 'auto'. */
export function backendRequestFrom(search: string): BackendRequest {
  const value = new URLSearchParams(search).get('backend');
  return value === 'cpu' || value === 'gpu' ? value : 'auto';
}

export interface BackendChoice {
  backend: DeformBackend;
  name: BackendName;
  /** Why the GPU backend was not taken when it was asked for or would have been the default. */
  fallback?: string;
}

/**
 * The GPU backend where `renderer` can run it (WebGL2, texture units in the vertex stage: see
 * gpuDeformSupport), else the CPU backend; 'cpu' always gets the CPU backend. The CPU backend reads the
 * objects' lattice stacks (StackBackend; without stacks it is the core's binding as before).
 */
export function chooseBackend(request: BackendRequest, renderer: THREE.WebGLRenderer): BackendChoice {
  if (request === 'cpu') return { backend: new StackBackend(new CpuDeformBackend()), name: 'cpu' };
  const support = gpuDeformSupport(renderer);
  if (support.ok) return { backend: new GpuDeformBackend(), name: 'gpu' };
  return { backend: new StackBackend(new CpuDeformBackend()), name: 'cpu', fallback: `GPU deformation unavailable (${support.reason}); using the CPU` };
}
