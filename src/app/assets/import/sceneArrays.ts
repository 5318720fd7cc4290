import * as THREE from 'three';

/**
 * A parsed model as plain data: the node tree (names, local matrices), every geometry's arrays (to be
 * transferred, not copied) with its bounds, and the materials as three.js JSON. The import worker builds it;
 * the page turns it back into objects with no per-vertex loop (`sceneFromArrays`).
 */
export interface SceneArrays {
  nodes: NodeData[];
  geometries: GeometryData[];
  materials: unknown[];
}

interface NodeData {
  name: string;
  kind: 'group' | 'mesh' | 'object';
  matrix: number[];
  parent: number;
  geometry?: number;
  /** Material indices: one, or an array for a multi-material mesh. */
  material?: number | number[];
  userData: Record<string, unknown>;
}

interface AttributeData { name: string; array: ArrayLike<number> & ArrayBufferView; itemSize: number; normalized: boolean }

interface GeometryData {
  name: string;
  attributes: AttributeData[];
  index: (ArrayLike<number> & ArrayBufferView) | null;
  groups: { start: number; count: number; materialIndex: number }[];
  box: [number, number, number, number, number, number] | null;
  sphere: [number, number, number, number] | null;
}

/** Plain arrays of a tree of meshes (no copies of typed arrays that are plain attributes already). */
export function sceneToArrays(root: THREE.Object3D): SceneArrays {
  const nodes: NodeData[] = [];
  const geometries: GeometryData[] = [];
  const materials: unknown[] = [];
  const geometryIndex = new Map<THREE.BufferGeometry, number>();
  const materialIndex = new Map<THREE.Material, number>();
  const materialOf = (m: THREE.Material): number => {
    let i = materialIndex.get(m);
    if (i === undefined) {
      i = materials.length;
      materials.push(m.toJSON());
      materialIndex.set(m, i);
    }
    return i;
  };
  const visit = (o: THREE.Object3D, parent: number): void => {
    o.updateMatrix();
    const node: NodeData = { name: o.name, kind: 'object', matrix: o.matrix.toArray(), parent, userData: { ...o.userData } };
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh) {
      node.kind = 'mesh';
      let g = geometryIndex.get(mesh.geometry);
      if (g === undefined) {
        g = geometries.length;
        geometries.push(geometryToData(mesh.geometry));
        geometryIndex.set(mesh.geometry, g);
      }
      node.geometry = g;
      node.material = Array.isArray(mesh.material) ? mesh.material.map(materialOf) : materialOf(mesh.material);
    } else if ((o as THREE.Group).isGroup) node.kind = 'group';
    const self = nodes.length;
    nodes.push(node);
    for (const child of o.children) visit(child, self);
  };
  visit(root, -1);
  return { nodes, geometries, materials };
}

function geometryToData(geometry: THREE.BufferGeometry): GeometryData {
  const attributes: AttributeData[] = [];
  for (const [name, a] of Object.entries(geometry.attributes)) {
    if (a instanceof THREE.BufferAttribute) {
      attributes.push({ name, array: a.array as AttributeData['array'], itemSize: a.itemSize, normalized: a.normalized });
    } else {
      // interleaved: unpack as float32 (getComponent undoes the normalisation, so the copy is not normalised)
      const out = new Float32Array(a.count * a.itemSize);
      for (let i = 0; i < a.count; i++) for (let c = 0; c < a.itemSize; c++) out[i * a.itemSize + c] = a.getComponent(i, c);
      attributes.push({ name, array: out, itemSize: a.itemSize, normalized: false });
    }
  }
  if (!geometry.boundingBox) geometry.computeBoundingBox();
  if (!geometry.boundingSphere) geometry.computeBoundingSphere();
  const b = geometry.boundingBox!, s = geometry.boundingSphere!;
  return {
    name: geometry.name,
    attributes,
    index: geometry.index ? (geometry.index.array as AttributeData['array']) : null,
    groups: geometry.groups.map((g) => ({ start: g.start, count: g.count, materialIndex: g.materialIndex ?? 0 })),
    box: [b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z],
    sphere: [s.center.x, s.center.y, s.center.z, s.radius],
  };
}

/** The buffers to transfer with a SceneArrays (each once). */
export function sceneBuffers(scene: SceneArrays): ArrayBuffer[] {
  const out = new Set<ArrayBuffer>();
  for (const g of scene.geometries) {
    for (const a of g.attributes) if (a.array.buffer instanceof ArrayBuffer) out.add(a.array.buffer);
    if (g.index && g.index.buffer instanceof ArrayBuffer) out.add(g.index.buffer);
  }
  return [...out];
}

/** The objects again: wraps the arrays, parses the materials (no per-vertex work, so cheap on the page). */
export function sceneFromArrays(scene: SceneArrays): THREE.Group {
  const loader = new THREE.MaterialLoader();
  const materials = scene.materials.map((json) => loader.parse(json));
  const geometries = scene.geometries.map(geometryFromData);
  const objects: THREE.Object3D[] = [];
  for (const n of scene.nodes) {
    let o: THREE.Object3D;
    if (n.kind === 'mesh') {
      const material = Array.isArray(n.material) ? n.material.map((i) => materials[i]!) : materials[n.material ?? 0]!;
      o = new THREE.Mesh(geometries[n.geometry!], material);
    } else o = n.kind === 'group' ? new THREE.Group() : new THREE.Object3D();
    o.name = n.name;
    o.userData = n.userData;
    o.matrix.fromArray(n.matrix);
    o.matrix.decompose(o.position, o.quaternion, o.scale);
    objects.push(o);
    if (n.parent >= 0) objects[n.parent]!.add(o);
  }
  const root = objects[0];
  if (root instanceof THREE.Group) return root;
  const group = new THREE.Group();
  if (root) group.add(root);
  return group;
}

function geometryFromData(d: GeometryData): THREE.BufferGeometry {
  const g = new THREE.BufferGeometry();
  g.name = d.name;
  for (const a of d.attributes) g.setAttribute(a.name, new THREE.BufferAttribute(a.array as unknown as THREE.TypedArray, a.itemSize, a.normalized));
  if (d.index) g.setIndex(new THREE.BufferAttribute(d.index as unknown as THREE.TypedArray, 1));
  for (const x of d.groups) g.addGroup(x.start, x.count, x.materialIndex);
  if (d.box) g.boundingBox = new THREE.Box3(new THREE.Vector3(d.box[0], d.box[1], d.box[2]), new THREE.Vector3(d.box[3], d.box[4], d.box[5]));
  if (d.sphere) g.boundingSphere = new THREE.Sphere(new THREE.Vector3(d.sphere[0], d.sphere[1], d.sphere[2]), d.sphere[3]);
  return g;
}
