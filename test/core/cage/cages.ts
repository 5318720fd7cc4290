// Cages for the tests: a subdivided icosahedron (sphere), star-shaped bumpy spheres, a box and a
// cup (a box with a deep well in its top: not star-shaped from any point).
import { boxGrid } from '../../../src/core/cage/boxCage.js';
import type { Cage } from '../../../src/core/cage/cage.js';

/** The icosahedron subdivided `levels` times, projected to the sphere of `radius`: 20·4^levels triangles. */
export function icosphere(levels: number, radius = 1, center: readonly number[] = [0, 0, 0]): Cage {
  const t = (1 + Math.sqrt(5)) / 2;
  let xyz: number[][] = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]];
  let faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];
  const unit = (p: number[]) => { const l = Math.hypot(p[0], p[1], p[2]); return [p[0] / l, p[1] / l, p[2] / l]; };
  xyz = xyz.map(unit);
  for (let l = 0; l < levels; l++) {
    const mid = new Map<string, number>();
    const m = (a: number, b: number) => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      let v = mid.get(key);
      if (v === undefined) { v = xyz.length; xyz.push(unit([(xyz[a][0] + xyz[b][0]) / 2, (xyz[a][1] + xyz[b][1]) / 2, (xyz[a][2] + xyz[b][2]) / 2])); mid.set(key, v); }
      return v;
    };
    faces = faces.flatMap(([a, b, c]) => { const ab = m(a, b), bc = m(b, c), ca = m(c, a); return [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]; });
  }
  return { vertices: Float64Array.from(xyz.flatMap((p) => p.map((x, i) => center[i] + radius * x))), triangles: Uint32Array.from(faces.flat()) };
}

/** An icosphere with each vertex's radius scaled by 1 + bump·(random in [-1, 1]): star-shaped about the centre. */
export function bumpySphere(random: () => number, levels = 1, bump = 0.3): Cage {
  const cage = icosphere(levels);
  const v = cage.vertices;
  for (let i = 0; i < v.length; i += 3) { const s = 1 + bump * (2 * random() - 1); v[i] *= s; v[i + 1] *= s; v[i + 2] *= s; }
  return cage;
}

/** The box [-1, 1]³ as a 4×4-per-side grid with its top's middle 3×3 vertices pushed down to z = `floor`: a cup. */
export function cup(floor = -0.6): Cage {
  const cage = boxGrid([-1, -1, -1], [1, 1, 1], 4);
  const v = cage.vertices;
  for (let i = 0; i < v.length; i += 3) {
    if (v[i + 2] === 1 && Math.abs(v[i]) < 0.9 && Math.abs(v[i + 1]) < 0.9) v[i + 2] = floor;
  }
  return cage;
}

/** The cage's vertices moved by `map`. */
export function posedBy(cage: Cage, map: (p: [number, number, number]) => [number, number, number]): Float64Array {
  const out = new Float64Array(cage.vertices.length);
  for (let i = 0; i < out.length; i += 3) out.set(map([cage.vertices[i], cage.vertices[i + 1], cage.vertices[i + 2]]), i);
  return out;
}
