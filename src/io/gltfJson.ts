// The glTF JSON before gltf-transform sees it: the GLB container, resource URIs and every size
// the file declares, checked against the bytes present, so that a hostile file cannot make the
// reader touch files outside its folder, allocate without bound, or fail with an internal error.
import { MeshFormatError } from './formatError.js';

/** glTF JSON, as far as these checks look at it. */
export interface GltfJson {
  extensionsUsed?: unknown;
  extensionsRequired?: unknown;
  buffers?: unknown;
  bufferViews?: unknown;
  accessors?: unknown;
  images?: unknown;
  [key: string]: unknown;
}

/** What gltf-transform calls the GLB's binary chunk in a resource map. */
export const GLB_BIN_RESOURCE = '@glb.bin';

const GLB_MAGIC = 0x46546c67, JSON_CHUNK = 0x4e4f534a, BIN_CHUNK = 0x004e4942;

export function isGlb(bytes: Uint8Array): boolean {
  if (bytes.length < 12) return false;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  return view.getUint32(0, true) === GLB_MAGIC;
}

/** The JSON and binary chunk of a .glb, or the JSON of a .gltf. */
export function parseGltfContainer(bytes: Uint8Array): { json: GltfJson; bin: Uint8Array | null } {
  if (!isGlb(bytes)) return { json: parseJsonText(bytes, 'glTF'), bin: null };
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== 2) throw new MeshFormatError(`GLB version ${version}: only glTF 2.0 is supported`);
  if (bytes.length < 20) throw new MeshFormatError(`GLB is ${bytes.length} bytes, too short for its JSON chunk header`);
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== JSON_CHUNK) throw new MeshFormatError('GLB: the first chunk is not JSON');
  if (20 + jsonLength > bytes.length) {
    throw new MeshFormatError(`GLB: the JSON chunk says ${jsonLength} bytes but the file holds ${bytes.length - 20} after its header`);
  }
  const json = parseJsonText(bytes.subarray(20, 20 + jsonLength), 'GLB JSON chunk');
  let bin: Uint8Array | null = null;
  const binStart = 20 + jsonLength;
  if (binStart + 8 <= bytes.length && view.getUint32(binStart + 4, true) === BIN_CHUNK) {
    const binLength = view.getUint32(binStart, true);
    if (binStart + 8 + binLength > bytes.length) {
      throw new MeshFormatError(`GLB: the binary chunk says ${binLength} bytes but the file holds ${bytes.length - binStart - 8}`);
    }
    bin = bytes.subarray(binStart + 8, binStart + 8 + binLength);
  }
  return { json, bin };
}

function parseJsonText(bytes: Uint8Array, what: string): GltfJson {
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder().decode(bytes));
  } catch (error) {
    throw new MeshFormatError(`${what} is not valid JSON (${(error as Error).message})`);
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) throw new MeshFormatError(`${what} is not a JSON object`);
  return value as GltfJson;
}

/** Extensions that change how the mesh bytes are encoded; without their decoders we cannot read them. */
const UNDECODABLE: Readonly<Record<string, string>> = {
  KHR_draco_mesh_compression: 'Draco-compressed meshes',
  EXT_meshopt_compression: 'meshopt-compressed buffers',
};

/** Refuses a file that uses an extension whose data ffd cannot decode, naming the extension. */
export function checkDecodableExtensions(json: GltfJson): void {
  const names = new Set<string>();
  for (const list of [json.extensionsRequired, json.extensionsUsed]) {
    if (Array.isArray(list)) for (const name of list) if (typeof name === 'string') names.add(name);
  }
  for (const name of names) {
    if (Object.prototype.hasOwnProperty.call(UNDECODABLE, name)) {
      throw new MeshFormatError(`uses the glTF extension ${name} (${UNDECODABLE[name]}), which ffd cannot decode; export the file without it`);
    }
  }
}

/** A resource (buffer or image) that lives in another file. */
export interface ExternalResource {
  /** `buffers[0]` or `images[2]`. */
  readonly field: string;
  readonly uri: string;
  /** The decoded path, relative to the .gltf's folder, with '/' separators and no '.' or '..'. */
  readonly path: string;
}

function list(value: unknown): unknown[] {
  return Array.isArray(value) ? value : [];
}

/** Every buffer and image URI that names a file (not a data: URI, not the GLB chunk), validated. */
export function externalResources(json: GltfJson): ExternalResource[] {
  const out: ExternalResource[] = [];
  for (const kind of ['buffers', 'images'] as const) {
    list(json[kind]).forEach((entry, index) => {
      const uri = (entry as { uri?: unknown } | null)?.uri;
      if (uri === undefined) return;
      const field = `${kind}[${index}]`;
      if (typeof uri !== 'string') throw new MeshFormatError(`${field}.uri: expected a string`);
      if (/^data:/i.test(uri)) return;
      out.push({ field, uri, path: relativeResourcePath(uri, field) });
    });
  }
  return out;
}

/**
 * The file a relative URI names, relative to the glTF's folder; throws for anything that could
 * leave the folder or is not a plain relative path: `..` segments, absolute paths, drive letters,
 * backslashes, schemes (`file:`, `http:`), NUL bytes, in plain or percent-encoded form.
 */
export function relativeResourcePath(uri: string, field: string): string {
  const refuse = (why: string): never => {
    throw new MeshFormatError(`${field}.uri "${uri}" ${why}; only files in the glTF's own folder (or below it) are read or written`);
  };
  let decoded: string;
  try {
    decoded = decodeURIComponent(uri);
  } catch {
    return refuse('is not a valid URI (bad percent-encoding)');
  }
  if (decoded.length === 0) refuse('is empty');
  if (decoded.includes('\0')) refuse('contains a NUL byte');
  if (decoded.includes('\\')) refuse('contains a backslash');
  if (/^[a-z][a-z0-9+.-]*:/i.test(decoded) || decoded.includes(':')) refuse('is not a relative path (it has a scheme or drive letter)');
  if (decoded.startsWith('/')) refuse('is an absolute path');
  if (/[?#]/.test(uri)) refuse('has a query or fragment');
  const segments = decoded.split('/');
  if (segments.some((s) => s === '..')) refuse('goes up out of the folder (..)');
  const kept = segments.filter((s) => s !== '' && s !== '.');
  if (kept.length === 0) refuse('names no file');
  return kept.join('/');
}

/** A relative path (from relativeResourcePath) written as a URI. */
export function resourceUri(path: string): string {
  return path.split('/').map((segment) => encodeURIComponent(segment)).join('/');
}

const COMPONENT_SIZE: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
/** An accessor with no bufferView is all zeros, allocated by the reader: bound what that may cost. */
const MAX_ZERO_ACCESSOR_BYTES = 1 << 30;

function count(value: unknown, field: string, fallback?: number): number {
  if (value === undefined && fallback !== undefined) return fallback;
  if (typeof value !== 'number' || !Number.isSafeInteger(value) || value < 0) {
    throw new MeshFormatError(`${field}: expected a non-negative integer, got ${JSON.stringify(value)}`);
  }
  return value;
}

/**
 * Checks that every bufferView fits in its buffer's bytes and every accessor (and sparse part) in
 * its bufferView, before anything is allocated. `bufferBytes[i]` is the byte length of buffer i
 * as present (file, data: URI or GLB chunk); -1 for a buffer with no data (an error once a
 * bufferView uses it).
 */
export function checkDeclaredSizes(json: GltfJson, bufferBytes: readonly number[]): void {
  const buffers = list(json.buffers), views = list(json.bufferViews);
  buffers.forEach((b, i) => {
    const declared = count((b as { byteLength?: unknown })?.byteLength, `buffers[${i}].byteLength`);
    if (bufferBytes[i] >= 0 && declared > bufferBytes[i]) {
      throw new MeshFormatError(`buffers[${i}].byteLength is ${declared} but its data holds ${bufferBytes[i]} bytes`);
    }
  });
  const viewLength = views.map((v, i) => {
    const view = (v ?? {}) as Record<string, unknown>;
    const field = `bufferViews[${i}]`;
    const buffer = count(view.buffer, `${field}.buffer`);
    if (buffer >= buffers.length) throw new MeshFormatError(`${field}.buffer: there is no buffer ${buffer}`);
    const offset = count(view.byteOffset, `${field}.byteOffset`, 0), length = count(view.byteLength, `${field}.byteLength`);
    if (!(bufferBytes[buffer] >= 0)) throw new MeshFormatError(`${field}: buffer ${buffer} has no data (no uri, and no GLB binary chunk)`);
    const available = bufferBytes[buffer];
    if (offset + length > available) {
      throw new MeshFormatError(`${field} (bytes ${offset}..${offset + length}) does not fit in buffer ${buffer} (${available} bytes)`);
    }
    return { length, stride: view.byteStride === undefined ? 0 : count(view.byteStride, `${field}.byteStride`) };
  });
  list(json.accessors).forEach((a, i) => {
    const accessor = (a ?? {}) as Record<string, unknown>;
    const field = `accessors[${i}]`;
    const size = COMPONENT_SIZE[accessor.componentType as number];
    const components = TYPE_COMPONENTS[accessor.type as string];
    if (!size) throw new MeshFormatError(`${field}.componentType: unknown ${JSON.stringify(accessor.componentType)}`);
    if (!components) throw new MeshFormatError(`${field}.type: unknown ${JSON.stringify(accessor.type)}`);
    const n = count(accessor.count, `${field}.count`);
    const element = size * components;
    if (accessor.bufferView === undefined) {
      if (n * element > MAX_ZERO_ACCESSOR_BYTES) throw new MeshFormatError(`${field}: count ${n} with no bufferView would be ${n * element} bytes of zeros`);
    } else {
      const v = count(accessor.bufferView, `${field}.bufferView`);
      if (v >= viewLength.length) throw new MeshFormatError(`${field}.bufferView: there is no bufferView ${v}`);
      const offset = count(accessor.byteOffset, `${field}.byteOffset`, 0);
      const stride = viewLength[v].stride || element;
      const needed = n === 0 ? 0 : offset + (n - 1) * stride + element;
      if (needed > viewLength[v].length) {
        throw new MeshFormatError(`${field}: ${n} elements need ${needed} bytes but bufferView ${v} holds ${viewLength[v].length}`);
      }
    }
    const sparse = accessor.sparse as Record<string, unknown> | undefined;
    if (sparse) checkSparse(sparse, `${field}.sparse`, n, element, viewLength);
  });
}

function checkSparse(sparse: Record<string, unknown>, field: string, accessorCount: number, element: number, views: readonly { length: number }[]): void {
  const n = count(sparse.count, `${field}.count`);
  if (n > accessorCount) throw new MeshFormatError(`${field}.count ${n} is more than the accessor's ${accessorCount}`);
  const parts: [string, number][] = [['indices', COMPONENT_SIZE[(sparse.indices as Record<string, unknown>)?.componentType as number] ?? 4], ['values', element]];
  for (const [part, size] of parts) {
    const p = (sparse[part] ?? {}) as Record<string, unknown>;
    const v = count(p.bufferView, `${field}.${part}.bufferView`);
    if (v >= views.length) throw new MeshFormatError(`${field}.${part}.bufferView: there is no bufferView ${v}`);
    const needed = count(p.byteOffset, `${field}.${part}.byteOffset`, 0) + n * size;
    if (needed > views[v].length) throw new MeshFormatError(`${field}.${part}: ${n} entries need ${needed} bytes but bufferView ${v} holds ${views[v].length}`);
  }
}
