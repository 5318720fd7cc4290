// .gltf/.glb references never reach outside the model's folder, and .gltf output never replaces
// a file that is not its own.
import { NodeIO } from '@gltf-transform/core';
import { mkdir, readdir, readFile, symlink, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { gltfJson, LATTICE, OTHER_PNG, PNG, triangleBin, writeGltf } from './gltfFixture.js';
import { runCli, withTempDir } from './cliHarness.js';

async function deform(dir: string, input: string, out: string): Promise<{ code: number; stderr: string }> {
  await writeFile(join(dir, 'L.json'), LATTICE);
  return runCli(['deform', '-l', join(dir, 'L.json'), input, '-o', out]);
}

async function listing(dir: string): Promise<string[]> {
  return (await readdir(dir, { recursive: true })).map(String).sort();
}

const HOSTILE_URIS = [
  '../victim.txt', '../../victim.txt', 'sub/../../victim.txt', '/etc/passwd', 'C:/victim.txt', 'c:victim.txt',
  '..%2fvictim.txt', '%2e%2e/victim.txt', '%2E%2E%2Fvictim.txt', '..\\victim.txt', 'sub\\..\\..\\victim.txt',
  'file:///etc/passwd', '%2fetc%2fpasswd', 'a%00b.png', '%zz.png',
];

describe('glTF references stay inside the folder', () => {
  for (const uri of HOSTILE_URIS) {
    it(`refuses image URI ${JSON.stringify(uri)} for .gltf and .glb output, writing nothing`, () => withTempDir(async (dir) => {
      await mkdir(join(dir, 'pkg', 'models'), { recursive: true });
      await mkdir(join(dir, 'work'));
      await writeFile(join(dir, 'victim.txt'), 'precious');
      const input = await writeGltf(join(dir, 'pkg', 'models'), 'm.gltf', gltfJson('m.bin', uri), { 'm.bin': triangleBin() });
      for (const out of ['o.gltf', 'o.glb']) {
        const run = await deform(dir, input, join(dir, 'work', out));
        expect(run.code).toBe(1);
        expect(run.stderr).toContain(input);
        expect(run.stderr).toContain(`images[0].uri "${uri}"`);
      }
      expect(await readdir(join(dir, 'work'))).toEqual([]);
      expect(await readFile(join(dir, 'victim.txt'), 'utf8')).toBe('precious');
    }));
  }

  it('refuses a buffer URI that leaves the folder, and a link inside the folder that points out of it', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'outside.bin'), triangleBin());
    const input = await writeGltf(join(dir, 'm'), 'm.gltf', gltfJson('../outside.bin'));
    const run = await deform(dir, input, join(dir, 'o.glb'));
    expect(run.code).toBe(1);
    expect(run.stderr).toContain('buffers[0].uri "../outside.bin"');
    await symlink(join(dir, 'outside.bin'), join(dir, 'm', 'link.bin'));
    const linked = await writeGltf(join(dir, 'm'), 'l.gltf', gltfJson('link.bin'));
    const viaLink = await deform(dir, linked, join(dir, 'o.glb'));
    expect(viaLink.code).toBe(1);
    expect(viaLink.stderr).toMatch(/link\.bin.*outside the glTF's folder/);
    expect((await readdir(dir)).filter((f) => f.startsWith('o.'))).toEqual([]);
  }));

  it('a .glb never embeds a file named by an absolute image URI', () => withTempDir(async (dir) => {
    const input = await writeGltf(dir, 'm.gltf', gltfJson('m.bin', '/etc/passwd'), { 'm.bin': triangleBin() });
    const run = await deform(dir, input, join(dir, 'o.glb'));
    expect(run.code).toBe(1);
    expect(await readdir(dir)).not.toContain('o.glb');
  }));
});

describe('.gltf output replaces only its own files', () => {
  it("never overwrites the input's .bin under another output name (a.gltf uses b.bin, OUT is b.gltf)", () => withTempDir(async (dir) => {
    const input = await writeGltf(dir, 'a.gltf', gltfJson('b.bin'), { 'b.bin': triangleBin() });
    expect((await deform(dir, input, join(dir, 'b.gltf'))).code).toBe(0);
    expect(new Uint8Array(await readFile(join(dir, 'b.bin')))).toEqual(triangleBin());
    const out = JSON.parse(await readFile(join(dir, 'b.gltf'), 'utf8'));
    expect(out.buffers[0].uri).not.toBe('b.bin');
    // both models still load
    await new NodeIO().read(join(dir, 'a.gltf'));
    const moved = await new NodeIO().read(join(dir, 'b.gltf'));
    expect(moved.getRoot().listAccessors()[0].getCount()).toBe(3);
  }));

  it('keeps a different existing image, gives colliding names distinct files, and creates texture subfolders', () => withTempDir(async (dir) => {
    const input = await writeGltf(join(dir, 'in'), 'm.gltf', gltfJson('m.bin', 'textures/base.png'), { 'm.bin': triangleBin(), 'textures/base.png': PNG });
    await mkdir(join(dir, 'out', 'textures'), { recursive: true });
    await writeFile(join(dir, 'out', 'textures', 'base.png'), OTHER_PNG);
    expect((await deform(dir, input, join(dir, 'out', 'o.gltf'))).code).toBe(0);
    expect(new Uint8Array(await readFile(join(dir, 'out', 'textures', 'base.png')))).toEqual(OTHER_PNG);
    const json = JSON.parse(await readFile(join(dir, 'out', 'o.gltf'), 'utf8'));
    expect(json.images[0].uri).toBe('textures/base.1.png');
    expect(new Uint8Array(await readFile(join(dir, 'out', 'textures', 'base.1.png')))).toEqual(PNG);

    // a new folder: the subfolder is created and the URI kept
    expect((await deform(dir, input, join(dir, 'fresh', 'o.gltf')).catch(() => ({ code: -1 }))).code).toBe(1); // missing folder
    await mkdir(join(dir, 'fresh'));
    expect((await deform(dir, input, join(dir, 'fresh', 'o.gltf'))).code).toBe(0);
    expect(await listing(join(dir, 'fresh'))).toEqual(['o.bin', 'o.gltf', 'textures', 'textures/base.png']);

    // an image URI equal to the output's buffer name
    const clash = await writeGltf(join(dir, 'clash'), 'm.gltf', gltfJson('m.bin', 'o.bin'), { 'm.bin': triangleBin(), 'o.bin': PNG });
    await mkdir(join(dir, 'clash-out'));
    expect((await deform(dir, clash, join(dir, 'clash-out', 'o.gltf'))).code).toBe(0);
    const clashJson = JSON.parse(await readFile(join(dir, 'clash-out', 'o.gltf'), 'utf8'));
    expect(clashJson.images[0].uri).not.toBe(clashJson.buffers[0].uri);
    const doc = await new NodeIO().read(join(dir, 'clash-out', 'o.gltf'));
    expect(new Uint8Array(doc.getRoot().listTextures()[0].getImage()!)).toEqual(PNG);
  }));

  it('a texture subfolder in the output folder that links outside it is not written through', () => withTempDir(async (dir) => {
    const input = await writeGltf(join(dir, 'in'), 'm.gltf', gltfJson('m.bin', 'textures/base.png'), { 'm.bin': triangleBin(), 'textures/base.png': PNG });
    await mkdir(join(dir, 'elsewhere'));
    await mkdir(join(dir, 'out'));
    await symlink(join(dir, 'elsewhere'), join(dir, 'out', 'textures'));
    const run = await deform(dir, input, join(dir, 'out', 'o.gltf'));
    expect(run.code).toBe(1);
    expect(run.stderr).toContain('textures/base.png: its folder is a link to outside');
    expect(await readdir(join(dir, 'elsewhere'))).toEqual([]);
    expect((await readdir(join(dir, 'out'))).sort()).toEqual(['textures']);
  }));

  it('an output name with a colon gets a buffer name a URI can carry', () => withTempDir(async (dir) => {
    const input = await writeGltf(dir, 'm.gltf', gltfJson('m.bin'), { 'm.bin': triangleBin() });
    const run = await deform(dir, input, join(dir, 'a:b.gltf'));
    expect(run.stderr).toBe('');
    expect(JSON.parse(await readFile(join(dir, 'a:b.gltf'), 'utf8')).buffers[0].uri).toBe('a_b.bin');
    await new NodeIO().read(join(dir, 'a:b.gltf'));
  }));

  it('writing the same output again leaves one .bin (the old one is removed after the new .gltf is in place)', () => withTempDir(async (dir) => {
    const input = await writeGltf(dir, 'm.gltf', gltfJson('m.bin'), { 'm.bin': triangleBin() });
    for (let run = 0; run < 3; run++) expect((await deform(dir, input, join(dir, 'o.gltf'))).code).toBe(0);
    const bins = (await readdir(dir)).filter((f) => f.startsWith('o') && f.endsWith('.bin'));
    expect(bins).toHaveLength(1);
    expect(JSON.parse(await readFile(join(dir, 'o.gltf'), 'utf8')).buffers[0].uri).toBe(bins[0]);
    // deforming a file in place keeps it loadable and leaves one buffer
    for (let run = 0; run < 2; run++) expect((await deform(dir, join(dir, 'o.gltf'), join(dir, 'o.gltf'))).code).toBe(0);
    expect((await readdir(dir)).filter((f) => f.startsWith('o') && f.endsWith('.bin'))).toHaveLength(1);
    await new NodeIO().read(join(dir, 'o.gltf'));
    expect(await readdir(dir)).toContain('m.bin');
  }));
});
