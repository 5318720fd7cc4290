// The meshes of `npm run bench:cli`: one UV sphere (rings × segments vertices, 2·(rings − 1)·segments
// triangles) written as OBJ, binary and ASCII PLY, binary STL and GLB, and a
// displaced lattice around it. Coordinates are written with 6 decimals, as most exporters do.
import { Document, NodeIO } from '@gltf-transform/core';
import { createWriteStream } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fitLattice, stringifyLattice } from '../src/core/index.js';
import { displaceAll } from './pointCloud.js';

export const CLI_FORMATS = ['obj', 'ply', 'ascii.ply', 'stl', 'glb'] as const;
export type CliFormat = (typeof CLI_FORMATS)[number];

interface Sphere { positions: Float32Array; indices: Uint32Array }

/** rings × segments vertices on the unit sphere (float32, as every format below stores them). */
export function sphere(rings: number, segments: number): Sphere {
  const positions = new Float32Array(3 * rings * segments);
  for (let r = 0; r < rings; r++) {
    const polar = (Math.PI * (r + 0.5)) / rings;
    for (let s = 0; s < segments; s++) {
      const azimuth = (2 * Math.PI * s) / segments, i = 3 * (r * segments + s);
      // 6 decimals, so the text formats and the binary ones hold the same float32 values
      positions[i] = Number((Math.sin(polar) * Math.cos(azimuth)).toFixed(6));
      positions[i + 1] = Number((Math.sin(polar) * Math.sin(azimuth)).toFixed(6));
      positions[i + 2] = Number(Math.cos(polar).toFixed(6));
    }
  }
  // (rings − 1) bands of quads wrapping around in azimuth: 2·(rings − 1)·segments triangles (poles left open)
  const indices = new Uint32Array(6 * (rings - 1) * segments);
  let k = 0;
  for (let r = 0; r + 1 < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * segments + s, b = r * segments + ((s + 1) % segments), c = a + segments, d = b + segments;
      indices[k++] = a; indices[k++] = c; indices[k++] = b;
      indices[k++] = b; indices[k++] = c; indices[k++] = d;
    }
  }
  return { positions, indices };
}

const text6 = (x: number): string => x.toFixed(6);

/** Writes text produced in pieces through one stream, in 4 MB chunks. */
async function writeText(path: string, produce: (emit: (text: string) => void) => void): Promise<void> {
  const out = createWriteStream(path);
  let buffer = '';
  const pending: string[] = [];
  produce((text) => {
    buffer += text;
    if (buffer.length >= 1 << 22) { pending.push(buffer); buffer = ''; }
  });
  pending.push(buffer);
  for (const chunk of pending) {
    if (!out.write(chunk, 'latin1')) await new Promise<void>((resolve) => out.once('drain', () => resolve()));
  }
  await new Promise<void>((resolve, reject) => out.end((error?: Error | null) => (error ? reject(error) : resolve())));
}

function objText(mesh: Sphere, emit: (text: string) => void): void {
  const p = mesh.positions, t = mesh.indices;
  emit('# bench:cli sphere\n');
  for (let i = 0; i < p.length; i += 3) emit(`v ${text6(p[i])} ${text6(p[i + 1])} ${text6(p[i + 2])}\n`);
  for (let i = 0; i < t.length; i += 3) emit(`f ${t[i] + 1} ${t[i + 1] + 1} ${t[i + 2] + 1}\n`);
}

function plyHeader(format: string, mesh: Sphere): string {
  return `ply\nformat ${format} 1.0\nelement vertex ${mesh.positions.length / 3}\nproperty float x\nproperty float y\nproperty float z\n`
    + `element face ${mesh.indices.length / 3}\nproperty list uchar int vertex_indices\nend_header\n`;
}

function asciiPlyText(mesh: Sphere, emit: (text: string) => void): void {
  const p = mesh.positions, t = mesh.indices;
  emit(plyHeader('ascii', mesh));
  for (let i = 0; i < p.length; i += 3) emit(`${text6(p[i])} ${text6(p[i + 1])} ${text6(p[i + 2])}\n`);
  for (let i = 0; i < t.length; i += 3) emit(`3 ${t[i]} ${t[i + 1]} ${t[i + 2]}\n`);
}

function binaryPly(mesh: Sphere): Uint8Array {
  const header = Buffer.from(plyHeader('binary_little_endian', mesh), 'latin1');
  const p = mesh.positions, t = mesh.indices, faces = t.length / 3;
  const out = new Uint8Array(header.length + 4 * p.length + 13 * faces);
  out.set(header);
  const view = new DataView(out.buffer);
  let at = header.length;
  for (let i = 0; i < p.length; i++, at += 4) view.setFloat32(at, p[i], true);
  for (let f = 0; f < faces; f++) {
    out[at++] = 3;
    for (let c = 0; c < 3; c++, at += 4) view.setInt32(at, t[3 * f + c], true);
  }
  return out;
}

function binaryStl(mesh: Sphere): Uint8Array {
  const p = mesh.positions, t = mesh.indices, faces = t.length / 3;
  const out = new Uint8Array(84 + 50 * faces);
  const view = new DataView(out.buffer);
  view.setUint32(80, faces, true);
  for (let f = 0; f < faces; f++) {
    const base = 84 + 50 * f + 12; // normal left 0: ffd recomputes moved facets' normals
    for (let c = 0; c < 3; c++) for (let a = 0; a < 3; a++) view.setFloat32(base + 12 * c + 4 * a, p[3 * t[3 * f + c] + a], true);
  }
  return out;
}

async function glb(mesh: Sphere): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(mesh.positions).setBuffer(buffer);
  const indices = doc.createAccessor().setType('SCALAR').setArray(mesh.indices).setBuffer(buffer);
  const prim = doc.createPrimitive().setAttribute('POSITION', position).setIndices(indices);
  const node = doc.createNode('sphere').setMesh(doc.createMesh('sphere').addPrimitive(prim));
  doc.createScene('scene').addChild(node);
  return new NodeIO().writeBinary(doc);
}

/** Writes `sphere.<format>` for every format and `L.json` (a fitted 4³ Bernstein lattice, every point moved) into `dir`. */
export async function writeCliMeshes(dir: string, rings: number, segments: number): Promise<Record<CliFormat, string>> {
  const mesh = sphere(rings, segments);
  const paths = Object.fromEntries(CLI_FORMATS.map((f) => [f, join(dir, `sphere.${f}`)])) as Record<CliFormat, string>;
  await writeText(paths.obj, (emit) => objText(mesh, emit));
  await writeText(paths['ascii.ply'], (emit) => asciiPlyText(mesh, emit));
  await writeFile(paths.ply, binaryPly(mesh));
  await writeFile(paths.stl, binaryStl(mesh));
  await writeFile(paths.glb, await glb(mesh));
  const lattice = fitLattice(mesh.positions, { counts: [4, 4, 4] });
  displaceAll(lattice);
  await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
  return paths;
}
