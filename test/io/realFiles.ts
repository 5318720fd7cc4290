// Mesh files as real exporters write them: three.js's OBJ/PLY/GLTF exporters run in Node,
// hand-written files in Blender's style, and the repository fixtures.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { PLYExporter } from 'three/addons/exporters/PLYExporter.js';
import type { MeshFormat } from '../../src/io/meshFormat.js';
import { installNodeShims } from '../assets/nodeShims.js';

installNodeShims();

export interface RealFile {
  readonly name: string;
  readonly format: MeshFormat;
  readonly bytes: Uint8Array;
  /** True when the file has normals that follow the deformation. */
  readonly normals: boolean;
}

const latin1 = (text: string): Uint8Array => Uint8Array.from(text, (c) => c.charCodeAt(0));

function fixture(name: string): Uint8Array {
  return new Uint8Array(readFileSync(new URL(`../fixtures/${name}`, import.meta.url)));
}

/** A bent, rotated sphere in a transformed hierarchy: normals that are not axis-aligned. */
function threeScene(): THREE.Object3D {
  const root = new THREE.Group();
  const holder = new THREE.Group();
  holder.position.set(0.25, -0.5, 1);
  holder.rotation.set(0.3, 0.7, -0.2);
  holder.scale.set(1.5, 0.75, 1);
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(1, 12, 8), new THREE.MeshStandardMaterial({ color: 0x336699 }));
  mesh.name = 'ball';
  holder.add(mesh);
  root.add(holder);
  root.updateMatrixWorld(true);
  return root;
}

/** An OBJ in the style of Blender's exporter: 6-decimal positions, 4-decimal normals (`vn 0.6040 ...`), -0. */
export function blenderObj(): string {
  const lines = ['# Blender 4.1.1', '# www.blender.org', 'mtllib untitled.mtl', 'o Cube'];
  const v: string[] = [], vn: string[] = [], vt: string[] = [], f: string[] = [];
  const rings = 6, segments = 8;
  for (let r = 0; r <= rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = (Math.PI * r) / rings, b = (2 * Math.PI * s) / segments;
      const x = Math.sin(a) * Math.cos(b), y = Math.cos(a), z = Math.sin(a) * Math.sin(b);
      v.push(`v ${x.toFixed(6)} ${(1.2 * y).toFixed(6)} ${z.toFixed(6)}`);
      const n = [x, y / 1.2, z], l = Math.hypot(...n);
      vn.push(`vn ${n.map((c) => (c / l).toFixed(4)).join(' ')}`);
      vt.push(`vt ${(s / segments).toFixed(6)} ${(r / rings).toFixed(6)}`);
    }
  }
  vn.push('vn 0.6040 -0.0000 0.7970'); // one flat-shading normal, as Blender writes them
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const i = r * segments + s + 1, j = r * segments + ((s + 1) % segments) + 1;
      const k = i + segments, m = j + segments;
      f.push(`f ${i}/${i}/${i} ${k}/${k}/${k} ${m}/${m}/${m} ${j}/${j}/${j}`);
    }
  }
  f.splice(5, 0, 's 0', `f 1/1/${vn.length} 2/2/${vn.length} 10/10/${vn.length}`, 's 1');
  return [...lines, ...v, ...vn, ...vt, 's 1', 'usemtl Material', ...f, ''].join('\n');
}

/** An ASCII PLY with float normals written with many digits, as several tools do. */
export function asciiPlyWithNormals(): string {
  const header = ['ply', 'format ascii 1.0', 'comment VCGLIB generated', 'element vertex 8',
    'property float x', 'property float y', 'property float z',
    'property float nx', 'property float ny', 'property float nz', 'property uchar red',
    'element face 2', 'property list uchar int vertex_index', 'end_header'];
  const body: string[] = [];
  for (let i = 0; i < 8; i++) {
    const p = [(i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5];
    const l = Math.hypot(...p);
    body.push(`${p.join(' ')} ${p.map((c) => (c / l).toPrecision(9)).join(' ')} ${200 + i}`);
  }
  return [...header, ...body, '3 0 1 2', '3 4 5 6', ''].join('\n');
}

/** A binary little-endian PLY with double positions and double normals (unit to float64 rounding). */
export function binaryPlyDoubleNormals(): Uint8Array {
  const count = 20;
  const head = latin1(['ply', 'format binary_little_endian 1.0', 'comment doubles', `element vertex ${count}`,
    'property double x', 'property double y', 'property double z',
    'property double nx', 'property double ny', 'property double nz', 'property float quality',
    `element face ${count - 2}`, 'property list uchar int vertex_index', 'end_header', ''].join('\n'));
  const body = new DataView(new ArrayBuffer(count * 52 + (count - 2) * 13));
  for (let i = 0; i < count; i++) {
    const a = i * 0.7, b = i * 1.3;
    const n = [Math.cos(a) * Math.sin(b), Math.sin(a) * Math.sin(b), Math.cos(b)];
    const p = n.map((c, k) => c * (1 + 0.1 * k));
    for (let k = 0; k < 3; k++) { body.setFloat64(52 * i + 8 * k, p[k], true); body.setFloat64(52 * i + 24 + 8 * k, n[k], true); }
    body.setFloat32(52 * i + 48, i / 3, true);
  }
  for (let f = 0; f < count - 2; f++) {
    const o = count * 52 + 13 * f;
    body.setUint8(o, 3);
    for (let c = 0; c < 3; c++) body.setInt32(o + 1 + 4 * c, f + c, true);
  }
  const out = new Uint8Array(head.length + body.byteLength);
  out.set(head); out.set(new Uint8Array(body.buffer), head.length);
  return out;
}

/** An XYZ file as scanners write them: a comment, -0, extra columns, tabs and commas. */
export function xyzPoints(): string {
  const lines = ['# x y z intensity'];
  for (let i = 0; i < 40; i++) {
    const p = [Math.cos(i), Math.sin(i * 0.5), (i % 7) / 7];
    lines.push(`${p[0].toFixed(5)}${i % 2 ? ',' : '\t'}${i % 5 ? p[1].toFixed(5) : '-0.00000'} ${p[2].toExponential(3)} ${i * 3}`);
  }
  return lines.join('\r\n') + '\r\n';
}

export async function realFiles(): Promise<RealFile[]> {
  const scene = threeScene();
  const obj = new OBJExporter().parse(scene);
  const plyAscii = new PLYExporter().parse(scene, undefined as never, {}) as unknown as string;
  const plyBinary = new PLYExporter().parse(scene, undefined as never, { binary: true, littleEndian: true }) as unknown as ArrayBuffer;
  const glb = await new GLTFExporter().parseAsync(scene, { binary: true }) as ArrayBuffer;
  const gltf = await new GLTFExporter().parseAsync(scene, { binary: false }) as object;
  return [
    { name: 'three OBJExporter', format: 'obj', bytes: latin1(obj), normals: true },
    { name: 'three PLYExporter ascii', format: 'ply', bytes: latin1(plyAscii), normals: true },
    { name: 'three PLYExporter binary', format: 'ply', bytes: new Uint8Array(plyBinary), normals: true },
    { name: 'three GLTFExporter glb', format: 'glb', bytes: new Uint8Array(glb), normals: true },
    { name: 'three GLTFExporter gltf', format: 'gltf', bytes: latin1(JSON.stringify(gltf)), normals: true },
    { name: 'Blender-style OBJ', format: 'obj', bytes: latin1(blenderObj()), normals: true },
    { name: 'ASCII PLY with normals', format: 'ply', bytes: latin1(asciiPlyWithNormals()), normals: true },
    { name: 'binary PLY, double normals', format: 'ply', bytes: binaryPlyDoubleNormals(), normals: true },
    { name: 'XYZ point list (-0, commas, comments)', format: 'xyz', bytes: latin1(xyzPoints()), normals: false },
    { name: 'fixture icosphere.obj', format: 'obj', bytes: fixture('icosphere.obj'), normals: true },
    { name: 'fixture cylinder.ply', format: 'ply', bytes: fixture('cylinder.ply'), normals: true },
    { name: 'fixture torus-ascii.stl', format: 'stl', bytes: fixture('torus-ascii.stl'), normals: false },
    { name: 'fixture cone-binary.stl', format: 'stl', bytes: fixture('cone-binary.stl'), normals: false },
    { name: 'fixture two-meshes.glb', format: 'glb', bytes: fixture('two-meshes.glb'), normals: true },
  ];
}
