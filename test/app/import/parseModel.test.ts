// Which glTF/GLB the import worker parses (the rest stays on the page for its textures and extensions).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { gltfParsesInWorker } from '../../../src/app/import/parseModel.js';

const fixture = (name: string): ArrayBuffer => {
  const b = readFileSync(new URL(`../../fixtures/${name}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};

describe('gltfParsesInWorker', () => {
  it('takes a plain GLB, and leaves textured, morphing or unreadable ones to the page', () => {
    expect(gltfParsesInWorker('glb', fixture('two-meshes.glb'))).toBe(true);
    const gltf = (json: object) => new TextEncoder().encode(JSON.stringify(json)).buffer as ArrayBuffer;
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, meshes: [{ primitives: [{}] }] }))).toBe(true);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, images: [{ uri: 'data:' }] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, meshes: [{ primitives: [{ targets: [{}] }] }] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', gltf({ asset: { version: '2.0' }, extensionsUsed: ['KHR_lights_punctual'] }))).toBe(false);
    expect(gltfParsesInWorker('gltf', new TextEncoder().encode('{ not json').buffer as ArrayBuffer)).toBe(false);
  });
});
