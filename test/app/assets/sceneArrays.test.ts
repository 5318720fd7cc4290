// sceneArrays: a mesh tree as plain arrays and back, with nothing lost that the editor (import) or
// three's exporters (export) read: hierarchy, kinds, names, transforms, attributes, index, groups,
// morph targets, bounds, userData, materials' types and own values, and the sharing between meshes.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { importModel } from '../../../src/app/import/importModel.js';
import { describeScene, hasTexture, rebuildScene, sceneTransferables, type SceneArrays } from '../../../src/app/assets/sceneArrays.js';
import { writeModel } from '../../../src/app/export/writeModel.js';
import { EXPORT_FORMATS } from '../../../src/app/export/exportSceneModel.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

const fixture = (name: string): ArrayBuffer => {
  const b = readFileSync(new URL(`../../fixtures/${name}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};

/** What the import worker sends: its own arrays, bounds, interleaved as float32. */
const IMPORT = { owned: 'all', bounds: true, interleavedAsFloat32: true } as const;

interface Flat { name: string; type: string; matrix: number[]; parent: string | null; attributes?: Record<string, number[]>; index?: number[];
  groups?: unknown[]; box?: number[]; sphere?: number[]; materials?: unknown[] }

function flatten(root: THREE.Object3D): Flat[] {
  const out: Flat[] = [];
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    const f: Flat = { name: o.name, type: o.type, matrix: o.matrix.toArray().map((x) => Math.fround(x)), parent: o.parent ? o.parent.name : null };
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh) {
      const g = mesh.geometry;
      f.attributes = Object.fromEntries(Object.entries(g.attributes).map(([k, a]) => [k, Array.from({ length: a.count * a.itemSize }, (_, i) => a.getComponent(Math.floor(i / a.itemSize), i % a.itemSize))]));
      f.index = g.index ? Array.from(g.index.array) : undefined;
      f.groups = g.groups;
      f.box = g.boundingBox ? [...g.boundingBox.min.toArray(), ...g.boundingBox.max.toArray()] : undefined;
      f.sphere = g.boundingSphere ? [...g.boundingSphere.center.toArray(), g.boundingSphere.radius] : undefined;
      const ms = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      f.materials = ms.map((m) => ({ type: m.type, name: m.name, color: (m as THREE.MeshStandardMaterial).color?.getHex(),
        vertexColors: m.vertexColors, side: m.side, flatShading: (m as THREE.MeshStandardMaterial).flatShading }));
    }
    out.push(f);
  });
  return out;
}

/** Two transformed meshes sharing a geometry, two materials by groups, colours, morph targets, userData. */
function busyContent(): THREE.Group {
  const content = new THREE.Group();
  content.name = 'busy';
  content.rotation.set(0.3, -0.2, 0.1);
  const g = new THREE.TorusKnotGeometry(1, 0.3, 32, 8);
  g.clearGroups();
  const half = Math.floor(g.index!.count / 6) * 3;
  g.addGroup(0, half, 0);
  g.addGroup(half, g.index!.count - half, 1);
  const position = g.getAttribute('position');
  g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * position.count).map((_, i) => (i % 7) / 7), 3));
  g.morphAttributes.position = [new THREE.BufferAttribute(new Float32Array(3 * position.count).map((_, i) => Math.sin(i)), 3)];
  g.morphTargetsRelative = true;
  g.userData = { source: 'test', n: 3 };
  const physical = new THREE.MeshPhysicalMaterial({ color: new THREE.Color(0.123456, 0.7, 0.3), roughness: 0.37, clearcoat: 0.5, sheenColor: 0x203040, name: 'shiny' });
  physical.userData = { tag: 'x' };
  const standard = new THREE.MeshStandardMaterial({ color: 0x336699, metalness: 0.8, name: 'plain', side: THREE.DoubleSide });
  const a = new THREE.Mesh(g, [physical, standard]);
  a.name = 'a';
  a.position.set(0.5, 0.25, -0.3);
  const holder = new THREE.Group();
  holder.name = 'holder';
  holder.position.set(0, 2, 0);
  holder.scale.setScalar(0.5);
  holder.userData = { note: 'kept' };
  const b = new THREE.Mesh(g, standard);
  b.name = 'b';
  b.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), 0.7);
  b.visible = false;
  const plain = new THREE.Object3D();
  plain.name = 'plain node';
  holder.add(b, plain);
  content.add(a, holder);
  return content;
}

/** The description as postMessage delivers it. */
const crossed = (scene: SceneArrays): SceneArrays => structuredClone(scene, { transfer: sceneTransferables(scene) });

describe('the import direction: a parsed file comes back the same', () => {
  it.each(['two-meshes.glb', 'icosphere.obj', 'cylinder.ply', 'cone-binary.stl'])('%s', async (name) => {
    const original = await importModel(name, fixture(name), undefined, { synchronous: true });
    const expected = flatten(original);
    const arrays = describeScene(original, IMPORT);
    // the bounds travel, so the page computes none
    expect(arrays.geometries.every((g) => g.box && g.sphere)).toBe(true);
    // what the worker transfers: its own arrays (no copies), every buffer once
    const buffers = sceneTransferables(arrays);
    expect(buffers.length).toBeGreaterThan(0);
    expect(new Set(buffers).size).toBe(buffers.length);
    original.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) expect(arrays.attributes.map((a) => a.array)).toContain((o as THREE.Mesh).geometry.getAttribute('position').array);
    });
    const again = structuredClone(describeScene(original, IMPORT)); // before the transfer detaches the arrays
    const rebuilt = rebuildScene(crossed(arrays));
    expect(rebuilt).toBeInstanceOf(THREE.Group);
    expect(flatten(rebuilt)).toEqual(expected);
    // materials' types and every own value, node userData, geometry userData: the same description again
    expect(describeScene(rebuilt, IMPORT)).toEqual(again);
  });
});

describe('the export direction: three\'s exporters write the same bytes from the rebuilt tree', () => {
  it.each(EXPORT_FORMATS.map((f) => [f]))('transformed, shared, multi-material, morphing meshes as %s', async (format) => {
    const original = busyContent();
    original.updateMatrixWorld(true); // as meshOnlyCopy leaves it
    const on = await writeModel(original, format);
    const rebuilt = rebuildScene(crossed(describeScene(original)));
    expect(await writeModel(rebuilt, format)).toEqual(on);
  });

  it('copies every array except the owned ones and the ones copied beforehand', () => {
    const root = busyContent();
    const g = (root.children[0] as THREE.Mesh).geometry;
    const position = g.getAttribute('position').array as Float32Array;
    const normal = g.getAttribute('normal').array as Float32Array;
    const early = normal.slice();
    const scene = describeScene(root, { owned: new Set([position.buffer]), copies: new Map([[normal, early]]) });
    const arrays = scene.attributes.map((a) => a.array);
    expect(arrays).toContain(position);
    expect(arrays).toContain(early);
    expect(arrays).not.toContain(g.getAttribute('color').array);
    expect(arrays).not.toContain(g.index!.array);
    expect(scene.geometries[0]!.box).toBeUndefined(); // bounds only on request
  });

  it('ownLook replaces the values the material has, and only those', () => {
    const m = new THREE.MeshStandardMaterial({ opacity: 0.3, transparent: true });
    const scene = describeScene(new THREE.Mesh(new THREE.BoxGeometry(), m), { ownLook: () => ({ opacity: 1, transparent: false, notAField: 5 }) });
    expect(scene.materials[0]!.values).toMatchObject({ opacity: 1, transparent: false });
    expect(scene.materials[0]!.values).not.toHaveProperty('notAField');
    expect(m.opacity).toBe(0.3);
  });

  it('textures are named, not carried', () => {
    const m = new THREE.MeshStandardMaterial({ map: new THREE.Texture() });
    expect(hasTexture(m)).toBe(true);
    expect(hasTexture(new THREE.MeshStandardMaterial())).toBe(false);
    const scene = describeScene(new THREE.Mesh(new THREE.BoxGeometry(), m));
    expect(scene.materials[0]!.textures).toEqual(['map']);
    expect(((rebuildScene(scene) as THREE.Mesh).material as THREE.MeshStandardMaterial).map).toBeNull();
  });
});

describe('sharing and kinds', () => {
  it('one geometry, attribute or material used twice is described once and comes back shared', () => {
    const root = busyContent();
    const scene = describeScene(root);
    expect(scene.geometries).toHaveLength(1);
    expect(scene.materials.map((m) => m.type)).toEqual(['MeshPhysicalMaterial', 'MeshStandardMaterial']);
    const uv = (root.children[0] as THREE.Mesh).geometry.getAttribute('uv');
    const other = new THREE.BufferGeometry();
    other.setAttribute('position', uv.clone());
    other.setAttribute('uv', uv);
    root.add(new THREE.Mesh(other, new THREE.MeshBasicMaterial()));
    const two = describeScene(root);
    expect(two.attributes.length).toBe(scene.attributes.length + 1); // the shared uv once
    const back = rebuildScene(crossed(two));
    const a = back.getObjectByName('a') as THREE.Mesh, b = back.getObjectByName('b') as THREE.Mesh;
    expect(a.geometry).toBe(b.geometry);
    expect((a.material as THREE.Material[])[1]).toBe(b.material);
    expect((back.children[2] as THREE.Mesh).geometry.getAttribute('uv')).toBe(a.geometry.getAttribute('uv'));
  });

  it('keeps node kinds, visibility, userData and morph targets', () => {
    const back = rebuildScene(crossed(describeScene(busyContent())));
    expect(back.getObjectByName('plain node')!.type).toBe('Object3D');
    expect(back.getObjectByName('holder')!.type).toBe('Group');
    expect(back.getObjectByName('holder')!.userData).toEqual({ note: 'kept' });
    expect(back.getObjectByName('b')!.visible).toBe(false);
    const g = (back.getObjectByName('a') as THREE.Mesh).geometry;
    expect(g.morphAttributes.position).toHaveLength(1);
    expect(g.morphTargetsRelative).toBe(true);
    expect(g.userData).toEqual({ source: 'test', n: 3 });
    expect((back.getObjectByName('a') as THREE.Mesh).morphTargetInfluences).toEqual([0]);
  });
});

describe('interleaved attributes', () => {
  const interleaved = (): THREE.Group => {
    const data = new THREE.InterleavedBuffer(new Uint8Array([0, 255, 128, 9, 64, 32, 16, 8]), 4);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0]), 3));
    g.setAttribute('color', new THREE.InterleavedBufferAttribute(data, 3, 0, true));
    const root = new THREE.Group();
    root.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial({ vertexColors: true })));
    return root;
  };

  it('for the import: unpack to float32 values (normalisation undone), so values read the same', () => {
    const root = interleaved();
    const back = rebuildScene(describeScene(root, IMPORT));
    const color = (back.children[0] as THREE.Mesh).geometry.getAttribute('color');
    expect(color.array).toBeInstanceOf(Float32Array);
    expect(color.normalized).toBe(false);
    const own = (root.children[0] as THREE.Mesh).geometry.getAttribute('color');
    expect([color.getX(1), color.getY(1), color.getZ(1)]).toEqual([own.getX(1), own.getY(1), own.getZ(1)].map(Math.fround));
  });

  it('by default: de-interleaved in the own array type and flag, the stored values as they are', () => {
    const root = interleaved();
    const color = (rebuildScene(describeScene(root)).children[0] as THREE.Mesh).geometry.getAttribute('color');
    expect(color.array).toEqual(new Uint8Array([0, 255, 128, 64, 32, 16]));
    expect(color.normalized).toBe(true);
    const own = (root.children[0] as THREE.Mesh).geometry.getAttribute('color');
    expect([color.getX(1), color.getY(1), color.getZ(1)]).toEqual([own.getX(1), own.getY(1), own.getZ(1)]);
  });
});
