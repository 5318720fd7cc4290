// What every format module hands the deformer: the coordinates of a parsed file, in file order,
// as float64 arrays the caller overwrites before writing the document back.

/** (normal, vertex) pairs: pair r says normal `normal[r]` is used at vertex `vertex[r]`. Pairs are distinct. */
export interface NormalRefs {
  /** Index into the document's normals, per pair. */
  readonly normal: Int32Array;
  /** Index into the document's vertices, per pair. */
  readonly vertex: Int32Array;
}

export interface MeshDocument {
  /** xyz per vertex, float64, in file order. Overwrite (same length) to move vertices. */
  readonly positions: Float64Array;
  /**
   * xyz per normal vector that should follow the deformation, or null when the format stores no
   * normals that way (STL facet normals are recomputed from the triangle instead).
   */
  readonly normals: Float64Array | null;
  /**
   * Where each normal is used. Null with normals present means one normal per vertex (normal i
   * at vertex i). OBJ indexes normals separately, so a normal can be used at several vertices or
   * at none; normals used at no vertex are left as they are.
   */
  readonly normalRefs: NormalRefs | null;
  /**
   * A per-vertex scalar the file holds under `name` (a PLY vertex property, a glTF vertex
   * attribute such as `_WEIGHT`), one per vertex, as numbers (normalized integers mapped to [0, 1]);
   * throws an FfdError naming what is missing. Absent where the format has no such slot (OBJ, STL, XYZ).
   */
  vertexScalar?(name: string): Float64Array;
  /**
   * True where the format stores a point once per use (STL: every triangle's corners), so that
   * deformMesh evaluates each distinct position once (weldPositions.ts).
   */
  readonly repeatsPositions?: boolean;
}

/** A document of a self-contained format that serialises itself to bytes. */
export interface EncodableMeshDocument extends MeshDocument {
  /** The file with the current positions and normals; everything else as it was read. */
  encode(): Uint8Array;
}
