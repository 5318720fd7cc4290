// A tree of meshes as plain data (typed arrays, numbers, strings) that crosses postMessage, and the tree
// rebuilt from it. Both workers use it: the import worker describes what three's loaders parsed and the
// page rebuilds it (no per-vertex work there); the page describes the export's mesh-only tree and the
// export worker rebuilds it for three's exporters. What they read survives exactly: node kinds, names,
// transforms (the same position/quaternion/scale numbers compose the same matrices), visibility and
// userData, every attribute (array type, item size, normalized, name), index, groups, morph targets,
// geometry and material userData, each material's own properties, and (on request) geometry bounds.
// Sharing survives too (one geometry, attribute or material used twice is described once), so
// GLTFExporter writes the same accessors and materials and the editor sees the same sharing.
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
  /** min xyz, max xyz; only with DescribeOptions.bounds */
  box?: [number, number, number, number, number, number];
  /** center xyz, radius; only with DescribeOptions.bounds */
  sphere?: [number, number, number, number];
}

export interface MaterialArrays {
  /** The three.js class name (Material.type), e.g. MeshStandardMaterial. */
  type: string;
  /** Own numbers, booleans, strings, nulls and number arrays. */
  values: Record<string, unknown>;
  colors: Record<string, [number, number, number]>;
  vectors: Record<string, [number, number]>;
  eulers: Record<string, [number, number, number, THREE.EulerOrder]>;
  /** Names of properties holding a texture (set to null in the copy: the arrays cannot carry images). */
  textures: string[];
}

export interface NodeArrays {
  name: string;
  /** Group, Mesh or a plain Object3D (glTF nodes without a mesh). */
  kind: 'group' | 'mesh' | 'object';
  position: [number, number, number];
  quaternion: [number, number, number, number];
  scale: [number, number, number];
  visible: boolean;
  userData: unknown;
  children: NodeArrays[];
  mesh?: { geometry: number; material: number | number[] };
}

export interface SceneArrays {
  root: NodeArrays;
  geometries: GeometryArrays[];
  materials: MaterialArrays[];
  attributes: AttributeArrays[];
}

export interface DescribeOptions {
  /**
   * Values that replace a material's own in the description (the model's own look under the editor's
   * x-ray or wireframe); only properties the material has are replaced.
   */
  ownLook?: (material: THREE.Material) => Record<string, unknown>;
  /**
   * Buffers whose arrays go in as they are (the caller's own, to be transferred: no copy); 'all' for a
   * tree that is all the caller's (the import worker's parse). Every other array is copied.
   */
  owned?: ReadonlySet<ArrayBufferLike> | 'all';
  /** Source array -> a copy the caller made beforehand (a slice per task: see export/sliceCopy.ts). */
  copies?: ReadonlyMap<ArrayLike<number>, TypedArray>;
  /** Carry each geometry's bounding box and sphere (computed where missing), so the receiver need not. */
  bounds?: boolean;
  /**
   * Interleaved attributes unpacked as float32 values, normalisation undone (the import: the editor
   * deforms and reads plain float arrays). Default: de-interleaved in their own array type and flag.
   */
  interleavedAsFloat32?: boolean;
}

/** Material fields never copied: identity and bookkeeping (id is read-only; listeners belong to the page). */
const SKIPPED = new Set(['id', 'version', '_listeners', 'defines', 'uniforms', 'clippingPlanes']);

/** Describes the tree under `root` (see the file comment and DescribeOptions). */
export function describeScene(root: THREE.Object3D, options: DescribeOptions = {}): SceneArrays {
  const scene: SceneArrays = { root: undefined as never, geometries: [], materials: [], attributes: [] };
  const geometryIds = new Map<THREE.BufferGeometry, number>();
  const attributeIds = new Map<THREE.BufferAttribute | THREE.InterleavedBufferAttribute, number>();
  const materialIds = new Map<THREE.Material, number>();
  const attributeId = (a: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): number => {
    let id = attributeIds.get(a);
    if (id === undefined) {
      id = scene.attributes.push(attributeArrays(a, options)) - 1;
      attributeIds.set(a, id);
    }
    return id;
  };
  const geometryId = (g: THREE.BufferGeometry): number => {
    let id = geometryIds.get(g);
    if (id === undefined) {
      const morph: Record<string, number[]> = {};
      for (const [name, list] of Object.entries(g.morphAttributes)) morph[name] = list.map(attributeId);
      const d: GeometryArrays = {
        name: g.name,
        attributes: Object.fromEntries(Object.entries(g.attributes).map(([name, a]) => [name, attributeId(a)])),
        morphAttributes: morph,
        morphTargetsRelative: g.morphTargetsRelative,
        index: g.index ? attributeId(g.index) : null,
        groups: g.groups.map((x) => ({ ...x })),
        userData: plainCopy(g.userData),
      };
      if (options.bounds) {
        if (!g.boundingBox) g.computeBoundingBox();
        if (!g.boundingSphere) g.computeBoundingSphere();
        const b = g.boundingBox!, s = g.boundingSphere!;
        d.box = [b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z];
        d.sphere = [s.center.x, s.center.y, s.center.z, s.radius];
      }
      id = scene.geometries.push(d) - 1;
      geometryIds.set(g, id);
    }
    return id;
  };
  const materialId = (m: THREE.Material): number => {
    let id = materialIds.get(m);
    if (id === undefined) {
      const d = materialArrays(m);
      for (const [key, value] of Object.entries(options.ownLook?.(m) ?? {})) if (key in m) d.values[key] = value;
      id = scene.materials.push(d) - 1;
      materialIds.set(m, id);
    }
    return id;
  };
  const node = (o: THREE.Object3D): NodeArrays => {
    const mesh = o as THREE.Mesh;
    const n: NodeArrays = {
      name: o.name,
      kind: mesh.isMesh ? 'mesh' : (o as THREE.Group).isGroup ? 'group' : 'object',
      position: o.position.toArray() as NodeArrays['position'],
      quaternion: o.quaternion.toArray() as NodeArrays['quaternion'],
      scale: o.scale.toArray() as NodeArrays['scale'],
      visible: o.visible,
      userData: plainCopy(o.userData),
      children: o.children.map(node),
    };
    if (mesh.isMesh) {
      const material = mesh.material;
      n.mesh = { geometry: geometryId(mesh.geometry), material: Array.isArray(material) ? material.map(materialId) : materialId(material) };
    }
    return n;
  };
  scene.root = node(root);
  return scene;
}

/** The buffers of `scene` (each once), for postMessage's transfer list (shared memory is not transferred). */
export function sceneTransferables(scene: SceneArrays): ArrayBuffer[] {
  const out = new Set<ArrayBuffer>();
  for (const a of scene.attributes) if (a.array.buffer instanceof ArrayBuffer) out.add(a.array.buffer);
  return [...out];
}

/** Whether a material holds a texture (GLTFExporter would write its image; the arrays cannot carry it). */
export function hasTexture(material: THREE.Material): boolean {
  return Object.values(material).some((v) => (v as THREE.Texture | null)?.isTexture === true);
}

/** The tree `describeScene` described, rebuilt (wrapping the arrays, no per-vertex work), world matrices updated. */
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
    if (d.box) g.boundingBox = new THREE.Box3(new THREE.Vector3(d.box[0], d.box[1], d.box[2]), new THREE.Vector3(d.box[3], d.box[4], d.box[5]));
    if (d.sphere) g.boundingSphere = new THREE.Sphere(new THREE.Vector3(d.sphere[0], d.sphere[1], d.sphere[2]), d.sphere[3]);
    return g;
  });
  const materials = scene.materials.map(rebuildMaterial);
  const node = (n: NodeArrays): THREE.Object3D => {
    const o = n.mesh
      ? new THREE.Mesh(geometries[n.mesh.geometry], Array.isArray(n.mesh.material) ? n.mesh.material.map((i) => materials[i]!) : materials[n.mesh.material])
      : n.kind === 'object' ? new THREE.Object3D() : new THREE.Group();
    o.name = n.name;
    o.position.fromArray(n.position);
    o.quaternion.fromArray(n.quaternion);
    o.scale.fromArray(n.scale);
    o.visible = n.visible;
    o.userData = n.userData as Record<string, unknown>;
    for (const c of n.children) o.add(node(c));
    return o;
  };
  const root = node(scene.root);
  root.updateMatrixWorld(true);
  return root;
}

function attributeArrays(a: THREE.BufferAttribute | THREE.InterleavedBufferAttribute, options: DescribeOptions): AttributeArrays {
  if ((a as THREE.InterleavedBufferAttribute).isInterleavedBufferAttribute) {
    const src = a as THREE.InterleavedBufferAttribute;
    const n = src.count, size = src.itemSize;
    if (options.interleavedAsFloat32) {
      // getComponent undoes the normalisation, so the copy is not normalised
      const out = new Float32Array(n * size);
      for (let i = 0; i < n; i++) for (let c = 0; c < size; c++) out[i * size + c] = src.getComponent(i, c);
      return { array: out, itemSize: size, normalized: false, name: src.name };
    }
    // de-interleaved, the stored values as they are (the exporters read components one by one, so
    // they write the same values); not getComponent, which would denormalise into an integer array
    const Ctor = src.array.constructor as new (n: number) => TypedArray;
    const out = new Ctor(n * size);
    const { array, stride } = src.data;
    for (let i = 0; i < n; i++) for (let c = 0; c < size; c++) out[i * size + c] = array[i * stride + src.offset + c]!;
    return { array: out, itemSize: size, normalized: src.normalized, name: src.name };
  }
  const b = a as THREE.BufferAttribute;
  const array = b.array as TypedArray;
  const { owned = new Set(), copies } = options;
  const own = owned === 'all' || owned.has(array.buffer);
  return { array: own ? array : copies?.get(array) ?? array.slice(), itemSize: b.itemSize, normalized: b.normalized, name: b.name };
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
  if (typeof Ctor !== 'function') throw new Error(`sceneArrays: cannot rebuild a material of type '${d.type}'`);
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
