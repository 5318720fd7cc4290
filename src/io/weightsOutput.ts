// Writing per-vertex weights into a mesh file, each format its own way (issue 18): glTF/GLB as a
// vertex attribute (gltfWeights.ts), PLY as a vertex property (plyWeights.ts), and for formats with
// no slot for them (OBJ, STL, XYZ) a sidecar text, one number a line (weightsText.ts).
import { MeshFormatError } from './formatError.js';
import type { GltfMeshDocument } from './gltf.js';
import { GLTF_WEIGHT_ATTRIBUTE, setGltfWeights } from './gltfWeights.js';
import { readMeshBytes } from './meshBytes.js';
import { isGltfFormat, parseMeshBytes, type MeshFormat } from './meshFormat.js';
import { PLY_WEIGHT_PROPERTY, writePlyWeights } from './plyWeights.js';
import { checkWeights } from './weightValues.js';
import { stringifyWeightsText } from './weightsText.js';

export interface WeightsOutput {
  /**
   * The mesh file with the weights in it: GLB for glTF input (.gltf too: in memory a glTF is one
   * file), the PLY with its property; for OBJ, STL and XYZ the input bytes themselves.
   */
  readonly bytes: Uint8Array;
  /** The sidecar (one number per vertex, per `v` line for OBJ) where the format has no slot; else null. */
  readonly sidecar: string | null;
}

/** The attribute / property name weights get by default in `format` (`_WEIGHT`, `weight`); null: a sidecar. */
export function defaultWeightsName(format: MeshFormat): string | null {
  return isGltfFormat(format) ? GLTF_WEIGHT_ATTRIBUTE : format === 'ply' ? PLY_WEIGHT_PROPERTY : null;
}

/**
 * `bytes` (a whole file of `format`) with `weights` (one per vertex in the file's vertex order,
 * each in [0, 1]) written in: `name` is the glTF attribute (default `_WEIGHT`) or PLY property
 * (default `weight`); other formats give the sidecar. Everything else in the file is kept.
 */
export async function withWeights(format: MeshFormat, bytes: Uint8Array, weights: ArrayLike<number>, name?: string): Promise<WeightsOutput> {
  if (isGltfFormat(format)) {
    const mesh = await readMeshBytes(format, bytes);
    setGltfWeights(mesh.document as GltfMeshDocument, weights, name ?? GLTF_WEIGHT_ATTRIBUTE);
    return { bytes: await mesh.encode('glb'), sidecar: null };
  }
  if (format === 'ply') return { bytes: writePlyWeights(bytes, weights, name ?? PLY_WEIGHT_PROPERTY), sidecar: null };
  if (name !== undefined) throw new MeshFormatError(`a .${format} file has no per-vertex attributes; its weights go in a sidecar (no name)`);
  checkWeights(weights, parseMeshBytes(format, bytes).positions.length / 3);
  return { bytes, sidecar: stringifyWeightsText(weights) };
}
