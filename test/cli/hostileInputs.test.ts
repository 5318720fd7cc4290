// Hostile inputs through the CLI: one line naming the file, exit 1, never "internal error".
import { writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { runCli, withTempDir } from './cliHarness.js';
import { LATTICE } from './gltfFixture.js';

const CASES: [string, string | Uint8Array, RegExp][] = [
  ['junk.ply', 'ply\nformat ascii 1.0\nelement junk 100000000000000\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n',
    /element junk declares 100000000000000 records but has no properties/],
  ['huge.ply', 'ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n',
    /PLY body is too short: element vertex declares 2147483648 records/],
  ['bad.gltf', JSON.stringify({ asset: { version: '2.0' }, buffers: [{ uri: 'data:application/octet-stream;base64,AAAA', byteLength: 3 }],
    bufferViews: [{ buffer: 0, byteLength: 3 }], accessors: [{ bufferView: 0, componentType: 5126, count: 1e9, type: 'VEC3' }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }] }), /accessors\[0\]: 1000000000 elements need/],
  ['draco.gltf', JSON.stringify({ asset: { version: '2.0' }, extensionsUsed: ['KHR_draco_mesh_compression'], extensionsRequired: ['KHR_draco_mesh_compression'],
    meshes: [{ primitives: [{ attributes: {}, extensions: { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: 0 } } } }] }] }),
  /uses the glTF extension KHR_draco_mesh_compression/],
  ['notjson.gltf', '{"asset": ', /glTF is not valid JSON/],
];

describe('hostile inputs through ffd', () => {
  for (const [name, content, message] of CASES) {
    it(`${name}: exit 1 with one line naming the file`, () => withTempDir(async (dir) => {
      const file = join(dir, name);
      await writeFile(file, content);
      await writeFile(join(dir, 'L.json'), LATTICE);
      for (const args of [['fit', file, '-o', join(dir, 'f.json')], ['deform', '-l', join(dir, 'L.json'), file, '-o', join(dir, `out-${name}`)]]) {
        const run = await runCli(args);
        expect(run.code).toBe(1);
        expect(run.stderr).toMatch(new RegExp(`^ffd: ${file.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')}: `));
        expect(run.stderr).toMatch(message);
        expect(run.stderr).not.toContain('internal error');
        expect(run.stderr.trim().split('\n')).toHaveLength(1);
      }
    }));
  }
});
