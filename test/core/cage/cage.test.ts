import { describe, expect, it } from 'vitest';
import { flipCage, makeCage, triangulateFaces, validateCage, type Cage } from '../../../src/core/cage/cage.js';
import { boxCage, boxGrid } from '../../../src/core/cage/boxCage.js';
import { signedVolume } from '../../../src/core/index.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';
import { cup, icosphere } from './cages.js';

// the unit cube as 6 quads, outward
const CUBE = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
const QUADS = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];

describe('Cage validation', () => {
  it('accepts closed outward cages: quads fanned into triangles, the icosphere, boxes, the cup', () => {
    const cube = makeCage(CUBE, QUADS);
    expect(cube.triangles.length).toBe(36);
    expect(signedVolume(cube.vertices, cube.triangles)).toBeCloseTo(1, 14);
    for (const cage of [icosphere(2), boxGrid([0, 0, 0], [1, 2, 3], 3), cup()]) expect(() => validateCage(cage)).not.toThrow();
    expect(icosphere(2).triangles.length).toBe(3 * 320);
  });

  it('names the open boundary edge', () => {
    expect(ffdErrorMessage(() => makeCage(CUBE, QUADS.slice(0, 5)))).toMatch(/not closed: edge \d+–\d+ \(face \d+\) is an open boundary edge/);
  });

  it('names a non-manifold edge', () => {
    // two tetrahedra sharing edge 0–1, plus a third face on that edge
    const v = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1];
    const tets = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3], [0, 1, 4], [0, 5, 1]];
    expect(ffdErrorMessage(() => makeCage(v, tets))).toMatch(/not manifold: edge 0–1 is used by \d faces/);
  });

  it('names the face where the orientation flips', () => {
    const faces = QUADS.map((q) => q.slice());
    faces[3].reverse();
    expect(ffdErrorMessage(() => makeCage(CUBE, faces))).toMatch(/not consistently oriented: faces \d+ and \d+ both run edge \d+–\d+ the same way \(at face \d+\)/);
  });

  it('names a degenerate face', () => {
    const v = CUBE.slice();
    v.push(0.5, 0.5, 0); // a vertex on the bottom, making one bottom triangle flat
    const faces = [[0, 3, 2, 1].slice(0, 0), ...QUADS.slice(1)].filter((f) => f.length > 0);
    faces.push([0, 3, 8], [3, 2, 8], [2, 1, 8], [1, 0, 8]);
    expect(() => makeCage(v, faces)).not.toThrow();
    const flat = [...QUADS.slice(1), [0, 3, 2], [0, 2, 1, 1]];
    expect(ffdErrorMessage(() => makeCage(CUBE, flat))).toMatch(/cage face 12 \(vertices 0, 1, 1\) is degenerate/);
  });

  it('refuses fewer than 4 vertices, out-of-range indices and unused vertices', () => {
    expect(ffdErrorMessage(() => makeCage([0, 0, 0, 1, 0, 0, 0, 1, 0], [[0, 1, 2], [0, 2, 1]]))).toBe('a cage needs at least 4 vertices, got 3');
    expect(ffdErrorMessage(() => makeCage(CUBE, [...QUADS.slice(1), [0, 3, 2, 9]]))).toMatch(/cage face \d+ refers to vertex 9, but the cage has 8/);
    expect(ffdErrorMessage(() => makeCage([...CUBE, 5, 5, 5], QUADS))).toBe('cage vertex 8 is in no face');
    expect(ffdErrorMessage(() => triangulateFaces([[0, 1]]))).toMatch(/cage face 0 has 2 vertices/);
  });

  it('offers to flip an inside-out cage, and flipCage turns it outward', () => {
    const inward = makeCageUnchecked(CUBE, QUADS.map((q) => q.slice().reverse()));
    expect(ffdErrorMessage(() => validateCage(inward))).toMatch(/inside out \(signed volume -1 < 0\).*flip it \(flipCage/);
    const flipped = flipCage(inward);
    expect(() => validateCage(flipped)).not.toThrow();
    expect(signedVolume(flipped.vertices, flipped.triangles)).toBeCloseTo(1, 14);
  });
});

describe('boxCage', () => {
  it('encloses every point strictly with the offset, at any resolution', () => {
    const points = [0, 0, 0, 2, 1, -1, 0.5, 3, 0.25];
    for (const resolution of [1, 2, 5]) {
      const cage = boxCage(points, { resolution, offset: 0.5 });
      validateCage(cage);
      expect(cage.triangles.length).toBe(3 * 12 * resolution * resolution);
      const v = cage.vertices;
      const min = [0, 1, 2].map((a) => Math.min(...Array.from(v).filter((_, i) => i % 3 === a)));
      const max = [0, 1, 2].map((a) => Math.max(...Array.from(v).filter((_, i) => i % 3 === a)));
      expect(min).toEqual([-0.5, -0.5, -1.5]);
      expect(max).toEqual([2.5, 3.5, 0.75]);
    }
  });

  it('bounds the resolution and the offset', () => {
    expect(ffdErrorMessage(() => boxCage([0, 0, 0], { resolution: 65 }))).toMatch(/resolution must be an integer from 1 to 64, got 65/);
    expect(ffdErrorMessage(() => boxCage([0, 0, 0], { offset: -1 }))).toMatch(/offset must be a finite number ≥ 0/);
  });
});

function makeCageUnchecked(vertices: number[], faces: number[][]): Cage {
  return { vertices: Float64Array.from(vertices), triangles: triangulateFaces(faces) };
}
