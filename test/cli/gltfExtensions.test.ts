// glTF extensions: what ffd cannot decode is refused by name; KHR_mesh_quantization is supported.
import { Document, NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS, KHRMeshQuantization } from '@gltf-transform/extensions';
import { readdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { gltfJson, triangleBin, writeGltf } from './gltfFixture.js';
import { runCli, withTempDir } from './cliHarness.js';

/** A 2×2×2 lattice over [-10, 40]^3 whose last corner is pulled out: everything inside moves. */
const PULL = JSON.stringify({
  format: 'latticework/lattice', version: 1, origin: [-10, -10, -10], axes: [[50, 0, 0], [0, 50, 0], [0, 0, 50]],
  counts: [2, 2, 2], basis: 'bernstein', outside: 'keep',
  points: [[-10, -10, -10], [-10, -10, 40], [-10, 40, -10], [-10, 40, 40], [40, -10, -10], [40, -10, 40], [40, 40, -10], [60, 60, 60]],
});

describe('glTF extensions', () => {
  for (const [name, required] of [['KHR_draco_mesh_compression', true], ['KHR_draco_mesh_compression', false], ['EXT_meshopt_compression', true], ['EXT_meshopt_compression', false]] as const) {
    it(`${name} (${required ? 'required' : 'used'}) is refused by name, nothing written`, () => withTempDir(async (dir) => {
      const json = { ...gltfJson('m.bin'), extensionsUsed: [name], ...(required ? { extensionsRequired: [name] } : {}) };
      const input = await writeGltf(dir, 'm.gltf', json, { 'm.bin': triangleBin() });
      await writeFile(join(dir, 'L.json'), PULL);
      for (const command of [['deform', '-l', join(dir, 'L.json'), input, '-o', join(dir, 'o.glb')], ['fit', input, '-o', join(dir, 'f.json')]]) {
        const run = await runCli(command);
        expect(run.code).toBe(1);
        expect(run.stderr).toBe(`ffd: ${input}: uses the glTF extension ${name} (${name.startsWith('KHR') ? 'Draco-compressed meshes' : 'meshopt-compressed buffers'}), which ffd cannot decode; export the file without it\n`);
      }
      expect((await readdir(dir)).sort()).toEqual(['L.json', 'm.bin', 'm.gltf']);
    }));
  }

  it('KHR_mesh_quantization: int16 positions are deformed through the node scale, re-quantized to int16, and the extension is kept', () => withTempDir(async (dir) => {
    const doc = new Document();
    doc.createExtension(KHRMeshQuantization).setRequired(true);
    const buffer = doc.createBuffer();
    const position = doc.createAccessor('q').setType('VEC3').setBuffer(buffer)
      .setArray(new Int16Array([0, 0, 0, 1000, 0, 0, 0, 1000, 0, 0, 0, 1000]));
    const mesh = doc.createMesh('m').addPrimitive(doc.createPrimitive().setAttribute('POSITION', position));
    doc.createScene().addChild(doc.createNode('n').setScale([0.01, 0.01, 0.01]).setMesh(mesh));
    const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);
    await io.write(join(dir, 'q.glb'), doc);
    await writeFile(join(dir, 'L.json'), PULL);
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'q.glb'), '-o', join(dir, 'out.glb')]);
    expect(run.stderr).toBe('');
    expect(run.code).toBe(0);
    const out = await io.read(join(dir, 'out.glb'));
    expect(out.getRoot().listExtensionsUsed().map((e) => e.extensionName)).toContain('KHR_mesh_quantization');
    const moved = out.getRoot().listAccessors()[0];
    expect(moved.getArray()).toBeInstanceOf(Int16Array);
    // World (0,0,0) sits at s=t=u=0.2 and moves by 0.2³·(20,20,20) = 0.16 = 16 int16 units;
    // (10,0,0) at (0.4,0.2,0.2) by 0.32: trilinear, rounded to the int16 grid.
    expect(Array.from(moved.getArray()!)).toEqual([16, 16, 16, 1032, 32, 32, 32, 1032, 32, 32, 32, 1032]);
    const fit = await runCli(['fit', join(dir, 'q.glb'), '-o', join(dir, 'fit.json')]);
    expect(fit.code).toBe(0);
  }));
});
