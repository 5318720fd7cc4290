// A whole mesh file held in memory (a dropped file in the editor, a test): parse, deform, encode,
// with no file system. glTF goes through gltf-transform's platform-neutral reader, so a .gltf must
// carry its buffers as data: URIs (the CLI reads referenced files through NodeIO instead).
import { WebIO, type Document, type ILogger, type PlatformIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import type { BindWeights } from '../core/evaluate/pointScale.js';
import type { Lattice } from '../core/lattice.js';
import { deformMesh } from './deformMesh.js';
import { MeshFormatError } from './formatError.js';
import { gltfMeshDocument } from './gltf.js';
import type { MeshDocument } from './meshDocument.js';
import { isGltfFormat, meshFormatFamily, parseMeshBytes, type MeshFormat } from './meshFormat.js';

export interface MeshBytes {
  readonly document: MeshDocument;
  /** What the reader had to say (shared glTF meshes, dropped extensions...). */
  readonly warnings: readonly string[];
  /** The file with the document's current positions and normals, in `format` (the input's family). */
  encode(format: MeshFormat): Promise<Uint8Array>;
}

/** A gltf-transform reader/writer that keeps every extension it knows and collects its warnings. */
export function gltfIO<T extends PlatformIO>(io: T, warnings: string[]): T {
  const logger: ILogger = {
    debug: () => undefined, info: () => undefined,
    warn: (text) => void warnings.push(text), error: (text) => void warnings.push(text),
  };
  return io.registerExtensions(ALL_EXTENSIONS).setLogger(logger);
}

/** GLB bytes of a document: a GLB holds one binary buffer, so several (a .gltf's) are merged. */
export function encodeGlb(io: PlatformIO, document: Document): Promise<Uint8Array> {
  const [first, ...others] = document.getRoot().listBuffers();
  if (first) {
    for (const accessor of document.getRoot().listAccessors()) accessor.setBuffer(first);
    for (const buffer of others) buffer.dispose();
  }
  return io.writeBinary(document);
}

/** Parses a mesh file of `format` from its bytes. */
export async function readMeshBytes(format: MeshFormat, bytes: Uint8Array): Promise<MeshBytes> {
  if (!isGltfFormat(format)) {
    const document = parseMeshBytes(format, bytes);
    return { document, warnings: [], encode: async (out) => { sameFamily(format, out); return document.encode(); } };
  }
  const warnings: string[] = [];
  const io = gltfIO(new WebIO(), warnings);
  const gltf = format === 'glb'
    ? await io.readBinary(bytes)
    : await io.readJSON({ json: JSON.parse(new TextDecoder().decode(bytes)), resources: {} });
  const mesh = gltfMeshDocument(gltf);
  warnings.push(...mesh.warnings);
  return {
    document: mesh,
    warnings,
    encode: async (out) => {
      sameFamily(format, out);
      mesh.apply();
      // a .gltf output is several files (its .bin beside it): the CLI writes those
      if (out !== 'glb') throw new MeshFormatError('in memory a glTF is written as .glb (one file); ffd deform writes .gltf with its .bin');
      return encodeGlb(io, gltf);
    },
  };
}

/**
 * `ffd deform` on bytes: the file deformed with the lattice, in `outFormat` (the input's family),
 * through per-vertex `weights` where given (the weights are not written: withWeights in weightsOutput.ts does that).
 */
export async function deformMeshBytes(lattice: Lattice, format: MeshFormat, bytes: Uint8Array, outFormat: MeshFormat = format,
  weights?: BindWeights): Promise<{ bytes: Uint8Array; warnings: readonly string[] }> {
  sameFamily(format, outFormat);
  const mesh = await readMeshBytes(format, bytes);
  deformMesh(lattice, mesh.document, weights);
  return { bytes: await mesh.encode(outFormat), warnings: mesh.warnings };
}

function sameFamily(from: MeshFormat, to: MeshFormat): void {
  if (meshFormatFamily(from) !== meshFormatFamily(to)) {
    throw new MeshFormatError(`cannot write a .${from} file as .${to}: everything but the coordinates is kept, so the format is too`);
  }
}
