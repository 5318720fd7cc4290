import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { exportMeshes, EXPORT_FORMATS, type ExportFormat } from '../../../src/app/export/exportSceneModel.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { installNodeShims } from '../../assets/nodeShims.js';
import { meshWorldPositions, unmatched } from '../../assets/pointSets.js';

installNodeShims();

/** Two meshes in a transformed hierarchy, one "deformed" in place, plus helpers that must not be exported. */
function scene(): { root: THREE.Group; helperPoints: number[] } {
  const root = new THREE.Group();
  root.position.set(0.5, 0, 0);
  const a = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1, 3, 3, 3), new THREE.MeshStandardMaterial({ color: 0xff0000 }));
  a.name = 'a';
  const position = a.geometry.getAttribute('position');
  for (let i = 0; i < position.count; i++) position.setY(i, position.getY(i) + 0.3 * position.getX(i) ** 2); // a bend
  const holder = new THREE.Group();
  holder.position.set(0, 2, 0);
  holder.scale.setScalar(0.5);
  const b = new THREE.Mesh(new THREE.SphereGeometry(1, 8, 6), new THREE.MeshStandardMaterial({ color: 0x0000ff }));
  b.name = 'b';
  holder.add(b);
  const helperPoints = [9, 9, 9, -9, -9, -9];
  const points = new THREE.Points(new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(helperPoints, 3)));
  const lines = new THREE.LineSegments(new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(helperPoints, 3)));
  root.add(a, holder, points, lines);
  return { root, helperPoints };
}

async function roundTrip(root: THREE.Object3D, format: ExportFormat): Promise<{ blob: Blob; back: THREE.Group }> {
  const blob = await exportMeshes(root, format);
  const back = await importModel(`out.${format}`, await blob.arrayBuffer());
  return { blob, back };
}

describe('exportMeshes', () => {
  it.each(EXPORT_FORMATS.map((f) => [f]))('%s re-imports to exactly the current world-space vertices, helpers left out', async (format) => {
    const { root, helperPoints } = scene();
    const expected = meshWorldPositions(root); // meshes only
    const { blob, back } = await roundTrip(root, format);
    expect(blob.size).toBeGreaterThan(0);
    const actual = meshWorldPositions(back);
    expect(unmatched(expected, actual, 1e-5)).toBe(0);
    expect(unmatched(actual, expected, 1e-5)).toBe(0);
    expect(unmatched(helperPoints, actual, 1e-3)).toBe(2);
  });

  it('GLB keeps materials, names and hierarchy', async () => {
    const { back } = await roundTrip(scene().root, 'glb');
    const names: string[] = [];
    const colours: number[] = [];
    back.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) {
        names.push(o.name);
        colours.push(((o as THREE.Mesh).material as THREE.MeshStandardMaterial).color.getHex());
      }
    });
    expect(names.sort()).toEqual(['a', 'b']);
    expect(colours.sort((x, y) => x - y)).toEqual([0x0000ff, 0xff0000]);
    expect(back.getObjectByName('b')!.parent!.scale.x).toBeCloseTo(0.5);
  });

  it('OBJ carries uv and normals; PLY carries normals and uv and is binary', async () => {
    const { root } = scene();
    const obj = await (await exportMeshes(root, 'obj')).text();
    expect(obj).toMatch(/^vt /m);
    expect(obj).toMatch(/^vn /m);
    const ply = new Uint8Array(await (await exportMeshes(root, 'ply')).arrayBuffer());
    const header = new TextDecoder().decode(ply.slice(0, 400));
    expect(header).toMatch(/format binary_little_endian/);
    expect(header).toMatch(/property float nx/);
    expect(header).toMatch(/property float s/);
  });

  it('STL is binary with one record per triangle', async () => {
    const { root } = scene();
    const bytes = await (await exportMeshes(root, 'stl')).arrayBuffer();
    const triangles = new DataView(bytes).getUint32(80, true);
    const box = (root.getObjectByName('a') as THREE.Mesh).geometry;
    const ball = (root.getObjectByName('b') as THREE.Mesh).geometry;
    expect(triangles).toBe((box.index!.count + ball.index!.count) / 3);
    expect(bytes.byteLength).toBe(84 + 50 * triangles);
  });

  it('exports the deformed state, not the rest state', async () => {
    const { root } = scene();
    const before = meshWorldPositions((await roundTrip(root, 'stl')).back);
    const a = root.getObjectByName('a') as THREE.Mesh;
    a.geometry.getAttribute('position').setZ(0, 5);
    const after = meshWorldPositions((await roundTrip(root, 'stl')).back);
    expect(Math.max(...after.filter((_, i) => i % 3 === 2))).toBeCloseTo(5, 5);
    expect(Math.max(...before.filter((_, i) => i % 3 === 2))).toBeLessThan(1);
  });

  it('refuses a tree without meshes', async () => {
    await expect(exportMeshes(new THREE.Group(), 'obj')).rejects.toThrow(/no mesh/);
  });
});
