import type { SubdivisionMesh, SubdivisionProgress, SubdivisionResult, SubdivisionSettings } from './types.js';

/** Messages between the page and the subdivision worker (typed arrays are transferred, not copied). */
export interface SubdivisionRequest { mesh: SubdivisionMesh; level: number; settings: SubdivisionSettings }

export type SubdivisionReply =
  | { type: 'progress'; progress: SubdivisionProgress }
  | { type: 'done'; result: SubdivisionResult }
  | { type: 'error'; message: string };

/** The buffers of a mesh or result, for postMessage's transfer list. */
export function transferablesOf(arrays: (ArrayBufferView | null | undefined)[]): ArrayBuffer[] {
  const out = new Set<ArrayBuffer>();
  for (const a of arrays) if (a && a.buffer instanceof ArrayBuffer) out.add(a.buffer);
  return [...out];
}
