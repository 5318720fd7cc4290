import { describe, expect, it } from 'vitest';
import { FfdBinding, fitLattice, type Lattice } from '../../src/core/index.js';

/** An indexed UV sphere whose rest normals are exact (the unit position). */
function uvSphere(rings: number, segments: number): { positions: Float64Array; normals: Float64Array; index: Uint32Array } {
  const pos: number[] = [], idx: number[] = [];
  for (let r = 0; r <= rings; r++) {
    const phi = (Math.PI * r) / rings;
    for (let s = 0; s <= segments; s++) {
      const theta = (2 * Math.PI * s) / segments;
      pos.push(Math.sin(phi) * Math.cos(theta), Math.cos(phi), Math.sin(phi) * Math.sin(theta));
    }
  }
  const row = segments + 1;
  for (let r = 0; r < rings; r++) for (let s = 0; s < segments; s++) {
    const a = r * row + s, b = a + row;
    idx.push(a, a + 1, b, a + 1, b + 1, b);
  }
  return { positions: Float64Array.from(pos), normals: Float64Array.from(pos), index: Uint32Array.from(idx) };
}

/** Area-weighted vertex normals of the deformed mesh, recomputed from its triangles. */
function faceNormals(positions: Float64Array, index: Uint32Array): Float64Array {
  const n = new Float64Array(positions.length);
  for (let f = 0; f < index.length; f += 3) {
    const [a, b, c] = [index[f], index[f + 1], index[f + 2]];
    const e1 = [0, 1, 2].map((d) => positions[3 * b + d] - positions[3 * a + d]);
    const e2 = [0, 1, 2].map((d) => positions[3 * c + d] - positions[3 * a + d]);
    const cr = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    for (const v of [a, b, c]) for (let d = 0; d < 3; d++) n[3 * v + d] += cr[d];
  }
  return n;
}

function bend(l: Lattice): void {
  // twist and bulge: a smooth, strongly non-linear deformation
  for (let q = 0; q < l.count; q++) {
    const [i, j, k] = l.ijk(q);
    const p = l.getPoint(q);
    const a = 0.4 * (j - 1.5);
    l.setPoint(q, [p[0] * Math.cos(a) - p[2] * Math.sin(a) + 0.1 * i, p[1] * (1 + 0.2 * k), p[0] * Math.sin(a) + p[2] * Math.cos(a)]);
  }
}

describe('exact normals from cof(J)·n', () => {
  for (const basis of ['bernstein', 'bspline'] as const) {
    it(`${basis}: transformed normals match normals recomputed from the deformed faces of a fine sphere`, () => {
      const sphere = uvSphere(120, 240);
      const l = fitLattice(sphere.positions, { counts: [4, 4, 4], basis });
      bend(l);
      const n = sphere.positions.length / 3;
      const target = { positions: new Float64Array(3 * n), normals: new Float64Array(3 * n) };
      FfdBinding.bind(l, sphere.positions, sphere.normals).evaluate(l, target);
      const recomputed = faceNormals(target.positions, sphere.index);
      let worst = 0;
      const row = 241;
      for (let v = 0; v < n; v++) {
        const r = Math.floor(v / row), s = v % row;
        if (r < 3 || r > 117 || s === 0 || s === 240) continue; // poles and the seam have one-sided fans
        const a = [0, 1, 2].map((d) => target.normals[3 * v + d]);
        const b = [0, 1, 2].map((d) => recomputed[3 * v + d]);
        const lb = Math.hypot(...b);
        const cos = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * lb);
        worst = Math.max(worst, Math.acos(Math.min(1, cos)));
      }
      expect(worst * 180 / Math.PI).toBeLessThan(0.5);
      // and the rest normals were far from the deformed ones somewhere (the test can fail)
      expect(Math.max(...Array.from(target.normals).map((x, i) => Math.abs(x - sphere.normals[i])))).toBeGreaterThan(0.1);
    });
  }

  it('non-indexed triangles: a face normal maps to the normal of the deformed face under an affine lattice', () => {
    // an affine edit (every point moved by the same linear map) makes J constant, so face normals map exactly
    const tri = Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.1, 0.5, 0.9, 0.3, 0.2, 0.1, 0.8, 0.7]);
    const nrm = new Float64Array(tri.length);
    for (let f = 0; f < 2; f++) {
      const o = 9 * f;
      const e1 = [tri[o + 3] - tri[o], tri[o + 4] - tri[o + 1], tri[o + 5] - tri[o + 2]];
      const e2 = [tri[o + 6] - tri[o], tri[o + 7] - tri[o + 1], tri[o + 8] - tri[o + 2]];
      const c = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      for (let v = 0; v < 3; v++) nrm.set(c, o + 3 * v);
    }
    const l = fitLattice(tri, { counts: [3, 3, 3], basis: 'bernstein' });
    for (let q = 0; q < l.count; q++) {
      const p = l.getPoint(q);
      l.setPoint(q, [p[0] + 0.5 * p[1], 2 * p[1], p[2] - 0.7 * p[0]]);
    }
    const target = { positions: new Float64Array(tri.length), normals: new Float64Array(tri.length) };
    FfdBinding.bind(l, tri, nrm).evaluate(l, target);
    const out = target.positions;
    for (let f = 0; f < 2; f++) {
      const o = 9 * f;
      const e1 = [out[o + 3] - out[o], out[o + 4] - out[o + 1], out[o + 5] - out[o + 2]];
      const e2 = [out[o + 6] - out[o], out[o + 7] - out[o + 1], out[o + 8] - out[o + 2]];
      const c = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const len = Math.hypot(...c);
      for (let v = 0; v < 3; v++) for (let d = 0; d < 3; d++) expect(target.normals[o + 3 * v + d]).toBeCloseTo(c[d] / len, 10);
    }
  });
});
