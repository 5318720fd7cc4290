// A hand-written .gltf (one textured triangle) whose buffer and image URIs the tests choose.
import { mkdir, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';

export const PNG = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 1, 2, 3, 4]);
export const OTHER_PNG = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 9, 9, 9, 9]);

export function triangleBin(): Uint8Array {
  return new Uint8Array(Float32Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0.5).buffer);
}

export function gltfJson(bufferUri: string, imageUri?: string): Record<string, unknown> {
  return {
    asset: { version: '2.0' },
    buffers: [{ uri: bufferUri, byteLength: 36 }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 36 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0.5] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, ...(imageUri ? { material: 0 } : {}) }] }],
    ...(imageUri ? {
      materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }],
      textures: [{ source: 0 }],
      images: [{ uri: imageUri, mimeType: 'image/png' }],
    } : {}),
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  };
}

/** Writes `<dir>/<name>` and, unless told otherwise, the buffer and image files it names (relative to dir). */
export async function writeGltf(
  dir: string, name: string, json: Record<string, unknown>, files: Record<string, Uint8Array> = {},
): Promise<string> {
  await mkdir(dir, { recursive: true });
  const path = join(dir, name);
  await writeFile(path, JSON.stringify(json));
  for (const [file, bytes] of Object.entries(files)) {
    await mkdir(dirname(join(dir, file)), { recursive: true });
    await writeFile(join(dir, file), bytes);
  }
  return path;
}

/** A rest lattice around the triangle (deforming with it changes nothing but still writes). */
export const LATTICE = JSON.stringify({
  format: 'latticework/lattice', version: 1, origin: [-1, -1, -1], axes: [[3, 0, 0], [0, 3, 0], [0, 0, 3]],
  counts: [2, 2, 2], basis: 'bernstein', outside: 'keep',
  points: [[-1, -1, -1], [-1, -1, 2], [-1, 2, -1], [-1, 2, 2], [2, -1, -1], [2, -1, 2], [2, 2, -1], [2.5, 2, 2]],
});
