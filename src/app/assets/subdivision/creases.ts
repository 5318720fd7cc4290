import type { EdgeMap } from './edgeMap.js';

/** Unnormalised face normals (cross products: length = twice the area) of a triangle list. */
export function faceNormals(points: Float64Array, faces: Uint32Array): Float64Array {
  const F = faces.length / 3;
  const out = new Float64Array(3 * F);
  for (let f = 0; f < F; f++) {
    const a = 3 * faces[3 * f], b = 3 * faces[3 * f + 1], c = 3 * faces[3 * f + 2];
    const ux = points[b] - points[a], uy = points[b + 1] - points[a + 1], uz = points[b + 2] - points[a + 2];
    const vx = points[c] - points[a], vy = points[c + 1] - points[a + 1], vz = points[c + 2] - points[a + 2];
    out[3 * f] = uy * vz - uz * vy;
    out[3 * f + 1] = uz * vx - ux * vz;
    out[3 * f + 2] = ux * vy - uy * vx;
  }
  return out;
}

/**
 * Crease flags per half-edge: manifold edges whose two faces meet at more than `angleDegrees` (the
 * dihedral angle between their normals), plus the edges in `hard` (pairs of vertex ids, already welded).
 * Edges touching a zero-area face have no angle and are not creased by it.
 */
export function markCreases(points: Float64Array, faces: Uint32Array, edges: EdgeMap, angleDegrees: number,
  hard: Uint32Array | null): Uint8Array {
  const creases = new Uint8Array(faces.length);
  const normals = faceNormals(points, faces);
  const cosLimit = Math.cos((Math.min(180, Math.max(0, angleDegrees)) * Math.PI) / 180);
  const sharpEdge = new Uint8Array(edges.count);
  if (angleDegrees < 180) {
    for (let e = 0; e < edges.count; e++) {
      if (edges.faceCount[e] !== 2) continue;
      const f0 = 3 * Math.floor(edges.halfEdges[2 * e] / 3), f1 = 3 * Math.floor(edges.halfEdges[2 * e + 1] / 3);
      const l0 = Math.hypot(normals[f0], normals[f0 + 1], normals[f0 + 2]);
      const l1 = Math.hypot(normals[f1], normals[f1 + 1], normals[f1 + 2]);
      if (l0 === 0 || l1 === 0) continue;
      const cos = (normals[f0] * normals[f1] + normals[f0 + 1] * normals[f1 + 1] + normals[f0 + 2] * normals[f1 + 2]) / (l0 * l1);
      if (cos < cosLimit) sharpEdge[e] = 1;
    }
  }
  if (hard && hard.length > 0) markHardEdges(sharpEdge, edges, faces, hard);
  for (let h = 0; h < faces.length; h++) creases[h] = sharpEdge[edges.edgeOf[h]];
  return creases;
}

function markHardEdges(sharpEdge: Uint8Array, edges: EdgeMap, faces: Uint32Array, hard: Uint32Array): void {
  // look each pair up among the edges of its lower vertex (edge ids per vertex, CSR)
  const V = faces.reduce((m, v) => (v > m ? v : m), 0) + 1;
  const start = new Uint32Array(V + 1);
  for (let e = 0; e < edges.count; e++) start[edges.vertices[2 * e] + 1]++;
  for (let v = 0; v < V; v++) start[v + 1] += start[v];
  const fill = start.slice(0, V);
  const list = new Uint32Array(edges.count);
  for (let e = 0; e < edges.count; e++) list[fill[edges.vertices[2 * e]]++] = e;
  for (let i = 0; i + 1 < hard.length; i += 2) {
    const lo = Math.min(hard[i], hard[i + 1]), hi = Math.max(hard[i], hard[i + 1]);
    if (lo === hi || hi >= V) continue;
    for (let j = start[lo]; j < start[lo + 1]; j++) {
      if (edges.vertices[2 * list[j] + 1] === hi) sharpEdge[list[j]] = 1;
    }
  }
}
