import { Document, NodeIO } from '@gltf-transform/core';
import { readdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { Lattice, parseLattice, stringifyLattice, type Vec3 } from '../../src/core/index.js';
import { parseObj } from '../../src/io/obj.js';
import { parsePly } from '../../src/io/ply.js';
import { parseStl } from '../../src/io/stl.js';
import { runCli, withTempDir } from './cliHarness.js';

const OBJ = [
  '# a bent tetrahedron',
  'o tet',
  'v 0 0 0',
  'v 1 0 0 0.5 0.5 0.5',
  'v 0 1 0',
  'v 0.25 0.25 1',
  'vn 0 0 -1',
  'vn 0.57735 0.57735 0.57735',
  'vn 1 0 0',
  'f 1//1 3//1 2//1',
  'f 2//2 3//2 4//2',
  '',
].join('\n');

const PLY = ['ply', 'format binary_big_endian 1.0', 'comment kept', 'element vertex 3',
  'property double x', 'property float y', 'property double z', 'property uchar alpha', 'end_header', ''].join('\n');

function plyBytes(): Uint8Array {
  const head = new TextEncoder().encode(PLY);
  const body = new DataView(new ArrayBuffer(3 * 21));
  [[0.1, 0.2, 0.3], [0.9, 0.1, 0.5], [0.4, 0.8, 0.7]].forEach((p, i) => {
    body.setFloat64(21 * i, p[0]); body.setFloat32(21 * i + 8, p[1]); body.setFloat64(21 * i + 12, p[2]); body.setUint8(21 * i + 20, 200 + i);
  });
  const out = new Uint8Array(head.length + body.byteLength);
  out.set(head); out.set(new Uint8Array(body.buffer), head.length);
  return out;
}

/** Fits a lattice to `mesh` with the CLI, moves one inner-ish control point, saves it as L.json. */
async function movedLattice(dir: string, mesh: string): Promise<Lattice> {
  const fit = await runCli(['fit', join(dir, mesh), '--counts', '3,3,3', '--out', join(dir, 'rest.json')]);
  expect(fit.code).toBe(0);
  const lattice = parseLattice(await readFile(join(dir, 'rest.json'), 'utf8'));
  const index = lattice.index(1, 1, 2);
  const p = lattice.getPoint(index);
  lattice.setPoint(index, [p[0] + 0.3, p[1] - 0.2, p[2] + 0.5]);
  await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
  return lattice;
}

function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tolerance: number): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) expect(Math.abs(actual[i] - expected[i])).toBeLessThanOrEqual(tolerance);
}

const vertex = (p: ArrayLike<number>, v: number): Vec3 => [p[3 * v], p[3 * v + 1], p[3 * v + 2]];

describe('ffd deform', () => {
  it('with a rest (identity) lattice leaves positions and the rest of the file unchanged', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    expect((await runCli(['fit', join(dir, 'tet.obj'), '--out', join(dir, 'rest.json')])).code).toBe(0);
    const run = await runCli(['deform', '--lattice', join(dir, 'rest.json'), join(dir, 'tet.obj'), '--out', join(dir, 'out.obj')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    const out = await readFile(join(dir, 'out.obj'), 'latin1');
    expect(out).toBe(OBJ); // normals included: nothing moved, nothing is rewritten
    expectClose(parseObj(out).positions, parseObj(OBJ).positions, 1e-12);
    expectClose(parseObj(out).normals!, parseObj(OBJ).normals!, 1e-12);
    const notCoordinates = (text: string) => text.split('\n').filter((l) => !/^v[n ]/.test(l));
    expect(notCoordinates(out)).toEqual(notCoordinates(OBJ));
    expect(out).toMatch(/^v \S+ \S+ \S+ 0\.5 0\.5 0\.5$/m);
  }));

  it('moves every OBJ vertex to lattice.evaluate and deforms normals with the Jacobian', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    const lattice = await movedLattice(dir, 'tet.obj');
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'tet.obj'), '-o', join(dir, 'out.obj')]);
    expect(run.code).toBe(0);
    const rest = parseObj(OBJ), out = parseObj(await readFile(join(dir, 'out.obj'), 'latin1'));
    for (let v = 0; v < 4; v++) expectClose(vertex(out.positions, v), lattice.evaluate(vertex(rest.positions, v)), 1e-12);
    expect(Math.max(...out.positions.map((x, i) => Math.abs(x - rest.positions[i])))).toBeGreaterThan(0.05); // it really moved
    // Normal 3 is used by no face: unchanged. Normal 1 is used at vertices 1, 3, 2 (one plane).
    expect(Array.from(out.normals!.subarray(6))).toEqual([1, 0, 0]);
    const n = vertex(out.normals!, 1);
    expect(Math.hypot(...n)).toBeCloseTo(Math.hypot(0.57735, 0.57735, 0.57735), 12);
    expect(n).not.toEqual(vertex(rest.normals!, 1));
    // The extra vertex components after xyz survive.
    expect(await readFile(join(dir, 'out.obj'), 'latin1')).toMatch(/^v \S+ \S+ \S+ 0\.5 0\.5 0\.5$/m);
  }));

  it('deforms binary PLY in place in the property types and STL with new facet normals', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'p.ply'), plyBytes());
    const lattice = await movedLattice(dir, 'p.ply');
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'p.ply'), '-o', join(dir, 'p.ply')])).code).toBe(0);
    const rest = parsePly(plyBytes()), out = parsePly(await readFile(join(dir, 'p.ply')));
    for (let v = 0; v < 3; v++) {
      const expected = lattice.evaluate(vertex(rest.positions, v));
      expectClose(vertex(out.positions, v), [expected[0], Math.fround(expected[1]), expected[2]], 1e-12);
    }
    const bytes = await readFile(join(dir, 'p.ply'));
    expect(bytes.length).toBe(plyBytes().length);
    expect(bytes[bytes.length - 1]).toBe(202); // alpha of vertex 3
    expect(await readdir(dir)).toEqual(['L.json', 'p.ply', 'rest.json']); // in-place, no temp files

    // The same three points as the PLY, so they are inside the lattice.
    const stl = 'solid s\nfacet normal 0 0 1\nouter loop\nvertex 0.1 0.2 0.3\nvertex 0.9 0.1 0.5\nvertex 0.4 0.8 0.7\nendloop\nendfacet\nendsolid s\n';
    await writeFile(join(dir, 's.stl'), stl);
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 's.stl'), '-o', join(dir, 'o.stl')])).code).toBe(0);
    const deformed = parseStl(await readFile(join(dir, 'o.stl')));
    expectClose(vertex(deformed.positions, 1), lattice.evaluate([0.9, 0.1, 0.5]), 1e-12);
    expect(await readFile(join(dir, 'o.stl'), 'latin1')).not.toContain('facet normal 0 0 1\n');
  }));

  it('deforms glTF in world space through node transforms, .glb to .glb and to .gltf', () => withTempDir(async (dir) => {
    const doc = new Document();
    const buffer = doc.createBuffer();
    const position = doc.createAccessor('pos').setType('VEC3').setBuffer(buffer)
      .setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]));
    const mesh = doc.createMesh('m').addPrimitive(doc.createPrimitive().setAttribute('POSITION', position)
      .setMaterial(doc.createMaterial('mat').setExtras({ tag: 1 })));
    const node = doc.createNode('n').setMesh(mesh).setTranslation([5, 0, 0]).setScale([2, 1, 1]).setRotation([0, Math.SQRT1_2, 0, Math.SQRT1_2]);
    doc.createScene().addChild(doc.createNode('root').setTranslation([0, 3, 0]).addChild(node));
    const io = new NodeIO();
    await writeFile(join(dir, 'in.glb'), await io.writeBinary(doc));
    const lattice = await movedLattice(dir, 'in.glb');
    const world = parseLattice(await readFile(join(dir, 'rest.json'), 'utf8'));
    expect(world.frame.origin[1]).toBeGreaterThan(2); // fitted around world positions (y ≈ 3)

    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.glb'), '-o', join(dir, 'out.glb')])).code).toBe(0);
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.glb'), '-o', join(dir, 'out.gltf')])).code).toBe(0);
    expect((await readdir(dir)).sort()).toEqual(['L.json', 'in.glb', 'out.bin', 'out.glb', 'out.gltf', 'rest.json']);
    for (const file of ['out.glb', 'out.gltf']) {
      const out = await io.read(join(dir, file));
      const outNode = out.getRoot().listNodes().find((n) => n.getName() === 'n')!;
      const m = outNode.getWorldMatrix();
      const local = out.getRoot().listAccessors()[0].getArray()!;
      const restWorld = [[5, 3, 0], [5, 3, -2], [5, 4, 0], [6, 3, 0]] as Vec3[]; // R_y(90°)·S(2,1,1) then T
      restWorld.forEach((p, v) => {
        const x = local[3 * v], y = local[3 * v + 1], z = local[3 * v + 2];
        const w = [m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13], m[2] * x + m[6] * y + m[10] * z + m[14]];
        expectClose(w, lattice.evaluate(p), 1e-5);
      });
      expect(out.getRoot().listMaterials()[0].getExtras()).toEqual({ tag: 1 });
    }
  }));
});

describe('ffd deform .gltf', () => {
  it('writes its buffer next to the output without touching the input\'s .bin', () => withTempDir(async (dir) => {
    const doc = new Document();
    const buffer = doc.createBuffer().setURI('in.bin');
    const position = doc.createAccessor('pos').setType('VEC3').setBuffer(buffer)
      .setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]));
    doc.createScene().addChild(doc.createNode('n').setMesh(doc.createMesh('m').addPrimitive(doc.createPrimitive().setAttribute('POSITION', position))));
    await new NodeIO().write(join(dir, 'in.gltf'), doc);
    const inBin = await readFile(join(dir, 'in.bin'));
    const lattice = await movedLattice(dir, 'in.gltf');
    expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.gltf'), '-o', join(dir, 'out.gltf')])).code).toBe(0);
    expect(await readFile(join(dir, 'in.bin'))).toEqual(inBin);
    const out = await new NodeIO().read(join(dir, 'out.gltf'));
    expect(out.getRoot().listBuffers()[0].getURI()).toBe('out.bin');
    expectClose(out.getRoot().listAccessors()[0].getArray()!.subarray(9), lattice.evaluate([0, 0, 1]), 1e-6);
  }));
});

describe('ffd deform at the end of float64', () => {
  it('refuses a deformation that overflows, naming the file and the vertex, and writes nothing', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'big.obj'), 'v 0 0 0\nv 1.2e308 0.5 0.5\n');
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1e308, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2], basis: 'linear', outside: 'extend' });
    for (let q = 0; q < lattice.count; q++) { const [x, y, z] = lattice.getPoint(q); lattice.setPoint(q, [x + 0.7e308, y, z]); }
    await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'big.obj'), '-o', join(dir, 'out.obj')]);
    expect(run.code).toBe(1);
    expect(run.stderr.replaceAll(dir + '/', '')).toBe('ffd: big.obj: vertex 2: its deformed position overflows float64 (the control points move it past ±1.8e308)\n');
    expect((await readdir(dir)).sort()).toEqual(['L.json', 'big.obj']);
  }));

  it('deforms control points at ±1.7e308 (their displacements overflow unscaled) to finite numbers', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'm.obj'), 'v -4e307 0.25 0.75\nv 0 0.5 0.5\nvn 0 0 1\nf 1//1 2//1 1//1\n');
    const lattice = new Lattice({ frame: { origin: [-8e307, 0, 0], axes: [[1.6e308, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 2, 2], basis: 'bernstein' });
    for (let q = 0; q < lattice.count; q++) {
      const [i] = lattice.ijk(q), [, y, z] = lattice.getPoint(q);
      if (i !== 1) lattice.setPoint(q, [i === 0 ? 1.7e308 : -1.7e308, y, z]);
    }
    await writeFile(join(dir, 'L.json'), stringifyLattice(lattice));
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'm.obj'), '-o', join(dir, 'out.obj')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    const out = parseObj(await readFile(join(dir, 'out.obj'), 'latin1'));
    expect([...out.positions, ...out.normals!].every(Number.isFinite)).toBe(true);
    expect(out.positions[0]).not.toBe(-4e307);
  }));
});

describe('ffd deform warnings', () => {
  it('prints a warning line for a glTF mesh shared by two nodes and still succeeds', () => withTempDir(async (dir) => {
    const doc = new Document();
    const position = doc.createAccessor().setType('VEC3').setBuffer(doc.createBuffer())
      .setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 1]));
    const mesh = doc.createMesh('shared').addPrimitive(doc.createPrimitive().setAttribute('POSITION', position));
    doc.createScene().addChild(doc.createNode('a').setMesh(mesh)).addChild(doc.createNode('b').setMesh(mesh).setTranslation([3, 0, 0]));
    await writeFile(join(dir, 'in.glb'), await new NodeIO().writeBinary(doc));
    await movedLattice(dir, 'in.glb');
    const run = await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'in.glb'), '-o', join(dir, 'out.glb')]);
    expect(run.code).toBe(0);
    expect(run.stderr.replaceAll(dir + '/', '')).toBe('ffd: warning: in.glb: mesh "shared" is used by 2 nodes: deformed through the transform of the first, node "a"; the others show the same deformed mesh\n');
  }));
});
