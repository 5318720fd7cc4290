import * as THREE from 'three';
import { fitLattice, parseLattice, type Lattice } from '../../core/index.js';
import { collectMeshes } from '../../three/boundMesh.js';
import type { DeformBackend } from '../../three/DeformBackend.js';
import { ObjectDeformer } from '../../three/ObjectDeformer.js';
import { createBuiltinModel, BUILTIN_MODELS, type BuiltinModelName } from '../assets/builtinModels.js';
import { subdivideGeometry } from '../assets/subdivide.js';
import { DEFAULT_COUNTS, FIRST_OBJECT_ID, modelLabel, type FitSettings, type ModelRef, type SceneObjectEntry } from '../document/document.js';
import { ImportCancelled, importModel } from '../import/importModel.js';
import { nextFrame } from '../jobs/nextFrame.js';
import { yieldToBrowser } from '../jobs/pause.js';
import { settleOffThread } from '../jobs/settleOffThread.js';
import { disposeSceneModel, type SceneModel } from '../model/sceneModel.js';
import { PREPARE_IN_WORKER_VERTICES, prepareInWorker } from './prepare/prepareInWorker.js';
import { bindWithWeights } from '../weights/bindWeighted.js';
import { ModelWeights } from '../weights/modelWeights.js';
import { importedWeights } from '../weights/weightAttribute.js';

// Loading a model: its content (built-in or a file), the SceneModel around it, subdivision, the lattice
// fit and the bind (prepareSceneModel). The type itself and its dispose are model/sceneModel.ts.

function isBuiltinName(name: string): name is BuiltinModelName {
  return (BUILTIN_MODELS as readonly string[]).includes(name);
}

/** Loads the three.js group for a model reference (throws ModelImportError for bad files). */
export async function loadModelContent(ref: ModelRef, onProgress?: (f: number) => void, signal?: AbortSignal): Promise<THREE.Object3D> {
  if (ref.kind === 'builtin') {
    if (!isBuiltinName(ref.name)) throw new Error(`unknown built-in model "${ref.name}"`);
    return createBuiltinModel(ref.name, ref.detail ? { detail: ref.detail } : {});
  }
  return importModel(ref.name, ref.bytes, onProgress, { signal });
}

/** Wraps loaded content into a one-object SceneModel with the given subdivision level (the deformer is not bound yet). */
export function createSceneModel(ref: ModelRef, content: THREE.Object3D, subdivision: number, backend: DeformBackend): SceneModel {
  return createSceneOf([{ entry: { id: FIRST_OBJECT_ID, ref, visible: true }, content }], subdivision, backend);
}

/** One object going into a scene: its document entry and its loaded content. */
export interface ScenePart { entry: SceneObjectEntry; content: THREE.Object3D }

/**
 * Wraps loaded contents into a SceneModel, one object each in order (each in a holder at its entry's offset,
 * shown as its entry says), one deformer over all their meshes (not bound yet).
 */
export function createSceneOf(parts: readonly ScenePart[], subdivision: number, backend: DeformBackend): SceneModel {
  if (parts.length === 0) throw new Error('a scene needs at least one object');
  const root = new THREE.Group();
  root.name = 'model root';
  const labels = new Map<string, number>();
  const objects = parts.map(({ entry, content }) => {
    const holder = new THREE.Group();
    const label = modelLabel(entry.ref);
    const n = (labels.get(label) ?? 0) + 1;
    labels.set(label, n);
    holder.name = n > 1 ? `${label} ${n}` : label;
    holder.position.fromArray(entry.offset ?? [0, 0, 0]);
    holder.visible = entry.visible;
    holder.add(content);
    root.add(holder);
    return { id: entry.id, ref: entry.ref, name: holder.name, holder, content, offset: [...(entry.offset ?? [0, 0, 0])] as [number, number, number], meshCount: collectMeshes(content).length };
  });
  const meshes = collectMeshes(root);
  const seen = new Map<THREE.BufferGeometry, THREE.BufferGeometry>();
  const sources = meshes.map((mesh) => {
    // meshes that share a geometry keep sharing one rest source; the deformer clones their live copies
    let rest = seen.get(mesh.geometry);
    if (!rest) {
      rest = mesh.geometry.clone();
      if (!rest.getAttribute('normal')) rest.computeVertexNormals();
      seen.set(mesh.geometry, rest);
    }
    return { mesh, rest };
  });
  const materials = new Map(meshes.map((m) => [m, m.material] as const));
  const model: SceneModel = {
    ref: parts[0]!.entry.ref, root, content: parts[0]!.content, objects, sources, materials, subdivision: 0, deformer: null as unknown as ObjectDeformer,
  };
  // the files' weights (glTF _WEIGHT, PLY weight) are the scene's from the start (1 for an object without)
  const imported = importedWeights(root);
  if (imported) model.weights = new ModelWeights(imported);
  model.deformer = applySubdivision(model, subdivision, backend);
  return model;
}

/**
 * Puts (subdivided) rest geometry on every mesh and returns a fresh, unbound deformer for it.
 * `ready` holds results already computed (in a worker) per rest geometry; each is used once.
 * For the synchronous paths (the caller binds in the same task); see prepareSubdivision otherwise.
 */
export function applySubdivision(model: SceneModel, level: number, backend: DeformBackend,
  ready?: Map<THREE.BufferGeometry, THREE.BufferGeometry>): ObjectDeformer {
  swapInSubdivision(model, prepareSubdivision(model, level, backend, ready));
  return model.deformer;
}

/** A model's (subdivided) geometry and an unbound deformer over it, made beside the scene's. */
export interface PreparedSubdivision {
  readonly level: number;
  /** One per model source, in order. */
  readonly geometries: readonly THREE.BufferGeometry[];
  readonly deformer: ObjectDeformer;
}

/**
 * Makes the geometry for `level` and a deformer over it without changing what the scene shows: the
 * meshes hold the new geometry only while the deformer reads them, in this call, and get their own back.
 * Until swapInSubdivision the model keeps its geometry and its bound deformer (readers see one model).
 */
export function prepareSubdivision(model: SceneModel, level: number, backend: DeformBackend,
  ready?: Map<THREE.BufferGeometry, THREE.BufferGeometry>): PreparedSubdivision {
  const shown = model.sources.map(({ mesh }) => mesh.geometry);
  for (const { mesh, rest } of model.sources) {
    const done = ready?.get(rest);
    ready?.delete(rest);
    mesh.geometry = done ?? (level > 0 ? subdivideGeometry(rest, level) : backend.inShader ? sharingArrays(rest) : rest.clone());
  }
  // the deformer may give a mesh its own copy of a shared geometry: what the meshes hold after it is the result
  let deformer: ObjectDeformer | undefined;
  try {
    deformer = new ObjectDeformer(model.root, backend);
    return { level, geometries: model.sources.map(({ mesh }) => mesh.geometry), deformer };
  } catch (error) {
    for (const { mesh } of model.sources) if (!shown.includes(mesh.geometry)) mesh.geometry.dispose();
    throw error;
  } finally {
    model.sources.forEach(({ mesh }, i) => { mesh.geometry = shown[i]!; });
  }
}

/** Swaps a prepared subdivision in (synchronously): its geometry on the meshes, its deformer (unbound) the model's. */
export function swapInSubdivision(model: SceneModel, prepared: PreparedSubdivision): void {
  const old = new Set<THREE.BufferGeometry>();
  model.sources.forEach(({ mesh, rest }, i) => {
    if (mesh.geometry !== rest) old.add(mesh.geometry);
    mesh.geometry = prepared.geometries[i]!;
  });
  for (const g of old) if (!prepared.geometries.includes(g)) g.dispose();
  model.subdivision = prepared.level;
  model.deformer?.dispose();
  model.deformer = prepared.deformer;
}

/** Frees a prepared subdivision that is not going in (a failed bind). */
export function disposePrepared(model: SceneModel, prepared: PreparedSubdivision): void {
  prepared.deformer.dispose();
  const keep = new Set<THREE.BufferGeometry>(model.sources.flatMap(({ mesh, rest }) => [mesh.geometry, rest]));
  for (const g of new Set(prepared.geometries)) if (!keep.has(g)) g.dispose();
}

/**
 * A geometry over the same vertex arrays as `rest` (new attribute objects, so GL buffers and added
 * attributes stay its own): a shader backend never writes the attributes, so the live mesh need not copy
 * the rest source (56 bytes a vertex less for a position/normal/uv/index mesh). Falls back to a clone for
 * interleaved or morphed geometry.
 */
function sharingArrays(rest: THREE.BufferGeometry): THREE.BufferGeometry {
  const attributes = Object.entries(rest.attributes);
  if (Object.keys(rest.morphAttributes).length > 0 || attributes.some(([, a]) => !(a instanceof THREE.BufferAttribute))) return rest.clone();
  const g = new THREE.BufferGeometry();
  g.name = rest.name;
  const share = (a: THREE.BufferAttribute) => {
    const copy = new THREE.BufferAttribute(a.array, a.itemSize, a.normalized);
    copy.name = a.name;
    return copy;
  };
  for (const [name, a] of attributes) g.setAttribute(name, share(a as THREE.BufferAttribute));
  if (rest.index) g.setIndex(share(rest.index));
  for (const group of rest.groups) g.addGroup(group.start, group.count, group.materialIndex);
  g.setDrawRange(rest.drawRange.start, rest.drawRange.count);
  g.userData = JSON.parse(JSON.stringify(rest.userData)); // as BufferGeometry.copy does
  return g;
}

/** How far a load is: `fraction` 0..1 of the whole job where known (file imports). */
export type LoadProgress = (text: string, fraction?: number) => void;

/**
 * Loads a model, subdivides it and binds it to its lattice (`latticeText`, or a fresh fit with `fit`)
 * without touching the scene, so a failure leaves the current model as it was. `status` shows progress;
 * the browser gets a turn between the steps (a file's parsing runs in a worker, see importModel).
 * Aborting `signal` rejects with ImportCancelled at the next step, everything made so far disposed.
 */
export async function prepareSceneModel(
  ref: ModelRef, subdivision: number, latticeText: string | null, fit: FitSettings, backend: DeformBackend,
  status: LoadProgress, signal?: AbortSignal,
): Promise<{ model: SceneModel; lattice: Lattice }> {
  return prepareScene([{ id: FIRST_OBJECT_ID, ref, visible: true }], subdivision, latticeText, fit, backend, status, signal);
}

/** Contents a scene being prepared takes over from the live one instead of loading them again. */
export interface ReusedContents {
  /** The object ids whose contents are reused. */
  has(id: string): boolean;
  /** Hands the contents over (called once, after the others loaded and before anything can be cancelled). */
  take(): Map<string, THREE.Object3D>;
}

/**
 * prepareSceneModel for a scene of several objects, in `entries` order; `reuse` gives the contents of
 * objects the live scene already holds (the live scene loses them: see sceneObjects.ts).
 */
export async function prepareScene(
  entries: readonly SceneObjectEntry[], subdivision: number, latticeText: string | null, fit: FitSettings, backend: DeformBackend,
  status: LoadProgress, signal?: AbortSignal, reuse?: ReusedContents,
): Promise<{ model: SceneModel; lattice: Lattice }> {
  const step = async (): Promise<void> => {
    await yieldToBrowser();
    if (signal?.aborted) throw new ImportCancelled();
  };
  const loaded = new Map<string, THREE.Object3D>();
  const fresh = entries.filter((e) => !reuse?.has(e.id));
  try {
    for (const [n, { id, ref }] of fresh.entries()) {
      // the file's parse is most of an import; binding the rest
      const share = 0.8 / fresh.length;
      loaded.set(id, await loadModelContent(ref, (f) => status(`Loading ${ref.name}… ${Math.round(f * 100)}%`, share * (n + f)), signal));
      if (signal?.aborted) throw new ImportCancelled();
    }
  } catch (error) {
    for (const c of loaded.values()) disposeContent(c);
    throw error;
  }
  if (subdivision > 0) {
    status('Subdividing…');
    await nextFrame();
  }
  const taken = reuse?.take() ?? new Map<string, THREE.Object3D>();
  // the live scene gave its objects up: too late to cancel
  if (taken.size > 0) signal = undefined;
  const model = createSceneOf(entries.map((entry) => ({ entry, content: loaded.get(entry.id) ?? taken.get(entry.id)! })), subdivision, backend);
  const ref = entries[0]!.ref;
  try {
    if (model.deformer.vertexCount === 0) throw new Error(`${ref.name}: the model has no vertices`);
    const vertices = model.deformer.vertexCount.toLocaleString('en-US');
    status(`Fitting the lattice to ${vertices} vertices…`, 0.85);
    await step();
    const fitOptions = { counts: [...DEFAULT_COUNTS] as [number, number, number], padding: fit.padding, oriented: fit.oriented };
    let lattice: Lattice;
    if (model.deformer.vertexCount >= PREPARE_IN_WORKER_VERTICES && typeof Worker !== 'undefined') {
      // fit and the GPU backend's local coordinates in a worker; the page's bind only wraps them
      const prepared = await prepareInWorker(model.deformer, latticeText ?? fitOptions, signal, () => new ImportCancelled());
      lattice = prepared.lattice;
      status(`Binding ${vertices} vertices…`, 0.9);
      await step();
      bindWithWeights(model.deformer, model.weights, lattice, prepared.hints);
    } else {
      lattice = latticeText !== null ? parseLattice(latticeText) : fitLattice(model.deformer.restPositionsInRoot(), fitOptions);
      status(`Binding ${vertices} vertices…`, 0.9);
      await step();
      bindWithWeights(model.deformer, model.weights, lattice);
    }
    await step();
    // the GPU backend's CPU shape (grid, volume, exports read it) on workers rather than at the first read here
    await settleOffThread(model.deformer);
    if (signal?.aborted) throw new ImportCancelled();
    return { model, lattice };
  } catch (error) {
    disposeSceneModel(model);
    throw error;
  }
}

function disposeContent(content: THREE.Object3D): void {
  content.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (!mesh.isMesh) return;
    mesh.geometry.dispose();
    for (const m of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) m.dispose();
  });
}
