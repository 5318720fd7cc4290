import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { importModel, ModelImportError } from '../../../src/app/import/importModel.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

const fixture = (name: string): ArrayBuffer => {
  const b = readFileSync(new URL(`../../fixtures/${name}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};
const text = (s: string): ArrayBuffer => new TextEncoder().encode(s).buffer as ArrayBuffer;

function meshes(root: THREE.Object3D): THREE.Mesh[] {
  const out: THREE.Mesh[] = [];
  root.traverse((o) => { if ((o as THREE.Mesh).isMesh) out.push(o as THREE.Mesh); });
  return out;
}
const vertexCount = (root: THREE.Object3D) => meshes(root).reduce((n, m) => n + m.geometry.getAttribute('position').count, 0);

async function importError(name: string, bytes: ArrayBuffer): Promise<ModelImportError> {
  const error = await importModel(name, bytes).then(() => undefined, (e: unknown) => e);
  expect(error).toBeInstanceOf(ModelImportError);
  const e = error as ModelImportError;
  expect(e.fileName).toBe(name);
  expect(e.message.startsWith(`${name}: `)).toBe(true);
  return e;
}

describe('importModel', () => {
  it.each([
    ['icosphere.obj', 20 * 9 * 3],
    ['torus-ascii.stl', 10 * 16 * 6],
    ['cone-binary.stl', 3 * (24 * 4 * 2 - 24 + 24)], // the tip row has no degenerate triangles,
    ['cylinder.ply', 21 * 7 + 2 * (20 + 21)],
  ])('%s loads as one mesh with %i vertices and normals', async (name, expected) => {
    const progress: number[] = [];
    const group = await importModel(name, fixture(name), (f) => progress.push(f));
    expect(group).toBeInstanceOf(THREE.Group);
    const parts = meshes(group);
    expect(parts).toHaveLength(1);
    expect(vertexCount(group)).toBe(expected);
    expect(parts[0].geometry.getAttribute('normal').count).toBe(expected);
    expect(progress.at(-1)).toBe(1);
    expect(progress).toEqual([...progress].sort((a, b) => a - b));
  });

  it('is case-insensitive about the extension', async () => {
    const group = await importModel('ICOSPHERE.OBJ', fixture('icosphere.obj'));
    expect(vertexCount(group)).toBe(540);
  });

  it('OBJ keeps uv and normals from the file', async () => {
    const geometry = meshes(await importModel('icosphere.obj', fixture('icosphere.obj')))[0].geometry;
    expect(geometry.getAttribute('uv')).toBeDefined();
    expect(geometry.getAttribute('normal')).toBeDefined();
  });

  it('computes normals when the file has none', async () => {
    const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
    const n = meshes(await importModel('tri.obj', text(obj)))[0].geometry.getAttribute('normal');
    expect([n.getX(0), n.getY(0), n.getZ(0)]).toEqual([0, 0, 1]);
  });

  it('GLB with two meshes keeps both materials and the node hierarchy with transforms', async () => {
    const group = await importModel('two-meshes.glb', fixture('two-meshes.glb'));
    const parts = meshes(group);
    expect(parts.map((m) => m.name).sort()).toEqual(['blue-ball', 'red-box']);
    const colours = parts.map((m) => (m.material as THREE.MeshStandardMaterial).color.getHex());
    expect(new Set(colours).size).toBe(2);
    const ball = parts.find((m) => m.name === 'blue-ball')!;
    expect(ball.parent?.name).toBe('holder');
    group.updateMatrixWorld(true);
    const ballCentre = new THREE.Box3().setFromObject(ball).getCenter(new THREE.Vector3());
    expect(ballCentre.x).toBeCloseTo(1, 4);
    expect(ballCentre.y).toBeCloseTo(0.25, 4);
    const boxCentre = new THREE.Box3().setFromObject(parts.find((m) => m.name === 'red-box')!).getCenter(new THREE.Vector3());
    expect(boxCentre.x).toBeCloseTo(-1, 4);
  });

  it('accepts a .gltf with an embedded data-URI buffer', async () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const uri = `data:application/octet-stream;base64,${Buffer.from(positions.buffer).toString('base64')}`;
    const gltf = {
      asset: { version: '2.0' },
      buffers: [{ uri, byteLength: 36 }],
      bufferViews: [{ buffer: 0, byteLength: 36 }],
      accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
      nodes: [{ mesh: 0 }], scenes: [{ nodes: [0] }], scene: 0,
    };
    const group = await importModel('tri.gltf', text(JSON.stringify(gltf)));
    expect(vertexCount(group)).toBe(3);
    expect(meshes(group)[0].geometry.getAttribute('normal')).toBeDefined();
  });

  it('explains that a .gltf with an external buffer needs its neighbours', async () => {
    const e = await importError('external-buffer.gltf', fixture('external-buffer.gltf'));
    expect(e.message).toMatch(/external file 'mesh\.bin'/);
    expect(e.message).toMatch(/\.glb/);
  });

  it('rejects unsupported extensions', async () => {
    expect((await importError('model.fbx', text('x'))).message).toMatch(/unsupported file type/);
    expect((await importError('noextension', text('x'))).message).toMatch(/unsupported file type/);
  });

  it('rejects an empty file', async () => {
    expect((await importError('empty.stl', new ArrayBuffer(0))).message).toMatch(/empty/);
  });

  it('rejects a corrupt GLB, wrapping the loader error with the file name', async () => {
    const e = await importError('corrupt.glb', fixture('corrupt.glb'));
    expect(e.message).toMatch(/could not parse the GLB data/);
  });

  it('rejects NaN vertex positions, saying how many', async () => {
    const e = await importError('nan-vertices.obj', fixture('nan-vertices.obj'));
    expect(e.message).toMatch(/3 of 6 vertices have non-finite/);
  });

  it('rejects garbage that the loaders silently accept (no vertices / no mesh)', async () => {
    const garbage = new Uint8Array(300).map((_, i) => (i * 31 + 7) % 256).buffer as ArrayBuffer;
    expect((await importError('garbage.stl', garbage)).message).toMatch(/no vertices|could not parse/);
    expect((await importError('garbage.obj', text('hello world\nthis is not a model\n'))).message).toMatch(/no mesh/);
    expect((await importError('garbage.ply', garbage)).message).toMatch(/could not parse|no vertices|no mesh/);
  });

  it('rejects a PLY whose header declares more records than its body holds with src/io\'s message (the CLI\'s), not a DataView error', async () => {
    // 2^31 vertices of 12 bytes each, and a 36-byte body: three's PLYLoader read past the end
    const header = 'ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n';
    const bytes = new Uint8Array([...new TextEncoder().encode(header), ...new Uint8Array(36)]).buffer as ArrayBuffer;
    const e = await importError('huge.ply', bytes);
    expect(e.message).toMatch(/PLY body is too short: element vertex declares 2147483648 records, which need at least \d+ bytes, but the body holds 36\)?$/);
    expect(e.message).not.toMatch(/DataView/);
  });

  it('rejects a PLY point cloud and an OBJ made only of points/lines', async () => {
    const ply = 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n';
    expect((await importError('cloud.ply', text(ply))).message).toMatch(/point cloud/);
    expect((await importError('lines.obj', text('v 0 0 0\nv 1 0 0\nl 1 2\n'))).message).toMatch(/no mesh/);
  });

  it('rejects a file three.js shows but src/io (export, ffd deform) cannot read, with io\'s message', async () => {
    // OBJLoader draws this triangle; its corners name normal 5, which the file does not define
    const e = await importError('bad-normals.obj', text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//5 2//5 3//5\n'));
    expect(e.message).toBe('bad-normals.obj: line 4: face refers to normal 5, but the file defines 0');
  });
});

describe('truncated GLB', () => {
  it('says the file is truncated and names it (not "Invalid typed array length")', async () => {
    installNodeShims();
    const whole = fixture('two-meshes.glb');
    for (const keep of [whole.byteLength - 1, Math.floor(whole.byteLength / 2), 20, 8]) {
      const e = await importError('scene.glb', whole.slice(0, keep));
      expect(e.message, `cut at ${keep} bytes`).toMatch(/^scene\.glb: the GLB file is truncated/);
    }
    // the whole file still imports
    await expect(importModel('scene.glb', whole)).resolves.toBeTruthy();
  });
});
