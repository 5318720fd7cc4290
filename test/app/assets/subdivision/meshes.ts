import type { Vec } from './referenceLoop.js';

/** Small test meshes as plain arrays. */
export interface TestMesh { points: Vec[]; faces: [number, number, number][] }

export function tetrahedron(): TestMesh {
  return {
    points: [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
    faces: [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
  };
}

/** A unit cube of 12 triangles, outward facing. */
export function cube(): TestMesh {
  const points: Vec[] = [];
  for (let i = 0; i < 8; i++) points.push([i & 1, (i >> 1) & 1, (i >> 2) & 1]);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const faces: [number, number, number][] = [];
  for (const [a, b, c, d] of quads) faces.push([a, b, c], [a, c, d]);
  return { points, faces };
}

/** An open n×m grid in the z = 0 plane, optionally jittered in x/y by `jitter(i)`. */
export function grid(n: number, m: number, jitter: (i: number) => [number, number] = () => [0, 0]): TestMesh {
  const points: Vec[] = [];
  for (let j = 0; j <= m; j++) {
    for (let i = 0; i <= n; i++) {
      const [dx, dy] = i > 0 && i < n && j > 0 && j < m ? jitter(points.length) : [0, 0];
      points.push([i + dx, j + dy, 0]);
    }
  }
  const faces: [number, number, number][] = [];
  const at = (i: number, j: number): number => j * (n + 1) + i;
  for (let j = 0; j < m; j++) {
    for (let i = 0; i < n; i++) faces.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
  }
  return { points, faces };
}

/** A folded strip: two planes meeting at a 90° ridge along x (a crease at 60°). */
export function ridge(): TestMesh {
  const points: Vec[] = [];
  for (let i = 0; i <= 3; i++) points.push([i, -1, 0], [i, 0, 1], [i, 1, 0]);
  const faces: [number, number, number][] = [];
  for (let i = 0; i < 3; i++) {
    const a = 3 * i, b = 3 * (i + 1);
    faces.push([a, b, b + 1], [a, b + 1, a + 1], [a + 1, b + 1, b + 2], [a + 1, b + 2, a + 2]);
  }
  return { points, faces };
}

/** Three triangles on one edge (a non-manifold fin). */
export function fin(): TestMesh {
  return {
    points: [[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]],
    faces: [[0, 1, 2], [1, 0, 3], [0, 1, 4]],
  };
}

export const flat = (points: Vec[]): Float32Array => Float32Array.from(points.flat());
export const flatFaces = (faces: [number, number, number][]): Uint32Array => Uint32Array.from(faces.flat());
