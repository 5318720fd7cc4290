import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildEdgeMap } from '../../../../src/app/assets/subdivision/edgeMap.js';
import { loopRefine, type RefineMesh } from '../../../../src/app/assets/subdivision/loopRefine.js';
import { subdivideSurface } from '../../../../src/app/assets/subdivision/loopSubdivide.js';
import { edgeKey, referenceCreases, referenceLoop, type PlainMesh } from './referenceLoop.js';
import { cube, fin, flat, flatFaces, grid, ridge, tetrahedron, type TestMesh } from './meshes.js';

function toRefine(m: TestMesh, creases: Set<string>): RefineMesh {
  const faces = flatFaces(m.faces);
  const flags = new Uint8Array(faces.length);
  for (let h = 0; h < faces.length; h++) {
    if (creases.has(edgeKey(faces[h], faces[h % 3 === 2 ? h - 2 : h + 1]))) flags[h] = 1;
  }
  return { points: Float64Array.from(m.points.flat()), dim: 3, vertexCount: m.points.length, faces, creases: flags };
}

function expectSame(fast: RefineMesh, plain: PlainMesh): void {
  expect(fast.vertexCount).toBe(plain.points.length);
  for (let v = 0; v < fast.vertexCount; v++) {
    for (let k = 0; k < 3; k++) expect(fast.points[3 * v + k]).toBeCloseTo(plain.points[v][k], 12);
  }
  expect(Array.from(fast.faces)).toEqual(plain.faces.flat());
}

const cases: [string, () => TestMesh, Set<string> | 'dihedral'][] = [
  ['tetrahedron', tetrahedron, new Set()],
  ['cube (its 90° edges are creases at 60°)', cube, 'dihedral'],
  ['cube without creases', cube, new Set()],
  ['open grid (boundary rules)', () => grid(3, 2), new Set()],
  ['ridge with a crease', ridge, 'dihedral'],
  ['non-manifold fin', fin, new Set()],
];

describe('loopRefine against the plain reference', () => {
  it.each(cases)('%s: vertex for vertex, levels 1 and 2', (_name, make, creaseSpec) => {
    const m = make();
    const creases = creaseSpec === 'dihedral' ? referenceCreases(m.points, m.faces, 60) : creaseSpec;
    let plain: PlainMesh = { points: m.points, faces: m.faces, creases };
    let fast = toRefine(m, creases);
    for (let level = 1; level <= 2; level++) {
      plain = referenceLoop(plain);
      fast = loopRefine(fast);
      expectSame(fast, plain);
    }
  });

  it.each(cases)('%s: the whole pipeline (weld, dihedral creases) matches the reference too', (_name, make, creaseSpec) => {
    const m = make();
    // the pipeline finds creases itself: by dihedral angle at 60°, or none at 180°
    const angle = creaseSpec === 'dihedral' ? 60 : 180;
    const surface = subdivideSurface({ positions: flat(m.points), index: flatFaces(m.faces), attributes: null, attributeSize: 0, groups: [] }, 2,
      { creaseAngle: angle });
    let plain: PlainMesh = { points: m.points, faces: m.faces, creases: angle < 180 ? referenceCreases(m.points, m.faces, angle) : new Set() };
    plain = referenceLoop(referenceLoop(plain));
    expectSame(surface.mesh, plain);
  });

  it('the ridge stays sharp: its crease vertices stay on the ridge line (y = 0, z = 1)', () => {
    const m = ridge();
    const out = loopRefine(loopRefine(toRefine(m, referenceCreases(m.points, m.faces, 60))));
    let onRidge = 0;
    for (let v = 0; v < out.vertexCount; v++) {
      if (Math.abs(out.points[3 * v + 1]) < 1e-12) {
        onRidge++;
        expect(out.points[3 * v + 2]).toBeCloseTo(1, 12);
      }
    }
    expect(onRidge).toBe(13); // 4 original + 3 + 6 new ones along x
  });

  it('odd vertices of a non-manifold edge are midpoints (treated as a crease), no crash', () => {
    const out = loopRefine(toRefine(fin(), new Set()));
    const e = buildEdgeMap(flatFaces(fin().faces), 5);
    const shared = [...Array(e.count).keys()].find((i) => e.faceCount[i] === 3)!;
    expect(Array.from(out.points.subarray(3 * (5 + shared), 3 * (5 + shared) + 3))).toEqual([0.5, 0, 0]);
  });
});

/** A random closed mesh: a perturbed octahedron refined once or twice (valences 4 and 6). */
const closedMesh = fc.record({
  jitter: fc.array(fc.double({ min: -0.2, max: 0.2, noNaN: true }), { minLength: 3 * 66, maxLength: 3 * 66 }),
  levels: fc.integer({ min: 0, max: 1 }),
});

function octahedron(): TestMesh {
  return {
    points: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
    faces: [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]],
  };
}

function edgeUse(faces: Uint32Array): Map<string, number> {
  const use = new Map<string, number>();
  for (let h = 0; h < faces.length; h++) {
    const key = edgeKey(faces[h], faces[h % 3 === 2 ? h - 2 : h + 1]);
    use.set(key, (use.get(key) ?? 0) + 1);
  }
  return use;
}

describe('loopRefine properties', () => {
  it('V\' = V + E, F\' = 4F; a closed manifold stays closed (every edge on exactly two faces) and consistently oriented', () => {
    fc.assert(fc.property(closedMesh, ({ jitter, levels }) => {
      let mesh = toRefine(octahedron(), new Set());
      for (let l = 0; l < levels; l++) mesh = loopRefine(mesh);
      mesh.points = mesh.points.map((p, i) => p + jitter[i % jitter.length]);
      const E = buildEdgeMap(mesh.faces, mesh.vertexCount).count;
      const out = loopRefine(mesh);
      expect(out.vertexCount).toBe(mesh.vertexCount + E);
      expect(out.faces.length).toBe(4 * mesh.faces.length);
      const use = edgeUse(out.faces);
      for (const n of use.values()) expect(n).toBe(2);
      // orientation: every directed half-edge appears once (its twin runs the other way)
      const directed = new Set<string>();
      for (let h = 0; h < out.faces.length; h++) directed.add(`${out.faces[h]}>${out.faces[h % 3 === 2 ? h - 2 : h + 1]}`);
      expect(directed.size).toBe(out.faces.length);
      // limit-position sanity: Loop's weights are a convex combination, so nothing leaves the bounding box
      for (let k = 0; k < 3; k++) {
        let lo = Infinity, hi = -Infinity;
        for (let v = 0; v < mesh.vertexCount; v++) { lo = Math.min(lo, mesh.points[3 * v + k]); hi = Math.max(hi, mesh.points[3 * v + k]); }
        for (let v = 0; v < out.vertexCount; v++) {
          expect(out.points[3 * v + k]).toBeGreaterThanOrEqual(lo - 1e-12);
          expect(out.points[3 * v + k]).toBeLessThanOrEqual(hi + 1e-12);
        }
      }
    }), { numRuns: 30 });
  });

  it('a planar grid stays planar and its boundary stays on the border lines', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 5 }), fc.integer({ min: 1, max: 5 }), fc.double({ min: -0.3, max: 0.3, noNaN: true }),
      (n, m, j) => {
        const out = loopRefine(loopRefine(toRefine(grid(n, m, (i) => [j * Math.sin(i), j * Math.cos(i)]), new Set())));
        for (let v = 0; v < out.vertexCount; v++) {
          expect(out.points[3 * v + 2]).toBe(0);
          const x = out.points[3 * v], y = out.points[3 * v + 1];
          expect(x).toBeGreaterThanOrEqual(-1e-12);
          expect(x).toBeLessThanOrEqual(n + 1e-12);
          expect(y).toBeGreaterThanOrEqual(-1e-12);
          expect(y).toBeLessThanOrEqual(m + 1e-12);
        }
      }), { numRuns: 30 });
  });

  it('limit positions: a regular flat patch reproduces itself (Loop reproduces linear functions)', () => {
    // an interior vertex of valence 6 in a regular planar lattice does not move
    const m = grid(4, 4);
    const out = loopRefine(toRefine(m, new Set()));
    const centre = 2 * 5 + 2;
    expect(Array.from(out.points.subarray(3 * centre, 3 * centre + 3))).toEqual([2, 2, 0]);
  });
});
