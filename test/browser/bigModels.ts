// Big model files built in the test (nothing large is checked in): a UV sphere as an indexed grid of
// `rings` × `segments` vertices, written as binary PLY, OBJ text and GLB (positions, normals, index).

export interface GridSphere { positions: Float32Array; normals: Float32Array; index: Uint32Array; vertices: number; triangles: number }

/** A sphere of radius 1 as a (rings+1) × segments grid; the seam and poles are not welded (as three's). */
export function gridSphere(rings: number, segments: number): GridSphere {
  const vertices = (rings + 1) * segments;
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  for (let r = 0; r <= rings; r++) {
    const theta = (Math.PI * r) / rings;
    for (let s = 0; s < segments; s++) {
      const phi = (2 * Math.PI * s) / segments;
      const o = 3 * (r * segments + s);
      const x = Math.sin(theta) * Math.cos(phi), y = Math.cos(theta), z = Math.sin(theta) * Math.sin(phi);
      positions[o] = x; positions[o + 1] = y; positions[o + 2] = z;
      normals[o] = x; normals[o + 1] = y; normals[o + 2] = z;
    }
  }
  const triangles = 2 * rings * segments;
  const index = new Uint32Array(3 * triangles);
  let k = 0;
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * segments + s, b = r * segments + ((s + 1) % segments);
      const c = a + segments, d = b + segments;
      // counter-clockwise seen from outside: outward faces, a positive volume
      index[k++] = a; index[k++] = b; index[k++] = c;
      index[k++] = b; index[k++] = d; index[k++] = c;
    }
  }
  return { positions, normals, index, vertices, triangles };
}

/** Binary little-endian PLY: float x y z, faces as `list uchar int`. */
export function binaryPly(g: GridSphere): Buffer {
  const header = Buffer.from(
    'ply\nformat binary_little_endian 1.0\ncomment latticework test sphere\n'
    + `element vertex ${g.vertices}\nproperty float x\nproperty float y\nproperty float z\n`
    + `element face ${g.triangles}\nproperty list uchar int vertex_indices\nend_header\n`, 'latin1');
  const body = Buffer.alloc(12 * g.vertices + 13 * g.triangles);
  for (let i = 0; i < 3 * g.vertices; i++) body.writeFloatLE(g.positions[i], 4 * i);
  let o = 12 * g.vertices;
  for (let t = 0; t < g.triangles; t++) {
    body.writeUInt8(3, o);
    body.writeInt32LE(g.index[3 * t], o + 1);
    body.writeInt32LE(g.index[3 * t + 1], o + 5);
    body.writeInt32LE(g.index[3 * t + 2], o + 9);
    o += 13;
  }
  return Buffer.concat([header, body]);
}

/** OBJ text: `v` lines (6 decimals) and `f` lines, no normals (the importer computes them). */
export function objText(g: GridSphere): Buffer {
  const lines: string[] = ['# latticework test sphere', 'o sphere'];
  for (let i = 0; i < g.vertices; i++) {
    lines.push(`v ${g.positions[3 * i].toFixed(6)} ${g.positions[3 * i + 1].toFixed(6)} ${g.positions[3 * i + 2].toFixed(6)}`);
  }
  for (let t = 0; t < g.triangles; t++) lines.push(`f ${g.index[3 * t] + 1} ${g.index[3 * t + 1] + 1} ${g.index[3 * t + 2] + 1}`);
  return Buffer.from(lines.join('\n') + '\n', 'latin1');
}

/** GLB: one mesh, one primitive (POSITION, NORMAL, uint32 indices), one node, one scene. */
export function glb(g: GridSphere): Buffer {
  const pos = Buffer.from(g.positions.buffer, g.positions.byteOffset, g.positions.byteLength);
  const nor = Buffer.from(g.normals.buffer, g.normals.byteOffset, g.normals.byteLength);
  const idx = Buffer.from(g.index.buffer, g.index.byteOffset, g.index.byteLength);
  const bin = Buffer.concat([pos, nor, idx]);
  const json = {
    asset: { version: '2.0', generator: 'latticework test' },
    scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0, name: 'sphere' }],
    meshes: [{ name: 'sphere', primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: 0 }] }],
    materials: [{ name: 'grey', pbrMetallicRoughness: { baseColorFactor: [0.7, 0.72, 0.75, 1], metallicFactor: 0, roughnessFactor: 0.6 } }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: pos.length, target: 34962 },
      { buffer: 0, byteOffset: pos.length, byteLength: nor.length, target: 34962 },
      { buffer: 0, byteOffset: pos.length + nor.length, byteLength: idx.length, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: g.vertices, type: 'VEC3', min: [-1, -1, -1], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5126, count: g.vertices, type: 'VEC3' },
      { bufferView: 2, componentType: 5125, count: g.index.length, type: 'SCALAR' },
    ],
  };
  let text = Buffer.from(JSON.stringify(json), 'utf8');
  if (text.length % 4) text = Buffer.concat([text, Buffer.alloc(4 - (text.length % 4), 0x20)]);
  const binPadded = bin.length % 4 ? Buffer.concat([bin, Buffer.alloc(4 - (bin.length % 4))]) : bin;
  const header = Buffer.alloc(12);
  const total = 12 + 8 + text.length + 8 + binPadded.length;
  header.writeUInt32LE(0x46546c67, 0); header.writeUInt32LE(2, 4); header.writeUInt32LE(total, 8);
  const jsonHead = Buffer.alloc(8); jsonHead.writeUInt32LE(text.length, 0); jsonHead.writeUInt32LE(0x4e4f534a, 4);
  const binHead = Buffer.alloc(8); binHead.writeUInt32LE(binPadded.length, 0); binHead.writeUInt32LE(0x004e4942, 4);
  return Buffer.concat([header, jsonHead, text, binHead, binPadded]);
}
