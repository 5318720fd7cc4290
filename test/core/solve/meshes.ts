// Closed test meshes built in code (indexed, outward-facing triangles).

/** An icosphere: the icosahedron subdivided `levels` times, vertices pushed onto the sphere. */
export function icosphere(levels: number, radius = 1, center: [number, number, number] = [0, 0, 0]): { positions: Float64Array; index: Uint32Array } {
  const t = (1 + Math.sqrt(5)) / 2;
  const verts: number[][] = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]];
  let faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];
  for (let l = 0; l < levels; l++) {
    const mid = new Map<string, number>();
    const middle = (a: number, b: number): number => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      let m = mid.get(key);
      if (m === undefined) { m = verts.length; verts.push(verts[a].map((v, i) => (v + verts[b][i]) / 2)); mid.set(key, m); }
      return m;
    };
    faces = faces.flatMap(([a, b, c]) => { const ab = middle(a, b), bc = middle(b, c), ca = middle(c, a); return [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]; });
  }
  const positions = new Float64Array(3 * verts.length);
  verts.forEach((v, i) => { const r = Math.hypot(v[0], v[1], v[2]); for (let d = 0; d < 3; d++) positions[3 * i + d] = center[d] + (radius * v[d]) / r; });
  return { positions, index: Uint32Array.from(faces.flat()) };
}

/** The unit cube [0,1]³ as 12 outward triangles. */
export function unitCube(): { positions: Float64Array; index: Uint32Array } {
  const positions = new Float64Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]);
  const index = Uint32Array.from([0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7]);
  return { positions, index };
}
