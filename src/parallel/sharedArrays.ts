// Typed arrays over SharedArrayBuffer: what workers write into without a copy. Platform-free; where
// SharedArrayBuffer is missing (pages without COOP/COEP) `canShareMemory()` is false.
import type { DeformTarget } from '../core/index.js';

export type FloatArray = Float32Array | Float64Array;

/** True where SharedArrayBuffer exists and can be used (Node; cross-origin-isolated pages). */
export function canShareMemory(): boolean {
  const g = globalThis as { SharedArrayBuffer?: unknown; crossOriginIsolated?: boolean };
  return typeof g.SharedArrayBuffer === 'function' && g.crossOriginIsolated !== false;
}

export function isShared(array: ArrayBufferView): boolean {
  return typeof SharedArrayBuffer === 'function' && array.buffer instanceof SharedArrayBuffer;
}

export function sharedFloat64(length: number): Float64Array {
  return new Float64Array(new SharedArrayBuffer(8 * length));
}

export function sharedFloat32(length: number): Float32Array {
  return new Float32Array(new SharedArrayBuffer(4 * length));
}

/** `array` itself when it is shared, else a shared copy (same element type). */
export function sharedCopy<T extends FloatArray>(array: T): T {
  if (isShared(array)) return array;
  const copy = array instanceof Float32Array ? sharedFloat32(array.length) : sharedFloat64(array.length);
  copy.set(array);
  return copy as T;
}

/** A shared array like `array` (same type and length; contents not copied), or `array` if it is shared. */
function sharedLike<T extends FloatArray>(array: T): T {
  if (isShared(array)) return array;
  return (array instanceof Float32Array ? sharedFloat32(array.length) : sharedFloat64(array.length)) as T;
}

/** The target itself when all its arrays are shared, else shared stand-ins to copy back with `copyBack`. */
export function sharedTargetFor(target: DeformTarget): DeformTarget {
  return {
    positions: sharedLike(target.positions),
    normals: target.normals ? sharedLike(target.normals) : undefined,
    detJ: target.detJ ? sharedLike(target.detJ) : undefined,
  };
}

/** Copies stand-ins made by `sharedTargetFor` into the caller's arrays (nothing where they are the same). */
export function copyBack(from: DeformTarget, to: DeformTarget): void {
  if (from.positions !== to.positions) to.positions.set(from.positions);
  if (from.normals && to.normals && from.normals !== to.normals) to.normals.set(from.normals);
  if (from.detJ && to.detJ && from.detJ !== to.detJ) to.detJ.set(from.detJ);
}
