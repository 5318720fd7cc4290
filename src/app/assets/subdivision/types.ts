/** Plain typed-array meshes in and out of Loop subdivision (no three.js: the adapter converts). */

/** A material range over the triangle list, as BufferGeometry.groups (start/count in index entries). */
export interface FaceGroup { start: number; count: number; materialIndex: number }

export interface SubdivisionMesh {
  /** xyz per vertex. */
  positions: Float32Array;
  /** Three vertex indices per triangle; null means a triangle soup (0,1,2, 3,4,5, ...). */
  index: Uint32Array | null;
  /**
   * Per-vertex data carried across the surface (UVs, colours), `attributeSize` floats per vertex, all
   * attributes side by side. Subdivided per face corner (face-varying), so seams stay seams.
   */
  attributes: Float32Array | null;
  attributeSize: number;
  groups: FaceGroup[];
  /** Pairs of input vertex indices whose edge is marked hard (a crease), whatever its dihedral angle. */
  hardEdges?: Uint32Array | null;
  /** xyz per vertex: the input's normals, read only with `SubdivisionSettings.hardNormalAngle`. */
  normals?: Float32Array | null;
}

export interface SubdivisionResult {
  positions: Float32Array;
  normals: Float32Array;
  attributes: Float32Array | null;
  attributeSize: number;
  index: Uint32Array;
  groups: FaceGroup[];
  /** Welded (topological) vertex count of the result, before splitting at seams and creases. */
  surfaceVertexCount: number;
}

export interface SubdivisionSettings {
  /** Edges whose faces meet at more than this angle (degrees) are creases. Default 60; 180 = none. */
  creaseAngle?: number;
  /**
   * Off by default. When set, an edge where the input's normals split (the two faces' corners on one
   * position carry normals more than this many degrees apart, as flat-shaded or "sharp" exports have) is
   * hard too.
   */
  hardNormalAngle?: number;
  /** Positions closer than this fraction of the model's largest extent are welded. Default 1e-6. */
  weldTolerance?: number;
}

export interface SubdivisionProgress {
  /** 0..1 over the whole job. */
  fraction: number;
  /** 1..level: the level being computed (0 while welding, level + 1 while building the output). */
  level: number;
}

export interface SubdivisionHooks {
  onProgress?: (p: SubdivisionProgress) => void;
  /** Checked between chunks of work; returning true stops the job with a SubdivisionCancelled error. */
  isCancelled?: () => boolean;
}

export class SubdivisionCancelled extends Error {
  constructor() {
    super('subdivision cancelled');
    this.name = 'SubdivisionCancelled';
  }
}

export const DEFAULT_CREASE_ANGLE = 60;
export const DEFAULT_WELD_TOLERANCE = 1e-6;
export const MAX_SUBDIVISION_LEVEL = 3;
/** Largest result (triangles) subdivision will build: ~8.4M, about 1.5 GB of working arrays at the last level. */
export const MAX_OUTPUT_TRIANGLES = 2 ** 23;
