// The import pipeline's steps over one file's bytes: parse with three's loaders, keep the meshes, check
// them, give them normals and bounds, and make sure src/io can read the file too (exports go through it).
// Everything here runs in the import worker (OBJ, STL, PLY) as well as on the page (glTF, Node); loops over
// vertices `pause()` every so often, which on the page yields to the browser and in the worker costs nothing.
import * as THREE from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { FfdError } from '../../core/index.js';
import { meshFormatOf, SURFACE_EXTENSIONS, SURFACE_FORMATS, type MeshFormat } from '../../io/meshFormat.js';
import { parsePlyHeader } from '../../io/plyHeader.js';
import { describe, ModelImportError } from './modelImportError.js';
import { WEIGHT_ATTRIBUTE } from '../weights/weightAttribute.js';

/** What the editor imports: src/io's surface formats, the list `ffd` uses too (without the dots). */
export const IMPORT_EXTENSIONS: readonly string[] = SURFACE_EXTENSIONS.map((e) => e.slice(1));
export type ImportExtension = Exclude<MeshFormat, 'xyz'>;

/** Awaited between slices of vertex loops (see the file comment). */
export type Pause = () => Promise<void>;
const NO_PAUSE: Pause = () => Promise.resolve();
/** Vertices per slice between pauses: ~1–3 ms of work each. */
const SLICE = 1 << 15;

export function extensionOf(fileName: string): ImportExtension | undefined {
  let format: MeshFormat;
  try {
    format = meshFormatOf(fileName);
  } catch {
    return undefined;
  }
  return SURFACE_FORMATS.includes(format) ? (format as ImportExtension) : undefined;
}

export function isGltf(extension: ImportExtension): extension is 'gltf' | 'glb' {
  return extension === 'gltf' || extension === 'glb';
}

/**
 * Whether GLTFLoader can parse this glTF/GLB in a worker with nothing lost in sceneArrays: no images or
 * textures (they decode with the page's image machinery), no skins, morph targets, cameras or lights (the
 * hand-off carries meshes, groups and plain nodes), no compression extensions (decoders live on the page).
 * Reads only the JSON (a GLB's first chunk).
 */
export function gltfParsesInWorker(extension: 'gltf' | 'glb', bytes: ArrayBuffer): boolean {
  let json: {
    images?: unknown[]; textures?: unknown[]; skins?: unknown[]; cameras?: unknown[]; extensionsUsed?: string[];
    meshes?: { primitives?: { targets?: unknown[] }[] }[];
  };
  try {
    if (extension === 'glb') {
      const view = new DataView(bytes);
      const length = view.getUint32(12, true);
      if (view.getUint32(16, true) !== 0x4e4f534a) return false; // the first chunk must be JSON
      json = JSON.parse(new TextDecoder().decode(new Uint8Array(bytes, 20, length)));
    } else json = JSON.parse(new TextDecoder().decode(bytes));
  } catch {
    return false; // the page's loader says what is wrong
  }
  const none = (x: unknown[] | undefined) => !x || x.length === 0;
  return none(json.images) && none(json.textures) && none(json.skins) && none(json.cameras)
    && none(json.extensionsUsed?.filter((e) => e !== 'KHR_materials_emissive_strength' && e !== 'KHR_mesh_quantization'))
    && (json.meshes ?? []).every((m) => (m.primitives ?? []).every((p) => none(p.targets)));
}

/** Parses the bytes into a Group (loader errors become "could not parse the X data (...)"). */
export async function parseModelBytes(fileName: string, extension: ImportExtension, bytes: ArrayBuffer): Promise<THREE.Group> {
  try {
    return await parseByExtension(fileName, extension, bytes);
  } catch (error) {
    if (error instanceof ModelImportError) throw error;
    throw new ModelImportError(fileName, `could not parse the ${extension.toUpperCase()} data (${describe(error)})`, { cause: error });
  }
}

/** Meshes only, checked (finite positions, something to deform), with normals and bounds; disposes on failure. */
export async function finishMeshes(fileName: string, root: THREE.Group, pause: Pause = NO_PAUSE): Promise<void> {
  try {
    keepOnlyMeshes(root);
    await validateMeshes(fileName, root, pause);
    await ensureNormals(root, pause);
  } catch (error) {
    disposeTree(root);
    throw error;
  }
}

/** Exports of an imported file go through src/io (as `ffd deform` does): it must read the file too. */
export async function checkReadableByIo(fileName: string, format: ImportExtension, bytes: ArrayBuffer): Promise<void> {
  try {
    // loaded on first use: gltf-transform is ~200 kB the editor's first paint does not need
    const { readMeshBytes } = await import('../../io/meshBytes.js');
    await readMeshBytes(format, new Uint8Array(bytes));
  } catch (error) {
    // FfdError/MeshFormatError messages name the place ("line 12: ..."); gltf-transform's are plain
    const problem = error instanceof FfdError ? error.message : `could not read the ${format.toUpperCase()} data (${describe(error)})`;
    throw new ModelImportError(fileName, problem, { cause: error });
  }
}

/** The checks that need no parsing (cheap, so the page does them before starting any work). */
export function rejectEarly(fileName: string, extension: ImportExtension | undefined, bytes: ArrayBuffer): ImportExtension {
  if (!extension) {
    throw new ModelImportError(fileName, `unsupported file type (expected ${IMPORT_EXTENSIONS.map((e) => '.' + e).join(', ')})`);
  }
  if (bytes.byteLength === 0) throw new ModelImportError(fileName, 'the file is empty');
  if (extension === 'gltf') rejectExternalResources(fileName, bytes);
  if (extension === 'glb') rejectTruncatedGlb(fileName, bytes);
  return extension;
}

async function parseByExtension(fileName: string, extension: ImportExtension, bytes: ArrayBuffer): Promise<THREE.Group> {
  switch (extension) {
    case 'obj':
      return new OBJLoader().parse(new TextDecoder().decode(bytes));
    case 'stl':
      return singleMesh(fileName, new STLLoader().parse(bytes), new THREE.MeshStandardMaterial({ color: 0xb0b8c0 }));
    case 'ply': {
      // src/io's header check first (the one `ffd` runs): counts the body cannot hold fail with its message
      // ("element vertex declares 2147483648 records, which need at least ... bytes"), where PLYLoader
      // would read past the end ("Offset is outside the bounds of the DataView") or allocate for them
      const header = parsePlyHeader(new Uint8Array(bytes));
      const loader = new PLYLoader();
      // a `weight` vertex property becomes the weights' attribute (PLYLoader would fill a missing one with NaN)
      const vertex = header.elements.find((e) => e.name === 'vertex');
      if (vertex?.properties.some((q) => q.name === 'weight' && !q.countType)) loader.setCustomPropertyNameMapping({ [WEIGHT_ATTRIBUTE]: ['weight'] });
      const geometry = loader.parse(bytes);
      // PLYLoader only sets an index when the file has faces: without one it is a point cloud.
      if (!geometry.index && (geometry.getAttribute('position')?.count ?? 0) > 0) {
        geometry.dispose();
        throw new ModelImportError(fileName, 'the PLY file has vertices but no faces (a point cloud, not a mesh)');
      }
      const material = new THREE.MeshStandardMaterial({ color: 0xb0b8c0, vertexColors: Boolean(geometry.getAttribute('color')) });
      return singleMesh(fileName, geometry, material);
    }
    case 'gltf':
    case 'glb':
      return parseGltf(bytes);
  }
}

function singleMesh(fileName: string, geometry: THREE.BufferGeometry, material: THREE.Material): THREE.Group {
  const group = new THREE.Group();
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = fileName.replace(/\.[^.]+$/, '');
  group.add(mesh);
  return group;
}

function parseGltf(data: ArrayBuffer | string): Promise<THREE.Group> {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(data, '', (gltf) => {
      const group = new THREE.Group();
      // A file may hold several scenes; the default one (gltf.scene) is what viewers show.
      group.add(gltf.scene);
      resolve(group);
    }, reject);
  });
}

/**
 * A cut-off download or copy: the GLB header states the file's length and each chunk's, so say
 * "truncated" (three's loader would report "Invalid typed array length: 1668").
 */
export function rejectTruncatedGlb(fileName: string, bytes: ArrayBuffer): void {
  const size = bytes.byteLength;
  const view = new DataView(bytes);
  if (size < 12) throw new ModelImportError(fileName, `the GLB file is truncated: ${size} bytes, less than its 12-byte header`);
  if (view.getUint32(0, true) !== 0x46546c67) {
    throw new ModelImportError(fileName, 'not a GLB file (it does not start with "glTF"); a text glTF needs the .gltf extension');
  }
  const version = view.getUint32(4, true);
  // junk after the magic is damage, not truncation: say so in the loader's words
  if (version !== 2) throw new ModelImportError(fileName, `could not parse the GLB data (GLB version ${version}; only version 2 exists)`);
  const declared = view.getUint32(8, true);
  if (declared > size) {
    throw new ModelImportError(fileName, `the GLB file is truncated: its header says ${declared.toLocaleString('en-US')} bytes, the file has ${size.toLocaleString('en-US')}`);
  }
  for (let at = 12; at < Math.min(declared, size); ) {
    if (at + 8 > size) throw new ModelImportError(fileName, `the GLB file is truncated inside a chunk header at byte ${at}`);
    const end = at + 8 + view.getUint32(at, true);
    if (end > size) {
      throw new ModelImportError(fileName, `the GLB file is truncated: a chunk needs ${end.toLocaleString('en-US')} bytes, the file has ${size.toLocaleString('en-US')}`);
    }
    at = end;
  }
}

/** One dropped .gltf cannot bring its .bin/.png neighbours: say so instead of a confusing fetch error. */
function rejectExternalResources(fileName: string, bytes: ArrayBuffer): void {
  let json: { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
  try {
    json = JSON.parse(new TextDecoder().decode(bytes));
  } catch (error) {
    throw new ModelImportError(fileName, `not valid glTF JSON (${describe(error)})`, { cause: error });
  }
  const external = [...(json?.buffers ?? []), ...(json?.images ?? [])]
    .map((r) => r?.uri)
    .filter((uri): uri is string => typeof uri === 'string' && !uri.startsWith('data:'));
  if (external.length > 0) {
    throw new ModelImportError(fileName,
      `references external file${external.length > 1 ? 's' : ''} ${external.map((u) => `'${u}'`).join(', ')}, ` +
      'which cannot be loaded from a single dropped file; export it as .glb or with embedded data');
  }
}

/** Points and lines (OBJ 'p'/'l' records, glTF point primitives) are not deformable surfaces here. */
function keepOnlyMeshes(root: THREE.Object3D): void {
  const strays: THREE.Object3D[] = [];
  root.traverse((o) => {
    if ((o as THREE.Points).isPoints || (o as THREE.Line).isLine) strays.push(o);
  });
  for (const o of strays) {
    (o as THREE.Points).geometry?.dispose();
    o.removeFromParent();
  }
}

export function meshesOf(root: THREE.Object3D): THREE.Mesh[] {
  const meshes: THREE.Mesh[] = [];
  root.traverse((o) => { if ((o as THREE.Mesh).isMesh) meshes.push(o as THREE.Mesh); });
  return meshes;
}

async function validateMeshes(fileName: string, root: THREE.Object3D, pause: Pause): Promise<void> {
  const meshes = meshesOf(root);
  if (meshes.length === 0) throw new ModelImportError(fileName, 'contains no mesh');
  let vertices = 0;
  let bad = 0;
  for (const mesh of meshes) {
    const position = mesh.geometry.getAttribute('position');
    if (!position) continue;
    vertices += position.count;
    bad += await countNonFinite(position, pause);
  }
  if (vertices === 0) throw new ModelImportError(fileName, 'contains no vertices (empty or unreadable mesh data)');
  if (bad > 0) {
    throw new ModelImportError(fileName, `${bad} of ${vertices} vertices have non-finite (NaN/Infinity) positions; the file is corrupt`);
  }
}

/** Vertices with a NaN/Infinity coordinate (straight over the array when it is a plain xyz one). */
async function countNonFinite(position: THREE.BufferAttribute | THREE.InterleavedBufferAttribute, pause: Pause): Promise<number> {
  const n = position.count;
  const plain = position instanceof THREE.BufferAttribute && position.itemSize === 3 && !position.normalized ? position.array : null;
  let bad = 0;
  for (let first = 0; first < n; first += SLICE) {
    const last = Math.min(n, first + SLICE);
    if (plain) {
      for (let i = first; i < last; i++) {
        // x − x is 0 for finite x, NaN for NaN and ±Infinity
        if (plain[3 * i]! - plain[3 * i]! !== 0 || plain[3 * i + 1]! - plain[3 * i + 1]! !== 0 || plain[3 * i + 2]! - plain[3 * i + 2]! !== 0) bad++;
      }
    } else {
      for (let i = first; i < last; i++) {
        if (!Number.isFinite(position.getX(i)) || !Number.isFinite(position.getY(i)) || !Number.isFinite(position.getZ(i))) bad++;
      }
    }
    await pause();
  }
  return bad;
}

async function ensureNormals(root: THREE.Object3D, pause: Pause): Promise<void> {
  for (const mesh of meshesOf(root)) {
    const geometry = mesh.geometry;
    if (!geometry.getAttribute('normal')) {
      geometry.computeVertexNormals();
      await pause();
    }
    geometry.computeBoundingBox();
    await pause();
    geometry.computeBoundingSphere();
    await pause();
  }
}

export function disposeTree(root: THREE.Object3D): void {
  for (const mesh of meshesOf(root)) {
    mesh.geometry.dispose();
    for (const m of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) m.dispose();
  }
  root.clear();
}
