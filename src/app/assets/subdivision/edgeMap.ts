/**
 * The edges of a triangle list: each undirected vertex pair once, found through a CSR table keyed by the
 * pair's lower vertex (a vertex has a handful of edges, so the search per half-edge is short).
 * Half-edge h = 3f + k runs from faces[h] to faces[3f + (k + 1) % 3].
 */
export interface EdgeMap {
  count: number;
  /** Lower and higher vertex per edge. */
  vertices: Uint32Array;
  /** Edge id per half-edge. */
  edgeOf: Uint32Array;
  /** Number of faces using the edge: 1 boundary, 2 manifold, more non-manifold. */
  faceCount: Uint32Array;
  /** The first two half-edges of each edge (-1 where missing). */
  halfEdges: Int32Array;
}

export function buildEdgeMap(faces: Uint32Array, vertexCount: number): EdgeMap {
  const halfCount = faces.length;
  const start = new Uint32Array(vertexCount + 1);
  for (let f = 0; f < halfCount; f += 3) {
    const a = faces[f], b = faces[f + 1], c = faces[f + 2];
    start[a < b ? a : b]++;
    start[b < c ? b : c]++;
    start[c < a ? c : a]++;
  }
  // exclusive prefix sum: start[v] = first slot of v
  let sum = 0;
  for (let v = 0; v <= vertexCount; v++) {
    const c = start[v];
    start[v] = sum;
    sum += c;
  }
  const fill = new Uint32Array(vertexCount);
  const slotHigh = new Uint32Array(halfCount);
  const slotEdge = new Uint32Array(halfCount);
  const vertices = new Uint32Array(halfCount * 2);
  const edgeOf = new Uint32Array(halfCount);
  const faceCount = new Uint32Array(halfCount);
  const halfEdges = new Int32Array(halfCount * 2).fill(-1);
  let count = 0;
  for (let h = 0; h < halfCount; h++) {
    const a = faces[h];
    const b = faces[h % 3 === 2 ? h - 2 : h + 1];
    const lo = a < b ? a : b;
    const hi = a < b ? b : a;
    const s = start[lo];
    const end = s + fill[lo];
    let e = -1;
    for (let i = s; i < end; i++) {
      if (slotHigh[i] === hi) {
        e = slotEdge[i];
        break;
      }
    }
    if (e < 0) {
      e = count++;
      slotHigh[end] = hi;
      slotEdge[end] = e;
      fill[lo]++;
      vertices[2 * e] = lo;
      vertices[2 * e + 1] = hi;
    }
    edgeOf[h] = e;
    const k = faceCount[e]++;
    if (k < 2) halfEdges[2 * e + k] = h;
  }
  return {
    count,
    vertices: vertices.subarray(0, 2 * count),
    edgeOf,
    faceCount: faceCount.subarray(0, count),
    halfEdges: halfEdges.subarray(0, 2 * count),
  };
}

/** Per edge: 1 where it follows Loop's boundary rules (a marked crease, a boundary, or non-manifold). */
export function sharpEdges(edges: EdgeMap, creaseHalfEdges: Uint8Array): Uint8Array {
  const sharp = new Uint8Array(edges.count);
  const { edgeOf, faceCount } = edges;
  for (let h = 0; h < edgeOf.length; h++) if (creaseHalfEdges[h]) sharp[edgeOf[h]] = 1;
  for (let e = 0; e < edges.count; e++) if (faceCount[e] !== 2) sharp[e] = 1;
  return sharp;
}
