import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, type Vec3 } from '../../src/core/index.js';
import { ObjectDeformer } from '../../src/three/ObjectDeformer.js';
import { EvaluationPointsHelper } from '../../src/three/EvaluationPointsHelper.js';
import { LatticeHelper, latticeEdges } from '../../src/three/LatticeHelper.js';
import { volumeColor } from '../../src/three/volumeColors.js';
import { moveControlPoints } from '../../src/app/shared/latticeEdits.js';

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-5): void {
  expect(a.length).toBe(b.length);
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  expect(worst).toBeLessThan(tol);
}

function expected(deformer: ObjectDeformer, evaluate: (p: Vec3) => Vec3): number[] {
  const out: number[] = [];
  for (const arr of deformer.restPositionArrays()) for (let i = 0; i < arr.length; i += 3) out.push(...evaluate([arr[i]!, arr[i + 1]!, arr[i + 2]!]));
  return out;
}

describe('ObjectDeformer', () => {
  it('writes the core evaluation straight into a BufferGeometry position attribute', () => {
    const geometry = new THREE.SphereGeometry(1, 16, 12);
    const mesh = new THREE.Mesh(geometry);
    const root = new THREE.Group();
    root.add(mesh);
    const d = new ObjectDeformer(root);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 4, 4] });
    d.bind(lattice);
    const posArray = geometry.getAttribute('position').array;
    d.deform(lattice, true);
    expectClose(d.deformedPositionsInRoot(), d.restPositionsInRoot());
    moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(1, 2, 1)], [0.4, 0.3, -0.2]);
    const r = d.deform(lattice);
    expect(r.changed).toBe(2);
    expect(geometry.getAttribute('position').array).toBe(posArray); // same buffer, no reallocation
    expectClose(d.deformedPositionsInRoot(), expected(d, (p) => lattice.evaluate(p)));
    // normals stay unit length
    const n = geometry.getAttribute('normal');
    for (let i = 0; i < n.count; i += 17) expect(Math.hypot(n.getX(i), n.getY(i), n.getZ(i))).toBeCloseTo(1, 5);
  });

  it('deformedBoundsInRoot is the min/max of deformedPositionsInRoot, through a transformed child, on both backends', async () => {
    const { GpuDeformBackend } = await import('../../src/three/backends/gpu/GpuDeformBackend.js');
    for (const backend of [undefined, new GpuDeformBackend()]) {
      const root = new THREE.Group();
      const mesh = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 48, 8));
      mesh.position.set(0.5, -0.25, 0.1);
      mesh.rotation.set(0.3, 0.7, -0.2);
      mesh.scale.set(1.5, 0.5, 1);
      root.add(mesh);
      root.updateMatrixWorld(true);
      const d = new ObjectDeformer(root, backend);
      const lattice = fitLattice(d.restPositionsInRoot(), { counts: [4, 4, 4] });
      d.bind(lattice);
      d.deform(lattice, true);
      moveControlPoints(lattice, [lattice.index(0, 0, 0), lattice.index(3, 1, 2)], [0.1, -0.8, 0.3]);
      d.deform(lattice);
      const p = d.deformedPositionsInRoot();
      const want = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      for (let i = 0; i < p.length; i += 3) {
        for (let a = 0; a < 3; a++) {
          want[a] = Math.min(want[a]!, p[i + a]!);
          want[3 + a] = Math.max(want[3 + a]!, p[i + a]!);
        }
      }
      // deformedPositionsInRoot rounds each coordinate to float32 once more
      expectClose(d.deformedBoundsInRoot(), want, 1e-6);
    }
  });

  it('update(changed) gives what deform() gives without diffing; an empty list does nothing', () => {
    const make = () => {
      const root = new THREE.Group();
      const mesh = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 48, 8));
      mesh.position.set(0.5, 0, 0); // not the identity: exercises the write-back into local space
      root.add(mesh);
      return { root, d: new ObjectDeformer(root) };
    };
    const a = make();
    const b = make();
    const lattice = fitLattice(a.d.restPositionsInRoot(), { counts: [4, 4, 4], basis: ['bspline', 'bspline', 'bspline'] });
    const other = lattice.clone();
    a.d.bind(lattice);
    b.d.bind(other);
    a.d.deform(lattice, true);
    b.d.deform(other, true);
    const moved = moveControlPoints(lattice, [lattice.index(3, 3, 3), lattice.index(1, 2, 1)], [0.4, 0.3, -0.2]);
    moveControlPoints(other, [other.index(3, 3, 3), other.index(1, 2, 1)], [0.4, 0.3, -0.2]);
    const r = a.d.update(lattice, moved);
    expect(r.changed).toBe(2);
    expect(b.d.deform(other).changed).toBe(2); // sync diffs every control point to find the same two
    expectClose(a.d.deformedPositionsInRoot(), expected(a.d, (p) => lattice.evaluate(p)));
    expectClose(a.d.deformedPositionsInRoot(), b.d.deformedPositionsInRoot(), 1e-6);
    expect(a.d.update(lattice, []).changed).toBe(0);
  });

  it('handles a multi-mesh group with transforms: one lattice in root space, positions written back in local space', () => {
    const root = new THREE.Group();
    root.position.set(10, 0, 0); // the root's own transform must not matter
    const a = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1, 3, 3, 3));
    a.position.set(1, 0, 0);
    a.rotation.set(0.3, 0.5, 0);
    const parent = new THREE.Group();
    parent.scale.set(2, 1, 1);
    parent.position.set(0, 1, 0);
    const b = new THREE.Mesh(new THREE.TorusGeometry(0.5, 0.2, 8, 16));
    b.position.set(-1, 0, 0.5);
    parent.add(b);
    const shared = new THREE.Mesh(a.geometry); // shares a's geometry: must be cloned, not deformed twice
    shared.position.set(0, -1, 0);
    root.add(a, parent, shared);
    const d = new ObjectDeformer(root);
    expect(d.meshCount).toBe(3);
    expect(shared.geometry).not.toBe(a.geometry);
    // rest in root space equals the mesh's local vertex through its matrices relative to root
    root.updateMatrixWorld(true);
    const rel = new THREE.Matrix4().copy(root.matrixWorld).invert().multiply(b.matrixWorld);
    const v = new THREE.Vector3().fromBufferAttribute(b.geometry.getAttribute('position') as THREE.BufferAttribute, 5).applyMatrix4(rel);
    const restB = d.restPositionArrays()[1]!;
    expect(restB[15]).toBeCloseTo(v.x, 5);
    expect(restB[16]).toBeCloseTo(v.y, 5);
    expect(restB[17]).toBeCloseTo(v.z, 5);

    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 4, 3] });
    d.bind(lattice);
    d.deform(lattice, true);
    moveControlPoints(lattice, [0, 7, 20, 35], [0.3, -0.4, 0.25]);
    d.deform(lattice);
    expectClose(d.deformedPositionsInRoot(), expected(d, (p) => lattice.evaluate(p)), 1e-4);
    // the local attribute, taken through the mesh's matrices, is the deformed root-space point
    const local = new THREE.Vector3().fromBufferAttribute(b.geometry.getAttribute('position') as THREE.BufferAttribute, 5).applyMatrix4(rel);
    const e = lattice.evaluate([restB[15]!, restB[16]!, restB[17]!]);
    expect(local.x).toBeCloseTo(e[0], 4);
    expect(local.y).toBeCloseTo(e[1], 4);
    expect(local.z).toBeCloseTo(e[2], 4);
  });

  it('writes det J colours: white at rest, orange where volume grows, red where it folds', () => {
    const geometry = new THREE.BoxGeometry(1, 1, 1, 4, 4, 4);
    const root = new THREE.Group();
    root.add(new THREE.Mesh(geometry));
    const d = new ObjectDeformer(root);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [2, 2, 2], basis: 'linear' });
    d.bind(lattice);
    d.setVolumeColors(true);
    d.deform(lattice, true);
    const col = geometry.getAttribute('color');
    expect(col.getX(0)).toBeCloseTo(1, 5);
    expect(col.getZ(0)).toBeCloseTo(1, 5);
    // stretch the whole lattice 2x in x: det J = 2 everywhere -> orange
    for (let i = 0; i < lattice.count; i++) {
      const p = lattice.getPoint(i);
      lattice.setPoint(i, [p[0] * 2, p[1], p[2]]);
    }
    d.deform(lattice);
    expect(col.getX(0)).toBeCloseTo(1, 5);
    expect(col.getZ(0)).toBeLessThan(0.2);
    const out = [0, 0, 0];
    volumeColor(-0.5, out);
    expect(out).toEqual([0.9, 0, 0]);
    volumeColor(0.5, out);
    expect(out[2]).toBeCloseTo(1, 5);
    expect(out[0]).toBeLessThan(0.3);
  });
});

describe('helpers', () => {
  it('LatticeHelper draws every edge once and follows the points', () => {
    expect(latticeEdges([2, 2, 2]).length / 2).toBe(12);
    expect(latticeEdges([4, 4, 4]).length / 2).toBe(3 * 4 * 4 * 3);
    const lattice = fitLattice([0, 0, 0, 1, 1, 1], { counts: [3, 3, 3] });
    const h = new LatticeHelper();
    h.update(lattice);
    lattice.setPoint(4, [9, 9, 9]);
    h.update(lattice);
    const pos = h.points.geometry.getAttribute('position');
    expect([pos.getX(4), pos.getY(4), pos.getZ(4)]).toEqual([9, 9, 9]);
    h.setHighlight([4], 2);
    const col = h.points.geometry.getAttribute('color');
    expect(col.getX(4)).not.toBe(col.getX(0));
    h.dispose();
  });

  it('EvaluationPointsHelper evaluates a (spans+1)^3 grid through the lattice', () => {
    const lattice = fitLattice([0, 0, 0, 1, 1, 1], { counts: [4, 4, 4] });
    const h = new EvaluationPointsHelper(4);
    h.update(lattice);
    expect(h.geometry.getAttribute('position').count).toBe(125);
    moveControlPoints(lattice, [21], [0.2, 0.1, 0]);
    h.update(lattice);
    const pos = h.geometry.getAttribute('position');
    // grid point (2,2,2) is the frame centre in (s,t,u) = (0.5, 0.5, 0.5)
    const n = (2 * 5 + 2) * 5 + 2;
    const e = lattice.evaluateLocal([0.5, 0.5, 0.5]);
    expect(pos.getX(n)).toBeCloseTo(e[0], 5);
    expect(pos.getY(n)).toBeCloseTo(e[1], 5);
    expect(pos.getZ(n)).toBeCloseTo(e[2], 5);
    h.spans = 16;
    h.update(lattice);
    expect(h.geometry.getAttribute('position').count).toBe(17 ** 3);
    h.dispose();
  });
});

describe('ObjectDeformer volume colours', () => {
  it('show det J colours without losing the model\'s own vertex colours (kept for export and when turned off)', async () => {
    const geometry = new THREE.SphereGeometry(1, 12, 8);
    const own = new THREE.BufferAttribute(new Float32Array(3 * geometry.getAttribute('position').count).fill(0.25), 3);
    geometry.setAttribute('color', own);
    const root = new THREE.Group();
    root.add(new THREE.Mesh(geometry));
    const d = new ObjectDeformer(root);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 3, 3] });
    d.bind(lattice);
    d.setVolumeColors(true, 0.5);
    moveControlPoints(lattice, [lattice.index(2, 2, 2)], [0.5, 0.5, 0.5]);
    d.deform(lattice, true);
    const shown = geometry.getAttribute('color');
    expect(shown).not.toBe(own);
    expect(Array.from(shown.array as Float32Array).some((c) => Math.abs(c - 0.25) > 0.05)).toBe(true);
    const during = await d.withExportGeometry(async () => geometry.getAttribute('color'));
    expect(during).toBe(own);
    expect(geometry.getAttribute('color')).toBe(shown); // back to the volume colours after the export
    d.setVolumeColors(false);
    expect(geometry.getAttribute('color')).toBe(own);
    expect(Array.from(own.array as Float32Array).every((c) => c === 0.25)).toBe(true);
  });

  it('a model without colours has none again when volume colours are turned off', () => {
    const geometry = new THREE.BoxGeometry(1, 1, 1, 2, 2, 2);
    const root = new THREE.Group();
    root.add(new THREE.Mesh(geometry));
    const d = new ObjectDeformer(root);
    const lattice = fitLattice(d.restPositionsInRoot(), { counts: [3, 3, 3] });
    d.bind(lattice);
    d.setVolumeColors(true);
    d.deform(lattice, true);
    expect(geometry.getAttribute('color')).toBeDefined();
    d.setVolumeColors(false);
    expect(geometry.getAttribute('color')).toBeUndefined();
  });
});
