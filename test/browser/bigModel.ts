// A big imported model for the responsiveness tests: a binary PLY height field of n×n vertices.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/** Binary little-endian PLY: n×n vertices (x, y, z floats), 2(n−1)² triangles. */
export function gridPly(n: number): Buffer {
  const verts = n * n, faces = 2 * (n - 1) * (n - 1);
  const header = Buffer.from(`ply\nformat binary_little_endian 1.0\nelement vertex ${verts}\nproperty float x\nproperty float y\n`
    + `property float z\nelement face ${faces}\nproperty list uchar int vertex_indices\nend_header\n`, 'latin1');
  const body = Buffer.alloc(verts * 12 + faces * 13);
  let o = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const x = i / (n - 1) - 0.5, y = j / (n - 1) - 0.5;
      body.writeFloatLE(x, o); body.writeFloatLE(y, o + 4); body.writeFloatLE(0.2 * Math.sin(6 * x) * Math.cos(5 * y), o + 8);
      o += 12;
    }
  }
  for (let j = 0; j < n - 1; j++) {
    for (let i = 0; i < n - 1; i++) {
      const a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      for (const [p, q, r] of [[a, b, d], [a, d, c]] as const) {
        body.writeUInt8(3, o); body.writeInt32LE(p, o + 1); body.writeInt32LE(q, o + 5); body.writeInt32LE(r, o + 9);
        o += 13;
      }
    }
  }
  return Buffer.concat([header, body]);
}

/** Writes gridPly(n) to a fresh temporary folder and returns its path. */
export function writeGridPly(n: number, name = 'big-grid.ply'): string {
  const path = join(mkdtempSync(join(tmpdir(), 'lw-big-')), name);
  writeFileSync(path, gridPly(n));
  return path;
}
