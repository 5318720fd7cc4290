import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { subdivideGeometry } from '../../../../src/app/assets/subdivide.js';

const triangles = (g: THREE.BufferGeometry) => (g.index ? g.index.count : g.getAttribute('position').count) / 3;

describe('subdivideGeometry', () => {
  it('level 0 returns an independent clone', () => {
    const source = new THREE.IcosahedronGeometry(1, 1);
    const copy = subdivideGeometry(source, 0);
    expect(copy).not.toBe(source);
    expect(copy.getAttribute('position').array).toEqual(source.getAttribute('position').array);
    expect(copy.getAttribute('position').array).not.toBe(source.getAttribute('position').array);
  });

  it.each([[1], [2], [3]])('level %i multiplies the triangles by 4^level, keeps uv and normals', (level) => {
    const source = new THREE.IcosahedronGeometry(1, 0);
    const result = subdivideGeometry(source, level);
    expect(triangles(result)).toBe(triangles(source) * 4 ** level);
    expect(result.getAttribute('uv')).toBeDefined();
    expect(result.getAttribute('normal').count).toBe(result.getAttribute('position').count);
  });

  it('smooths: an icosahedron moves toward a rounder shape inside its circumsphere', () => {
    const result = subdivideGeometry(new THREE.IcosahedronGeometry(1, 0), 2);
    const p = result.getAttribute('position');
    let max = 0;
    for (let i = 0; i < p.count; i++) max = Math.max(max, Math.hypot(p.getX(i), p.getY(i), p.getZ(i)));
    expect(max).toBeLessThan(1);
  });

  it('does not modify its input', () => {
    const source = new THREE.BoxGeometry(1, 1, 1, 2, 2, 2);
    const before = Array.from(source.getAttribute('position').array);
    subdivideGeometry(source, 1);
    expect(Array.from(source.getAttribute('position').array)).toEqual(before);
  });

  it.each([[-1], [4], [1.5], [Number.NaN]])('rejects level %s', (level) => {
    expect(() => subdivideGeometry(new THREE.BoxGeometry(), level)).toThrow(/integer 0\.\.3/);
  });
});

describe('subdivideGeometry output', () => {
  it('is an indexed mesh: shared vertices are welded, not one per triangle corner', () => {
    const source = new THREE.SphereGeometry(1, 16, 12);
    const result = subdivideGeometry(source, 1);
    expect(result.index).not.toBeNull();
    // a closed-ish triangle mesh has about half as many vertices as triangles
    expect(result.getAttribute('position').count).toBeLessThan(0.75 * triangles(result));
  });
});

describe('subdivideGeometry edge cases', () => {
  it('a geometry without triangles comes back empty, not as a crash', () => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(0), 3));
    const out = subdivideGeometry(g, 2);
    expect(out.getAttribute('position').count).toBe(0);
    expect(out.index!.count).toBe(0);
  });

  it('triangles that collapse onto one welded vertex are dropped, the rest subdivides', () => {
    const g = new THREE.BufferGeometry();
    // one real triangle and one whose two corners coincide
    g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 1, 1, 0, 0, 1, 0]), 3));
    const out = subdivideGeometry(g, 1);
    expect(out.index!.count / 3).toBe(4);
  });

  it('names the bad field: a NaN position', () => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from([0, 0, 0, 1, Number.NaN, 0, 0, 1, 0]), 3));
    expect(() => subdivideGeometry(g, 1)).toThrow(/positions\[4\] is not finite/);
  });
});

describe('subdivideGeometry bounds (computed beside the subdivision, in the worker)', () => {
  it('match three.js computeBoundingBox/Sphere', () => {
    const out = subdivideGeometry(new THREE.TorusKnotGeometry(1, 0.3, 32, 6), 1);
    const check = out.clone();
    check.computeBoundingBox();
    check.computeBoundingSphere();
    expect(out.boundingBox!.min.toArray()).toEqual(check.boundingBox!.min.toArray());
    expect(out.boundingBox!.max.toArray()).toEqual(check.boundingBox!.max.toArray());
    expect(out.boundingSphere!.center.toArray()).toEqual(check.boundingSphere!.center.toArray());
    expect(out.boundingSphere!.radius).toBeCloseTo(check.boundingSphere!.radius, 6);
  });
});

describe('subdivideGeometry size limit', () => {
  it('refuses a level that would exceed the triangle limit, naming both numbers', () => {
    // 2^18 triangles × 4^3 = 2^24 > 2^23
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(3 * 2 ** 18), 1));
    expect(() => subdivideGeometry(g, 3)).toThrow(/level 3 would make 16,777,216 triangles \(at most 8,388,608\)/);
  });
});
