// A mesh-only three.js tree as plain data (typed arrays, numbers, strings) for the export worker, and
// the tree rebuilt from it there. What the exporters read survives exactly: node names, transforms
// (the same position/quaternion/scale numbers compose the same matrices), visibility, every attribute
// (array type, item size, normalized, name), index, groups, morph targets, geometry and material
// userData, and each material's own properties. Sharing survives too (one geometry, attribute or
// material used twice is described once), so GLTFExporter writes the same accessors and materials.
import * as THREE from 'three';

export type TypedArray = Float32Array | Float64Array | Int8Array | Int16Array | Int32Array | Uint8Array | Uint16Array | Uint32Array | Uint8ClampedArray;

export interface AttributeArrays { array: TypedArray; itemSize: number; normalized: boolean; name: string }

export interface GeometryArrays {
  name: string;
  /** attribute name -> index into SceneArrays.attributes */
  attributes: Record<string, number>;
  morphAttributes: Record<string, number[]>;
  morphTargetsRelative: boolean;
  index: number | null;
  groups: { start: number; count: number; materialIndex?: number }[];
  userData: unknown;
}

export interface MaterialArrays {
  /** The three.js class name (Material.type), e.g. MeshStandardMaterial. */
  type: string;
  /** Own numbers, booleans, strings, nulls and number arrays. */
  values: Record<string, unknown>;
  colors: Record<string, [number, number, number]>;
  vectors: Record<string, [number, number]>;
  eulers: Record<string, [number, number, number, THREE.EulerOrder]>;
  /** Names of properties holding a texture (set to null in the copy: the worker cannot carry images). */
  textures: string[];
}

export interface NodeArrays {
  name: string;
  position: [number, number, number];
  quaternion: [number, number, number, number];
  scale: [number, number, number];
  visible: boolean;
  children: NodeArrays[];
  mesh?: { geometry: number; material: number | number[] };
}

export interface SceneArrays {
  root: NodeArrays;
  geometries: GeometryArrays[];
  materials: MaterialArrays[];
  attributes: AttributeArrays[];
}

/** Material fields never copied: identity and bookkeeping (id is read-only; listeners belong to the page). */
const SKIPPED = new Set(['id', 'version', '_listeners', 'defines', 'uniforms', 'clippingPlanes']);

/**
 * Describes the mesh-only tree `root` (meshOnlyCopy). `ownLook` gives values that replace a material's
 * own in the copy (the model's own look under the editor's x-ray or wireframe); only properties the
 * material has are replaced. Every array is a copy, so the description can be transferred, except
 * those whose buffer is in `owned` (the caller's own, to be transferred as they are: no copy) and those
 * in `copies` (source array -> a copy the caller made beforehand, a slice per task: see sliceCopy.ts).
 */
export function describeScene(root: THREE.Object3D, ownLook?: (material: THREE.Material) => Record<string, unknown>,
  owned: ReadonlySet<ArrayBufferLike> = new Set(), copies: ReadonlyMap<ArrayLike<number>, TypedArray> = new Map()): SceneArrays {
  const scene: SceneArrays = { root: undefined as never, geometries: [], materials: [], attributes: [] };
  const geometryIds = new Map<THREE.BufferGeometry, number>();
  const attributeIds = new Map<THREE.BufferAttribute | THREE.InterleavedBufferAttribute, number>();
  const materialIds = new Map<THREE.Material, number>();
  const attributeId = (a: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): number => {
    let id = attributeIds.get(a);
    if (id === undefined) {
      id = scene.attributes.push(attributeArrays(a, owned, copies)) - 1;
      attributeIds.set(a, id);
    }
    return id;
  };
  const geometryId = (g: THREE.BufferGeometry): number => {
    let id = geometryIds.get(g);
    if (id === undefined) {
      const morph: Record<string, number[]> = {};
      for (const [name, list] of Object.entries(g.morphAttributes)) morph[name] = list.map(attributeId);
      id = scene.geometries.push({
        name: g.name,
        attributes: Object.fromEntries(Object.entries(g.attributes).map(([name, a]) => [name, attributeId(a)])),
        morphAttributes: morph,
        morphTargetsRelative: g.morphTargetsRelative,
        index: g.index ? attributeId(g.index) : null,
        groups: g.groups.map((x) => ({ ...x })),
        userData: plainCopy(g.userData),
      }) - 1;
      geometryIds.set(g, id);
    }
    return id;
  };
  const materialId = (m: THREE.Material): number => {
    let id = materialIds.get(m);
    if (id === undefined) {
      const d = materialArrays(m);
      for (const [key, value] of Object.entries(ownLook?.(m) ?? {})) if (key in m) d.values[key] = value;
      id = scene.materials.push(d) - 1;
      materialIds.set(m, id);
    }
    return id;
  };
  const node = (o: THREE.Object3D): NodeArrays => {
    const n: NodeArrays = {
      name: o.name,
      position: o.position.toArray() as NodeArrays['position'],
      quaternion: o.quaternion.toArray() as NodeArrays['quaternion'],
      scale: o.scale.toArray() as NodeArrays['scale'],
      visible: o.visible,
      children: o.children.map(node),
    };
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh) {
      const material = mesh.material;
      n.mesh = { geometry: geometryId(mesh.geometry), material: Array.isArray(material) ? material.map(materialId) : materialId(material) };
    }
    return n;
  };
  scene.root = node(root);
  return scene;
}

/** The buffers of `scene` (each once), for postMessage's transfer list. */
export function sceneTransferables(scene: SceneArrays): ArrayBuffer[] {
  return [...new Set(scene.attributes.map((a) => a.array.buffer as ArrayBuffer))];
}

/** Whether a material holds a texture (GLTFExporter would write its image; the worker cannot carry it). */
export function hasTexture(material: THREE.Material): boolean {
  return Object.values(material).some((v) => (v as THREE.Texture | null)?.isTexture === true);
}

/** The tree `describeScene` described, rebuilt (in the worker), world matrices updated. */
export function rebuildScene(scene: SceneArrays): THREE.Object3D {
  const attributes = scene.attributes.map((a) => {
    const attribute = new THREE.BufferAttribute(a.array, a.itemSize, a.normalized);
    attribute.name = a.name;
    return attribute;
  });
  const geometries = scene.geometries.map((d) => {
    const g = new THREE.BufferGeometry();
    g.name = d.name;
    for (const [name, id] of Object.entries(d.attributes)) g.setAttribute(name, attributes[id]!);
    const morph = g.morphAttributes as Record<string, THREE.BufferAttribute[]>;
    for (const [name, ids] of Object.entries(d.morphAttributes)) morph[name] = ids.map((id) => attributes[id]!);
    g.morphTargetsRelative = d.morphTargetsRelative;
    if (d.index !== null) g.setIndex(attributes[d.index]!);
    for (const x of d.groups) g.addGroup(x.start, x.count, x.materialIndex);
    g.userData = d.userData as Record<string, unknown>;
    return g;
  });
  const materials = scene.materials.map(rebuildMaterial);
  const node = (n: NodeArrays): THREE.Object3D => {
    const o = n.mesh
      ? new THREE.Mesh(geometries[n.mesh.geometry], Array.isArray(n.mesh.material) ? n.mesh.material.map((i) => materials[i]!) : materials[n.mesh.material])
      : new THREE.Group();
    o.name = n.name;
    o.position.fromArray(n.position);
    o.quaternion.fromArray(n.quaternion);
    o.scale.fromArray(n.scale);
    o.visible = n.visible;
    for (const c of n.children) o.add(node(c));
    return o;
  };
  const root = node(scene.root);
  root.updateMatrixWorld(true);
  return root;
}

function attributeArrays(a: THREE.BufferAttribute | THREE.InterleavedBufferAttribute, owned: ReadonlySet<ArrayBufferLike>,
  copies: ReadonlyMap<ArrayLike<number>, TypedArray>): AttributeArrays {
  if ((a as THREE.InterleavedBufferAttribute).isInterleavedBufferAttribute) {
    // de-interleaved: the exporters read components one by one, so they write the same values
    const src = a as THREE.InterleavedBufferAttribute;
    const Ctor = src.array.constructor as new (n: number) => TypedArray;
    const out = new Ctor(src.count * src.itemSize);
    for (let i = 0; i < src.count; i++) for (let c = 0; c < src.itemSize; c++) out[i * src.itemSize + c] = src.getComponent(i, c);
    return { array: out, itemSize: src.itemSize, normalized: src.normalized, name: src.name };
  }
  const b = a as THREE.BufferAttribute;
  const array = b.array as TypedArray;
  return { array: owned.has(array.buffer) ? array : copies.get(array) ?? array.slice(), itemSize: b.itemSize, normalized: b.normalized, name: b.name };
}

function materialArrays(m: THREE.Material): MaterialArrays {
  const out: MaterialArrays = { type: m.type, values: {}, colors: {}, vectors: {}, eulers: {}, textures: [] };
  for (const [key, value] of Object.entries(m)) {
    if (SKIPPED.has(key) || typeof value === 'function') continue;
    if (value === null || value === undefined || typeof value === 'number' || typeof value === 'boolean' || typeof value === 'string') {
      out.values[key] = value;
    } else if ((value as THREE.Color).isColor) {
      const c = value as THREE.Color;
      out.colors[key] = [c.r, c.g, c.b];
    } else if ((value as THREE.Vector2).isVector2) {
      out.vectors[key] = [(value as THREE.Vector2).x, (value as THREE.Vector2).y];
    } else if ((value as THREE.Euler).isEuler) {
      const e = value as THREE.Euler;
      out.eulers[key] = [e.x, e.y, e.z, e.order];
    } else if ((value as THREE.Texture).isTexture) {
      out.textures.push(key);
    } else if (Array.isArray(value) && value.every((x) => typeof x === 'number')) {
      out.values[key] = [...value];
    } else if (key === 'userData') {
      out.values[key] = plainCopy(value);
    }
  }
  return out;
}

function rebuildMaterial(d: MaterialArrays): THREE.Material {
  const Ctor = (THREE as unknown as Record<string, unknown>)[d.type];
  if (typeof Ctor !== 'function') throw new Error(`export: cannot rebuild a material of type '${d.type}'`);
  const m = new (Ctor as new () => THREE.Material)() as unknown as Record<string, unknown>;
  for (const [key, value] of Object.entries(d.values)) m[key] = value;
  for (const [key, [r, g, b]] of Object.entries(d.colors)) {
    const c = m[key] as THREE.Color | undefined;
    if (c?.isColor) { c.r = r; c.g = g; c.b = b; } else m[key] = new THREE.Color(r, g, b);
  }
  for (const [key, [x, y]] of Object.entries(d.vectors)) {
    const v = m[key] as THREE.Vector2 | undefined;
    if (v?.isVector2) v.set(x, y); else m[key] = new THREE.Vector2(x, y);
  }
  for (const [key, [x, y, z, order]] of Object.entries(d.eulers)) {
    const e = m[key] as THREE.Euler | undefined;
    if (e?.isEuler) e.set(x, y, z, order); else m[key] = new THREE.Euler(x, y, z, order);
  }
  for (const key of d.textures) m[key] = null;
  return m as unknown as THREE.Material;
}

/** A JSON-able copy of userData (what GLTFExporter writes as extras); {} when it is not JSON-able. */
function plainCopy(value: unknown): unknown {
  try {
    return JSON.parse(JSON.stringify(value ?? {})) as unknown;
  } catch {
    return {};
  }
}
