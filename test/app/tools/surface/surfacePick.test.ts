import * as THREE from 'three';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SurfacePicker } from '../../../../src/app/tools/surface/surfacePick.js';
import { snapToGrid, type ModelTriangles } from '../../../../src/app/volume/modelTriangles.js';

function sphere(): ModelTriangles {
  const g = new THREE.SphereGeometry(1, 32, 16);
  const rest = new Float32Array(g.getAttribute('position').array as Float32Array);
  return { rest, index: Uint32Array.from(g.index!.array), vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
}

describe('SurfacePicker', () => {
  it('hits the deformed surface and maps the hit back to the rest surface through the triangle', () => {
    const mesh = sphere();
    // deformed = rest scaled by 2 in x and moved by +3 in z: a rest point r shows at (2 r.x, r.y, r.z + 3)
    const deformed = new Float32Array(mesh.rest.length);
    for (let i = 0; i < deformed.length; i += 3) {
      deformed[i] = 2 * mesh.rest[i]!; deformed[i + 1] = mesh.rest[i + 1]!; deformed[i + 2] = mesh.rest[i + 2]! + 3;
    }
    const picker = new SurfacePicker(mesh, () => deformed);
    fc.assert(fc.property(fc.double({ min: -0.6, max: 0.6, noNaN: true }), fc.double({ min: -0.6, max: 0.6, noNaN: true }), (x, y) => {
      const ray = new THREE.Ray(new THREE.Vector3(2 * x, y, 10), new THREE.Vector3(0, 0, -1));
      const hit = picker.pick(ray);
      expect(hit).not.toBeNull();
      const [dx, dy, dz] = hit!.deformed;
      expect(dx).toBeCloseTo(2 * x, 5);
      expect(dy).toBeCloseTo(y, 5);
      // the rest point maps (by the same affine map, exact on each triangle) to the hit
      const [rx, ry, rz] = hit!.rest;
      expect(2 * rx).toBeCloseTo(dx, 5);
      expect(ry).toBeCloseTo(dy, 5);
      expect(rz + 3).toBeCloseTo(dz, 5);
      expect(rz).toBeGreaterThan(0); // the near (front) side
    }), { numRuns: 50 });
    expect(picker.pick(new THREE.Ray(new THREE.Vector3(5, 5, 10), new THREE.Vector3(0, 0, -1)))).toBeNull();
  });

  it('passes through the triangles of a hidden object to the shown one behind it', () => {
    // two spheres on the z axis, the front one (z = +3) first in the vertex order
    const front = new THREE.SphereGeometry(1, 32, 16).translate(0, 0, 3), back = new THREE.SphereGeometry(1, 32, 16);
    const pf = front.getAttribute('position').array as Float32Array, pb = back.getAttribute('position').array as Float32Array;
    const rest = new Float32Array([...pf, ...pb]);
    const split = pf.length / 3;
    const index = Uint32Array.from([...front.index!.array, ...Array.from(back.index!.array, (v) => v + split)]);
    const mesh: ModelTriangles = { rest, index, vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
    const ray = new THREE.Ray(new THREE.Vector3(0.1, 0.2, 10), new THREE.Vector3(0, 0, -1));
    let frontShown = true;
    const picker = new SurfacePicker(mesh, () => rest, (v) => frontShown || v >= split);
    expect(picker.pick(ray)!.deformed[2]).toBeGreaterThan(3); // the front sphere's near side
    frontShown = false;
    const hit = picker.pick(ray)!;
    expect(hit.deformed[2]).toBeGreaterThan(0);
    expect(hit.deformed[2]).toBeLessThan(1); // the back sphere's near side
    expect(hit).toEqual(new SurfacePicker(mesh, () => rest, (v) => v >= split).pick(ray));
    picker.dispose();
  });

  it('refits only when told the surface moved', () => {
    const mesh = sphere();
    let deformed = new Float32Array(mesh.rest);
    const picker = new SurfacePicker(mesh, () => deformed);
    const ray = new THREE.Ray(new THREE.Vector3(0, 0, 10), new THREE.Vector3(0, 0, -1));
    expect(picker.pick(ray)!.deformed[2]).toBeCloseTo(1, 2);
    deformed = deformed.map((v, i) => (i % 3 === 2 ? v + 1 : v));
    expect(picker.pick(ray)!.deformed[2]).toBeCloseTo(1, 2); // not told: the old surface
    picker.stale();
    expect(picker.pick(ray)!.deformed[2]).toBeCloseTo(2, 2);
    picker.dispose();
  });

  it('verticesNear finds exactly the vertices a brute-force scan of the deformed positions finds, once each', () => {
    const mesh = sphere();
    const used = new Set(mesh.index); // the sphere's pole rows leave some vertices in no triangle: never painted
    const deformed = mesh.rest.map((v, i) => (i % 3 === 0 ? 2 * v : v));
    const picker = new SurfacePicker(mesh, () => deformed);
    fc.assert(fc.property(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: 0.01, max: 1.5, noNaN: true }), (x, y, r) => {
        const c = new THREE.Vector3(x, y, 0.5);
        const got = new Map<number, number>();
        picker.verticesNear(c, r, (v, d) => { expect(got.has(v)).toBe(false); got.set(v, d); });
        const want = new Map<number, number>();
        for (let v = 0; v < mesh.vertexCount; v++) {
          const d = Math.hypot(deformed[3 * v]! - c.x, deformed[3 * v + 1]! - c.y, deformed[3 * v + 2]! - c.z);
          if (d <= r && used.has(v)) want.set(v, d);
        }
        expect([...got.keys()].sort((a, b) => a - b)).toEqual([...want.keys()].sort((a, b) => a - b));
        for (const [v, d] of want) expect(got.get(v)).toBeCloseTo(d, 5);
      }), { numRuns: 60 });
    picker.dispose();
  });

  it('verticesNear leaves out the vertices of hidden objects (the weight brush paints only what is shown)', () => {
    // two overlapping spheres: every vertex of the first is within the query, shown or hidden
    const a = new THREE.SphereGeometry(1, 16, 8), b = new THREE.SphereGeometry(1, 16, 8).translate(0.5, 0, 0);
    const pa = a.getAttribute('position').array as Float32Array, pb = b.getAttribute('position').array as Float32Array;
    const rest = new Float32Array([...pa, ...pb]);
    const split = pa.length / 3;
    const index = Uint32Array.from([...a.index!.array, ...Array.from(b.index!.array, (v) => v + split)]);
    const mesh: ModelTriangles = { rest, index, vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
    let firstShown = true;
    const picker = new SurfacePicker(mesh, () => rest, (v) => firstShown || v >= split);
    const near = () => { const got: number[] = []; picker.verticesNear(new THREE.Vector3(0.25, 0, 0), 3, (v) => got.push(v)); return got; };
    expect(near().some((v) => v < split)).toBe(true);
    firstShown = false;
    const got = near();
    expect(got.filter((v) => v < split)).toEqual([]);
    expect(new Set(got)).toEqual(new Set(Array.from(new Set(index)).filter((v) => v >= split)));
    picker.dispose();
  });
});
