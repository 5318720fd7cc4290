// The benchmarks' shared inputs: the same seeded point cloud and the same displaced lattice in every table.
import type { Lattice } from '../src/core/index.js';

/** Points on a sphere shell and inside it, so every lattice cell is populated; `alloc` picks the memory. */
export function makePoints(n: number, alloc: (length: number) => Float64Array = (length) => new Float64Array(length)):
  { positions: Float64Array; normals: Float64Array } {
  const positions = alloc(3 * n), normals = alloc(3 * n);
  let seed = 12345;
  const random = () => ((seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff);
  for (let p = 0; p < n; p++) {
    const z = 2 * random() - 1, a = 2 * Math.PI * random(), r = Math.sqrt(1 - z * z), k = 0.5 + 0.5 * random();
    normals.set([r * Math.cos(a), r * Math.sin(a), z], 3 * p);
    positions.set([k * r * Math.cos(a), k * r * Math.sin(a), k * z], 3 * p);
  }
  return { positions, normals };
}

/** Every control point displaced a little, differently. */
export function displaceAll(l: Lattice): void {
  for (let q = 0; q < l.count; q++) {
    const p = l.getPoint(q);
    l.setPoint(q, [p[0] + 0.1 * Math.sin(q), p[1] + 0.1 * Math.cos(3 * q), p[2] + 0.05 * Math.sin(7 * q)]);
  }
}
