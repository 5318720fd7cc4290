import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import {
  Selection, flatIndex, ijkOf, mirrorIndex, nearestPoint, planeIndices, pointsInRect, rowIndices, rowsOrPlanesThrough,
} from '../../../src/app/shared/selection.js';
import { projectPoints } from '../../../src/app/viewport/project.js';

const counts: [number, number, number] = [3, 4, 5];

describe('lattice index helpers', () => {
  it('round-trips flat index <-> ijk in the core layout (i*ny + j)*nz + k', () => {
    for (let n = 0; n < 60; n++) {
      const [i, j, k] = ijkOf(counts, n);
      expect(flatIndex(counts, i, j, k)).toBe(n);
    }
    expect(flatIndex(counts, 1, 2, 3)).toBe((1 * 4 + 2) * 5 + 3);
  });

  it('selects rows along an axis and planes of fixed i/j/k', () => {
    const p = flatIndex(counts, 1, 2, 3);
    expect(rowIndices(counts, p, 0)).toEqual([0, 1, 2].map((i) => flatIndex(counts, i, 2, 3)));
    expect(rowIndices(counts, p, 2)).toEqual([0, 1, 2, 3, 4].map((k) => flatIndex(counts, 1, 2, k)));
    const plane = planeIndices(counts, p, 1);
    expect(plane).toHaveLength(3 * 5);
    for (const q of plane) expect(ijkOf(counts, q)[1]).toBe(2);
  });

  it('extends a selection to the rows or planes through each point, each index once', () => {
    const a = flatIndex(counts, 0, 1, 2), b = flatIndex(counts, 2, 1, 2); // on the same x row
    const rows = rowsOrPlanesThrough(counts, [a, b], 'row', 0);
    expect(rows).toEqual(rowIndices(counts, a, 0));
    const planes = rowsOrPlanesThrough(counts, [a, flatIndex(counts, 1, 3, 0)], 'plane', 1);
    expect(new Set(planes).size).toBe(planes.length);
    expect(planes).toHaveLength(2 * 3 * 5);
    expect(planes.every((q) => [1, 3].includes(ijkOf(counts, q)[1]))).toBe(true);
    expect(rowsOrPlanesThrough(counts, [], 'row', 2)).toEqual([]);
  });

  it('mirrors i <-> n-1-i on the chosen axis', () => {
    expect(mirrorIndex(counts, flatIndex(counts, 0, 1, 2), 0)).toBe(flatIndex(counts, 2, 1, 2));
    expect(mirrorIndex(counts, flatIndex(counts, 0, 1, 2), 1)).toBe(flatIndex(counts, 0, 2, 2));
    expect(mirrorIndex(counts, flatIndex(counts, 0, 1, 0), 2)).toBe(flatIndex(counts, 0, 1, 4));
    expect(mirrorIndex(counts, flatIndex(counts, 1, 1, 1), 0)).toBe(flatIndex(counts, 1, 1, 1)); // middle plane
  });
});

describe('Selection', () => {
  it('sets, toggles, clamps and notifies', () => {
    const s = new Selection();
    let calls = 0;
    s.onChange(() => calls++);
    s.set([5, 1, 3]);
    expect(s.toArray()).toEqual([1, 3, 5]);
    s.toggle(3);
    s.toggle(7);
    expect(s.toArray()).toEqual([1, 5, 7]);
    s.clamp(6);
    expect(s.toArray()).toEqual([1, 5]);
    s.clear();
    expect(s.size).toBe(0);
    expect(calls).toBe(5);
  });
});

describe('box select and picking projection', () => {
  it('projects points like Vector3.project and selects those inside the rectangle', () => {
    const camera = new THREE.PerspectiveCamera(50, 2, 0.1, 100);
    camera.position.set(0, 0, 5);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    const pts = [0, 0, 0, 1, 0, 0, -1, 1, 0, 0, 0, 10 /* behind the camera */];
    const screen = projectPoints(pts, camera, 800, 400);
    for (let i = 0; i < 3; i++) {
      const v = new THREE.Vector3(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]).project(camera);
      expect(screen[3 * i]).toBeCloseTo((v.x * 0.5 + 0.5) * 800, 3);
      expect(screen[3 * i + 1]).toBeCloseTo((0.5 - v.y * 0.5) * 400, 3);
      expect(screen[3 * i + 2]).toBe(1);
    }
    expect(screen[11]).toBe(0);
    expect(screen[0]).toBeCloseTo(400, 5);
    expect(screen[1]).toBeCloseTo(200, 5);
    // rectangle around the centre and the right point, corners given in any order
    expect(pointsInRect(screen, { x0: screen[3]! + 5, y0: 150, x1: 380, y1: 250 })).toEqual([0, 1]);
    expect(pointsInRect(screen, { x0: 0, y0: 0, x1: 800, y1: 400 })).toEqual([0, 1, 2]);
    expect(nearestPoint(screen, 402, 203, 10)).toBe(0);
    expect(nearestPoint(screen, 450, 260, 10)).toBe(-1);
  });
});
