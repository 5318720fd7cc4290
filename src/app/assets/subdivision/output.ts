import { buildEdgeMap, type EdgeMap } from './edgeMap.js';
import { faceNormals } from './creases.js';
import { PairIds } from './intHash.js';
import type { RefineMesh } from './loopRefine.js';

/**
 * Smoothing groups: the corners around each vertex, split where a crease, a boundary or a non-manifold
 * edge separates them. Returns the group (sector) id per corner and the number of groups. Union-find over
 * corners: the two corners of a smooth manifold edge's endpoint join.
 */
export function cornerSectors(faces: Uint32Array, edges: EdgeMap, creases: Uint8Array): { sector: Uint32Array; count: number } {
  const n = faces.length;
  const parent = new Int32Array(n);
  for (let c = 0; c < n; c++) parent[c] = c;
  const find = (c: number): number => {
    while (parent[c] !== c) {
      parent[c] = parent[parent[c]];
      c = parent[c];
    }
    return c;
  };
  const union = (a: number, b: number): void => {
    const ra = find(a), rb = find(b);
    if (ra !== rb) parent[ra > rb ? ra : rb] = ra > rb ? rb : ra;
  };
  const creaseEdge = new Uint8Array(edges.count);
  for (let h = 0; h < n; h++) if (creases[h]) creaseEdge[edges.edgeOf[h]] = 1;
  for (let e = 0; e < edges.count; e++) {
    if (edges.faceCount[e] !== 2 || creaseEdge[e]) continue;
    const h0 = edges.halfEdges[2 * e], h1 = edges.halfEdges[2 * e + 1];
    const f0 = h0 - (h0 % 3), f1 = h1 - (h1 % 3);
    for (let end = 0; end < 2; end++) {
      const v = edges.vertices[2 * e + end];
      const c0 = faces[f0] === v ? f0 : faces[f0 + 1] === v ? f0 + 1 : f0 + 2;
      const c1 = faces[f1] === v ? f1 : faces[f1 + 1] === v ? f1 + 1 : f1 + 2;
      union(c0, c1);
    }
  }
  const sector = new Uint32Array(n);
  const idOfRoot = new Int32Array(n).fill(-1);
  let count = 0;
  for (let c = 0; c < n; c++) {
    const r = find(c);
    if (idOfRoot[r] < 0) idOfRoot[r] = count++;
    sector[c] = idOfRoot[r];
  }
  return { sector, count };
}

export interface OutputArrays {
  positions: Float32Array;
  normals: Float32Array;
  attributes: Float32Array | null;
  index: Uint32Array;
}

/**
 * The renderable mesh: one output vertex per (attribute vertex, smoothing group) pair, so UV seams keep
 * their UVs apart while sharing one position and one normal, and creases get one normal per side.
 * Normals are area-weighted sums of the faces in each smoothing group. `step` hears the fraction done.
 */
export function buildOutput(mesh: RefineMesh, attributes: RefineMesh | null, step?: (fraction: number) => void): OutputArrays {
  const { faces, points } = mesh;
  const edges = buildEdgeMap(faces, mesh.vertexCount);
  step?.(0.3);
  const { sector, count: sectorCount } = cornerSectors(faces, edges, mesh.creases);
  step?.(0.5);
  const fn = faceNormals(points, faces);
  const sectorNormal = new Float64Array(3 * sectorCount);
  for (let c = 0; c < faces.length; c++) {
    const s = 3 * sector[c], f = 3 * ((c / 3) | 0);
    sectorNormal[s] += fn[f];
    sectorNormal[s + 1] += fn[f + 1];
    sectorNormal[s + 2] += fn[f + 2];
  }
  // output vertex per (attribute vertex, sector); without attributes the sector alone decides. Most
  // attribute vertices lie in one sector: remember the first one directly, hash only the rest.
  const keyCount = attributes ? attributes.vertexCount : sectorCount;
  const firstSector = new Int32Array(keyCount).fill(-1);
  const firstOut = new Uint32Array(keyCount);
  const extra = new PairIds(64);
  const extraOut: number[] = [];
  const index = new Uint32Array(faces.length);
  const source = new Uint32Array(faces.length); // first corner of each output vertex
  let count = 0;
  for (let c = 0; c < faces.length; c++) {
    const s = sector[c];
    const a = attributes ? attributes.faces[c] : s;
    let id: number;
    if (firstSector[a] === -1) {
      firstSector[a] = s;
      firstOut[a] = id = count;
      source[count++] = c;
    } else if (firstSector[a] === s) {
      id = firstOut[a];
    } else {
      const pair = extra.id(a, s);
      if (pair === extraOut.length) {
        extraOut.push(count);
        source[count++] = c;
      }
      id = extraOut[pair];
    }
    index[c] = id;
  }
  step?.(0.8);
  const positions = new Float32Array(3 * count);
  const normals = new Float32Array(3 * count);
  const dim = attributes?.dim ?? 0;
  const attrOut = attributes ? new Float32Array(dim * count) : null;
  for (let o = 0; o < count; o++) {
    const c = source[o], p = 3 * faces[c], s = 3 * sector[c];
    positions[3 * o] = points[p];
    positions[3 * o + 1] = points[p + 1];
    positions[3 * o + 2] = points[p + 2];
    const nx = sectorNormal[s], ny = sectorNormal[s + 1], nz = sectorNormal[s + 2];
    const len = Math.hypot(nx, ny, nz);
    if (len > 0) {
      normals[3 * o] = nx / len;
      normals[3 * o + 1] = ny / len;
      normals[3 * o + 2] = nz / len;
    }
    if (attributes && attrOut) {
      const a = attributes.faces[c] * dim;
      for (let k = 0; k < dim; k++) attrOut[o * dim + k] = attributes.points[a + k];
    }
  }
  return { positions, normals, attributes: attrOut, index };
}
