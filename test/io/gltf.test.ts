import { Document, NodeIO, type Accessor } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { gltfMeshDocument, readGltfPositions } from '../../src/io/gltf.js';

const TRIANGLE = [0, 0, 0, 1, 0, 0, 0, 1, 0];
const UP = [0, 0, 1, 0, 0, 1, 0, 0, 1];

/** Parent (translate, rotate 90° about z, scale 2) → child (translate x by 1) → mesh; plus extras. */
function scene(options: { shareMesh?: boolean } = {}): Document {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor('pos').setType('VEC3').setArray(new Float32Array(TRIANGLE)).setBuffer(buffer);
  const normal = doc.createAccessor('nrm').setType('VEC3').setArray(new Float32Array(UP)).setBuffer(buffer);
  const material = doc.createMaterial('red').setBaseColorFactor([1, 0, 0, 1]).setExtras({ keep: 'me' });
  const primitive = doc.createPrimitive().setAttribute('POSITION', position).setAttribute('NORMAL', normal).setMaterial(material);
  // A second primitive sharing the same accessors: they must be deformed once.
  const twin = doc.createPrimitive().setAttribute('POSITION', position).setAttribute('NORMAL', normal);
  const mesh = doc.createMesh('tri').addPrimitive(primitive).addPrimitive(twin);
  const s = Math.SQRT1_2;
  const child = doc.createNode('child').setTranslation([1, 0, 0]).setMesh(mesh);
  const parent = doc.createNode('parent').setTranslation([10, 20, 30]).setRotation([0, 0, s, s]).setScale([2, 2, 2]).addChild(child);
  const sceneNode = doc.createScene('main').addChild(parent);
  if (options.shareMesh) sceneNode.addChild(doc.createNode('other').setMesh(mesh));
  doc.getRoot().setDefaultScene(sceneNode).setExtras({ project: 42 });
  return doc;
}

describe('glTF', () => {
  it('reads positions and normals in world space through the node hierarchy, shared accessors once', () => {
    const doc = gltfMeshDocument(scene());
    // world = T(10,20,30) R90z S2 T(1,0,0): local (x,y,z) → (10 - 2y, 20 + 2(x+1), 30 + 2z)
    expect(Array.from(doc.positions)).toEqual([10, 22, 30, 10, 24, 30, 8, 22, 30]);
    expect(Array.from(doc.normals!, (x) => Math.round(x * 1e12) / 1e12)).toEqual([0, 0, 0.5, 0, 0, 0.5, 0, 0, 0.5]);
    expect(Array.from(doc.normalRefs!.vertex)).toEqual([0, 1, 2]);
    expect(doc.warnings).toEqual([]);
  });

  it('writes world-space changes back in local coordinates and keeps everything else', async () => {
    const source = scene();
    const doc = gltfMeshDocument(source);
    // Move vertex 1 up by 2 in world z (= 1 in local z) and tilt its normal toward world +x.
    doc.positions[5] += 2;
    doc.normals!.set([1, 0, 1], 3);
    doc.apply();
    const io = new NodeIO();
    const reread = await io.readBinary(await io.writeBinary(source));
    const accessor = reread.getRoot().listAccessors().find((a: Accessor) => a.getName() === 'pos')!;
    const stored = Array.from(accessor.getArray() as Float32Array);
    // Float error of the rotation there and back: well under float32 resolution of these values.
    [0, 0, 0, 1, 0, 1, 0, 1, 0].forEach((x, i) => expect(Math.abs(stored[i] - x)).toBeLessThan(1e-6));
    expect(stored.slice(0, 3)).toEqual([0, 0, 0]); // vertices that did not move are bit-exact
    const json = (await io.writeJSON(source)).json;
    expect(json.accessors!.find((a) => a.name === 'pos')!.max![2]).toBeCloseTo(1, 6); // written bounds follow
    const normal = reread.getRoot().listAccessors().find((a: Accessor) => a.getName() === 'nrm')!;
    // World +x is local -y after undoing the 90° rotation; unit length in the file.
    const n = normal.getElement(1, []);
    expect(n[0]).toBeCloseTo(0, 6);
    expect(n[1]).toBeCloseTo(-Math.SQRT1_2, 6);
    expect(n[2]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(normal.getElement(0, [])).toEqual([0, 0, 1]);
    expect(reread.getRoot().listMaterials()[0].getExtras()).toEqual({ keep: 'me' });
    expect(reread.getRoot().listMaterials()[0].getBaseColorFactor()).toEqual([1, 0, 0, 1]);
    expect(reread.getRoot().getExtras()).toEqual({ project: 42 });
    expect(reread.getRoot().listNodes().map((node) => node.getName())).toEqual(['child', 'parent']);
  });

  it('round-trips unchanged accessors bit for bit', () => {
    const source = scene();
    const doc = gltfMeshDocument(source);
    doc.apply();
    expect(Array.from(source.getRoot().listAccessors()[0].getArray()!)).toEqual(TRIANGLE);
  });

  it('warns when a mesh is shown by several nodes, using the first', () => {
    const doc = gltfMeshDocument(scene({ shareMesh: true }));
    expect(doc.warnings.join('\n')).toMatch(/mesh "tri" is used by 2 nodes: deformed through the transform of the first, node "child"/);
    expect(doc.positions[0]).toBe(10);
  });

  it('rejects documents without positions and with NaN positions', () => {
    const empty = new Document();
    empty.createScene('s');
    expect(() => readGltfPositions(empty)).toThrow('glTF has no mesh primitive with a POSITION attribute');
    const bad = new Document();
    const pos = bad.createAccessor('p').setType('VEC3').setArray(new Float32Array([0, 0, 0, NaN, 0, 0]));
    bad.createMesh('m').addPrimitive(bad.createPrimitive().setAttribute('POSITION', pos));
    expect(() => readGltfPositions(bad)).toThrow('POSITION accessor "p": vertex 1 has a non-finite coordinate');
  });
});
