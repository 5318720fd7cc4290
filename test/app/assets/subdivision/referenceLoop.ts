/**
 * A slow, plain Loop subdivision over object-based half-edges, written for the tests only: obviously
 * correct rather than fast. Numbering follows the fast one's documented convention (even vertices keep
 * their ids, the odd vertex of an edge is V + the edge's first-seen order over half-edges 3f + k, and face
 * (v0 v1 v2) becomes (v0 m0 m2) (v1 m1 m0) (v2 m2 m1) (m0 m1 m2)), so results compare vertex for vertex.
 */
export type Vec = number[];

interface HalfEdge { from: number; to: number; face: number; twin: HalfEdge[] }
interface Edge { a: number; b: number; halves: HalfEdge[]; id: number }

export interface PlainMesh {
  points: Vec[];
  faces: [number, number, number][];
  /** Crease edges as "lo,hi" keys. */
  creases: Set<string>;
}

export const edgeKey = (a: number, b: number): string => (a < b ? `${a},${b}` : `${b},${a}`);

export function referenceLoop(mesh: PlainMesh): PlainMesh {
  const edges = new Map<string, Edge>();
  const order: Edge[] = [];
  mesh.faces.forEach((face, f) => {
    for (let k = 0; k < 3; k++) {
      const from = face[k], to = face[(k + 1) % 3];
      const key = edgeKey(from, to);
      let edge = edges.get(key);
      if (!edge) {
        edge = { a: Math.min(from, to), b: Math.max(from, to), halves: [], id: order.length };
        edges.set(key, edge);
        order.push(edge);
      }
      edge.halves.push({ from, to, face: f, twin: edge.halves });
    }
  });
  const isSharp = (e: Edge): boolean => e.halves.length !== 2 || mesh.creases.has(edgeKey(e.a, e.b));
  const V = mesh.points.length;
  const add = (...terms: [number, Vec][]): Vec => mesh.points[0].map((_, k) => terms.reduce((s, [w, p]) => s + w * p[k], 0));
  const opposite = (h: HalfEdge): number => mesh.faces[h.face].find((v) => v !== h.from && v !== h.to)!;

  const odd = order.map((e) => {
    const [pa, pb] = [mesh.points[e.a], mesh.points[e.b]];
    if (isSharp(e)) return add([0.5, pa], [0.5, pb]);
    const [c, d] = e.halves.map(opposite);
    return add([3 / 8, pa], [3 / 8, pb], [1 / 8, mesh.points[c]], [1 / 8, mesh.points[d]]);
  });
  const even = mesh.points.map((p, v) => {
    const around = order.filter((e) => e.a === v || e.b === v);
    const other = (e: Edge): number => (e.a === v ? e.b : e.a);
    const sharp = around.filter(isSharp);
    if (around.length === 0 || sharp.length > 2) return [...p];
    if (sharp.length === 2) return add([3 / 4, p], [1 / 8, mesh.points[other(sharp[0])]], [1 / 8, mesh.points[other(sharp[1])]]);
    const n = around.length;
    const beta = n === 3 ? 3 / 16 : 3 / (8 * n);
    return add([1 - n * beta, p], ...around.map((e) => [beta, mesh.points[other(e)]] as [number, Vec]));
  });
  const mid = (a: number, b: number): number => V + edges.get(edgeKey(a, b))!.id;
  const faces: [number, number, number][] = [];
  const creases = new Set<string>();
  for (const [v0, v1, v2] of mesh.faces) {
    const m0 = mid(v0, v1), m1 = mid(v1, v2), m2 = mid(v2, v0);
    faces.push([v0, m0, m2], [v1, m1, m0], [v2, m2, m1], [m0, m1, m2]);
  }
  for (const key of mesh.creases) {
    const [a, b] = key.split(',').map(Number);
    if (!edges.has(key)) continue;
    creases.add(edgeKey(a, mid(a, b)));
    creases.add(edgeKey(mid(a, b), b));
  }
  return { points: [...even, ...odd], faces, creases };
}

/** Creases of a plain mesh where the dihedral angle between two faces exceeds `degrees`. */
export function referenceCreases(points: Vec[], faces: [number, number, number][], degrees: number): Set<string> {
  const normal = (f: [number, number, number]): Vec => {
    const [a, b, c] = f.map((i) => points[i]);
    const u = [0, 1, 2].map((k) => b[k] - a[k]), w = [0, 1, 2].map((k) => c[k] - a[k]);
    return [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  };
  const byEdge = new Map<string, Vec[]>();
  for (const f of faces) {
    for (let k = 0; k < 3; k++) {
      const key = edgeKey(f[k], f[(k + 1) % 3]);
      byEdge.set(key, [...(byEdge.get(key) ?? []), normal(f)]);
    }
  }
  const out = new Set<string>();
  for (const [key, ns] of byEdge) {
    if (ns.length !== 2) continue;
    const [n0, n1] = ns;
    const cos = (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2]) / (Math.hypot(...n0) * Math.hypot(...n1));
    if (Math.acos(Math.max(-1, Math.min(1, cos))) > (degrees * Math.PI) / 180) out.add(key);
  }
  return out;
}
