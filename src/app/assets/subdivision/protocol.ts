import type { AttributeLayout, GeometryArrays } from './geometryArrays.js';
import type { SubdivisionMesh, SubdivisionProgress, SubdivisionSettings } from './types.js';

/** Messages between the page and the subdivision worker (typed arrays are transferred, not copied). */
export interface SubdivisionRequest { mesh: SubdivisionMesh; layout: AttributeLayout[]; level: number; settings: SubdivisionSettings }

export type SubdivisionReply =
  | { type: 'progress'; progress: SubdivisionProgress }
  | { type: 'done'; geometry: GeometryArrays }
  | { type: 'error'; message: string };
