/**
 * Messages to the bind-preparation worker: the model's rest positions in root space (all meshes end to
 * end, `meshVertices` each), the lattice (as JSON) or the fit that makes it, and whether the GPU backend's
 * local coordinates are wanted. Back: the lattice JSON the page binds to, and per mesh the encoded local
 * coordinates (transferred).
 */
export interface PrepareRequest {
  positions: Float32Array;
  meshVertices: number[];
  lattice: string | { counts: [number, number, number]; padding: number; oriented: boolean };
  encode: boolean;
}

export type PrepareReply =
  | { type: 'done'; lattice: string; local: Float32Array[] | null }
  | { type: 'error'; message: string };
