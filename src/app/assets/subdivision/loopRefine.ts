import { buildEdgeMap, sharpEdges } from './edgeMap.js';

/** One level of a triangle mesh carrying `dim` floats per vertex (xyz, or face-varying UVs). */
export interface RefineMesh {
  points: Float64Array;
  dim: number;
  vertexCount: number;
  faces: Uint32Array;
  /** 1 per half-edge (3f + k) that lies on a marked crease; inherited by the halves of the edge. */
  creases: Uint8Array;
}

/**
 * Warren's β for an interior vertex of valence n: 3/16 for n = 3, 3/(8n) otherwise (Loop's
 * original weight without the cosine; the limit surface is C1 and the stencil cheap).
 */
export function warrenBeta(n: number): number {
  return n === 3 ? 3 / 16 : 3 / (8 * n);
}

/**
 * One step of Loop subdivision. New vertices: the old ones (even) 0..V-1, then one per edge (odd)
 * V + edge id. Each face (v0 v1 v2) becomes (v0 m0 m2) (v1 m1 m0) (v2 m2 m1) (m0 m1 m2) at 4f..4f+3, so
 * the order of faces (and with it material groups and the face-varying twin mesh) is kept.
 *
 * Rules: an edge is sharp when it is a marked crease, a boundary, or non-manifold (more than two faces).
 * Odd vertex: interior 3/8 (a + b) + 1/8 (c + d); sharp: midpoint. Even vertex with 0 or 1 sharp edges
 * (smooth, dart): (1 − nβ) v + β Σ neighbours; with exactly 2: the curve rule 3/4 v + 1/8 (a + b) over the
 * two sharp neighbours; with more (a corner): stays.
 * `step` hears the fraction of this level done between phases (and may throw to cancel).
 */
export function loopRefine(mesh: RefineMesh, step?: (fraction: number) => void): RefineMesh {
  const { points, dim, vertexCount: V, faces, creases } = mesh;
  const F = faces.length / 3;
  const edges = buildEdgeMap(faces, V);
  const E = edges.count;
  const sharp = sharpEdges(edges, creases);
  const ev = edges.vertices;
  const half = edges.halfEdges;
  const out = new Float64Array((V + E) * dim);
  step?.(0.3);

  // odd vertices
  for (let e = 0; e < E; e++) {
    const a = ev[2 * e] * dim, b = ev[2 * e + 1] * dim, o = (V + e) * dim;
    if (sharp[e]) {
      for (let k = 0; k < dim; k++) out[o + k] = 0.5 * (points[a + k] + points[b + k]);
    } else {
      const h0 = half[2 * e], h1 = half[2 * e + 1];
      const c = faces[h0 % 3 === 0 ? h0 + 2 : h0 - 1] * dim; // the corner opposite the edge
      const d = faces[h1 % 3 === 0 ? h1 + 2 : h1 - 1] * dim;
      for (let k = 0; k < dim; k++) {
        out[o + k] = 0.375 * (points[a + k] + points[b + k]) + 0.125 * (points[c + k] + points[d + k]);
      }
    }
  }

  step?.(0.5);
  // even vertices: gather valence, neighbour sums, sharp-neighbour sums over the edges
  const valence = new Uint32Array(V);
  const sharpCount = new Uint32Array(V);
  const ring = new Float64Array(V * dim);
  const sharpRing = new Float64Array(V * dim);
  for (let e = 0; e < E; e++) {
    const a = ev[2 * e], b = ev[2 * e + 1];
    valence[a]++;
    valence[b]++;
    for (let k = 0; k < dim; k++) {
      ring[a * dim + k] += points[b * dim + k];
      ring[b * dim + k] += points[a * dim + k];
    }
    if (sharp[e]) {
      sharpCount[a]++;
      sharpCount[b]++;
      for (let k = 0; k < dim; k++) {
        sharpRing[a * dim + k] += points[b * dim + k];
        sharpRing[b * dim + k] += points[a * dim + k];
      }
    }
  }
  for (let v = 0; v < V; v++) {
    const n = valence[v], s = sharpCount[v], o = v * dim;
    if (n === 0 || s > 2) {
      for (let k = 0; k < dim; k++) out[o + k] = points[o + k];
    } else if (s === 2) {
      for (let k = 0; k < dim; k++) out[o + k] = 0.75 * points[o + k] + 0.125 * sharpRing[o + k];
    } else {
      const beta = warrenBeta(n);
      const self = 1 - n * beta;
      for (let k = 0; k < dim; k++) out[o + k] = self * points[o + k] + beta * ring[o + k];
    }
  }

  step?.(0.8);
  // faces and inherited creases
  const edgeOf = edges.edgeOf;
  const outFaces = new Uint32Array(12 * F);
  const outCreases = new Uint8Array(12 * F);
  for (let f = 0; f < F; f++) {
    const h = 3 * f, o = 12 * f;
    const v0 = faces[h], v1 = faces[h + 1], v2 = faces[h + 2];
    const m0 = V + edgeOf[h], m1 = V + edgeOf[h + 1], m2 = V + edgeOf[h + 2];
    const s0 = creases[h], s1 = creases[h + 1], s2 = creases[h + 2];
    outFaces[o] = v0; outFaces[o + 1] = m0; outFaces[o + 2] = m2;
    outFaces[o + 3] = v1; outFaces[o + 4] = m1; outFaces[o + 5] = m0;
    outFaces[o + 6] = v2; outFaces[o + 7] = m2; outFaces[o + 8] = m1;
    outFaces[o + 9] = m0; outFaces[o + 10] = m1; outFaces[o + 11] = m2;
    outCreases[o] = s0; outCreases[o + 2] = s2;
    outCreases[o + 3] = s1; outCreases[o + 5] = s0;
    outCreases[o + 6] = s2; outCreases[o + 8] = s1;
  }
  return { points: out, dim, vertexCount: V + E, faces: outFaces, creases: outCreases };
}
