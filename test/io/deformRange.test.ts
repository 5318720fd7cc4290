import { describe, expect, it } from 'vitest';
import { FfdError, Lattice, type Frame, type Vec3 } from '../../src/core/index.js';
import type { MeshDocument, NormalRefs } from '../../src/io/meshDocument.js';
import { deformMesh } from '../../src/io/deformMesh.js';

interface Doc extends MeshDocument { positions: Float64Array; normals: Float64Array | null; normalRefs: NormalRefs | null }

function doc(positions: number[], normals?: number[], refs?: NormalRefs): Doc {
  return { positions: Float64Array.from(positions), normals: normals ? Float64Array.from(normals) : null, normalRefs: refs ?? null };
}

const allFinite = (a: ArrayLike<number>): boolean => Array.from(a).every(Number.isFinite);
const unitFrame: Frame = { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };

/** The same problem divided by 2^k, evaluated point by point, multiplied back (an exact rescaling). */
function scaledReference(lattice: Lattice, p: Vec3, k: number): Vec3 {
  const f = 2 ** k;
  const { origin, axes } = lattice.frame;
  const div = (v: readonly number[]): Vec3 => [v[0] / f, v[1] / f, v[2] / f];
  const small = new Lattice({
    frame: { origin: div(origin), axes: [div(axes[0]), div(axes[1]), div(axes[2])] },
    counts: lattice.counts, basis: lattice.basis, outside: lattice.outside, points: lattice.points.map((x) => x / f),
  });
  return small.evaluate(div(p)).map((x) => x * f) as Vec3;
}

function expectFfdError(run: () => void, pattern: RegExp): void {
  let error: unknown;
  try { run(); } catch (e) { error = e; }
  expect(error).toBeInstanceOf(FfdError);
  expect((error as Error).message).toMatch(pattern);
}

describe('deformMesh near the end of float64', () => {
  it('control points at ±1.7e308 in a unit lattice: finite positions, unit normals along cof(J)·n', () => {
    const lattice = new Lattice({ frame: unitFrame, counts: [2, 2, 2], basis: 'bernstein' });
    lattice.setPoint(0, [1.7e308, 0, 0]);
    lattice.setPoint(7, [-1.7e308, 0, 0]);
    const d = doc([0.5, 0.5, 0.5, 0.1, 0.2, 0.3], [0, 0, 1, 0, 2, 0]);
    deformMesh(lattice, d);
    expect(allFinite(d.positions)).toBe(true);
    expect(allFinite(d.normals!)).toBe(true);
    // the same lattice with displacements 1e150 (cofactors still finite) has the same normal directions:
    // J is dominated by the displacement term either way
    const tame = new Lattice({ frame: unitFrame, counts: [2, 2, 2], basis: 'bernstein' });
    tame.setPoint(0, [1e150, 0, 0]);
    tame.setPoint(7, [-1e150, 0, 0]);
    const t = doc([0.5, 0.5, 0.5, 0.1, 0.2, 0.3], [0, 0, 1, 0, 2, 0]);
    deformMesh(tame, t);
    for (let i = 0; i < 6; i++) expect(d.normals![i]).toBeCloseTo(t.normals![i], 12);
    expect(Math.hypot(d.normals![3], d.normals![4], d.normals![5])).toBeCloseTo(2, 12); // length kept
    expect(Array.from(t.normals!)).not.toEqual([0, 0, 1, 0, 2, 0]); // it really turned
  });

  it('a lattice spanning ±8e307 with control points at ±1.7e308 (P − P⁰ overflows): the scaled result', () => {
    const frame: Frame = { origin: [-8e307, 0, 0], axes: [[1.6e308, 0, 0], [0, 1, 0], [0, 0, 1]] };
    const lattice = new Lattice({ frame, counts: [3, 2, 2], basis: 'bernstein' });
    // the x displacement varies along s only (±2.5e308 at the ends), so J stays finite
    for (let q = 0; q < lattice.count; q++) {
      const [i] = lattice.ijk(q), [, y, z] = lattice.getPoint(q);
      if (i !== 1) lattice.setPoint(q, [i === 0 ? 1.7e308 : -1.7e308, y, z]);
    }
    const points: Vec3[] = [[0, 0.5, 0.5], [-4e307, 0.25, 0.75], [7e307, 1, 0]];
    const d = doc(points.flat(), [0, 0, 1, 0, 1, 0, 1, 0, 0]);
    deformMesh(lattice, d);
    expect(allFinite(d.positions)).toBe(true);
    expect(allFinite(d.normals!)).toBe(true);
    points.forEach((p, v) => {
      const expected = scaledReference(lattice, p, 10);
      for (let c = 0; c < 3; c++) expect(Math.abs(d.positions[3 * v + c] - expected[c])).toBeLessThanOrEqual(1e-12 * Math.abs(expected[c]) + 1e-12);
    });
  });

  it('where the Jacobian itself overflows (huge displacement across a unit-thick axis) the vertex is named', () => {
    const lattice = new Lattice({ frame: { origin: [-8e307, 0, 0], axes: [[1.6e308, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 2, 2], basis: 'bernstein' });
    lattice.setPoint(0, [1.7e308, 0, 0]);
    lattice.setPoint(11, [-1.7e308, 1, 1]);
    expectFfdError(() => deformMesh(lattice, doc([-4e307, 0.25, 0.75, 7e307, 1, 0], [0, 0, 1, 1, 0, 0])),
      /^vertex \d: the lattice's Jacobian overflows float64 there/);
    // without normals the positions are finite, so that is fine
    const d = doc([-4e307, 0.25, 0.75, 7e307, 1, 0]);
    deformMesh(lattice, d);
    expect(allFinite(d.positions)).toBe(true);
    expect(d.positions[0]).not.toBe(-4e307);
  });

  it('a point at 1e308 (X − X0 overflows) in an extend lattice starting at -1e308: finite', () => {
    const lattice = new Lattice({ frame: { origin: [-1e308, 0, 0], axes: [[1.5e308, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 3, 3], basis: 'bernstein', outside: 'extend' });
    lattice.setPoint(13, [0.3e308, 0.6, 0.5]);
    const d = doc([1e308, 0.5, 0.5, 0, 0.5, 0.5], [0, 0, 1, 0, 1, 0]);
    deformMesh(lattice, d);
    expect(allFinite(d.positions)).toBe(true);
    expect(allFinite(d.normals!)).toBe(true);
    const expected = scaledReference(lattice, [1e308, 0.5, 0.5], 8);
    for (let c = 0; c < 3; c++) expect(Math.abs(d.positions[c] - expected[c])).toBeLessThanOrEqual(1e-12 * Math.abs(expected[c]) + 1e-12);
  });

  it('a point at 1e308 outside a unit keep lattice stays exactly where it is', () => {
    const lattice = new Lattice({ frame: unitFrame, counts: [3, 3, 3], basis: 'bspline', outside: 'keep' });
    lattice.setPoint(13, [0.6, 0.5, 0.5]);
    const d = doc([1e308, -1e308, 1e308, 0.5, 0.5, 0.5], [0.6040, -0, 0.7970, 0, 0, 1]);
    deformMesh(lattice, d);
    expect(Array.from(d.positions.subarray(0, 3))).toEqual([1e308, -1e308, 1e308]);
    expect(Object.is(d.normals![1], -0)).toBe(true);
    expect(d.normals![0]).toBe(0.6040);
    expect(d.positions[3]).not.toBe(0.5);
  });

  it('a 1e-300-thin extend lattice: near points deform finitely, a far one is refused naming its coordinate', () => {
    for (const basis of ['bernstein', 'bspline', 'linear', 'catmull-rom'] as const) {
      const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1e-300]] }, counts: [3, 3, 3], basis, outside: 'extend' });
      lattice.setPoint(13, [0.6, 0.5, 0.3e-300]);
      const near = doc([0.5, 0.5, 0.5e-300, 0.25, 0.5, 1e-301], [0, 0, 1, 1, 0, 0]);
      deformMesh(lattice, near);
      expect(allFinite(near.positions)).toBe(true);
      expect(allFinite(near.normals!)).toBe(true);
      const fairlyFar = doc([0.5, 0.5, 100], [0, 0, 1]); // u = 1e302: still a number
      deformMesh(lattice, fairlyFar);
      expect(allFinite(fairlyFar.positions) && allFinite(fairlyFar.normals!)).toBe(true);
      const far = doc([0.5, 0.5, 0.5e-300, 0.5, 0.5, 1e10]);
      const before = Array.from(far.positions);
      expectFfdError(() => deformMesh(lattice, far), /^vertex 2: its lattice coordinate u overflows float64/);
      expect(Array.from(far.positions)).toEqual(before); // nothing half-written
    }
  });

  it('a 1e-300-thin lattice bent across its thickness: unit normals (cofactors rescaled), finite', () => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1e-300]] }, counts: [3, 3, 3], basis: 'bernstein', outside: 'extend' });
    lattice.setPoint(lattice.index(1, 1, 2), [0.5, 0.5 + 0.1, 1e-300]); // a y shift that grows across u: ∂y/∂z ~ 1e299
    const d = doc([0.5, 0.5, 0.5e-300, 0.4, 0.5, 0.7e-300], [1, 0, 0, 0, 0, 1]);
    deformMesh(lattice, d);
    expect(allFinite(d.normals!)).toBe(true);
    for (let o = 0; o < 6; o += 3) expect(Math.hypot(d.normals![o], d.normals![o + 1], d.normals![o + 2])).toBeCloseTo(1, 12);
  });

  it('a deformed position past ±1.8e308 is refused naming the vertex; the document is unchanged', () => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1e308, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2], basis: 'linear', outside: 'extend' });
    for (let q = 0; q < 8; q++) { const [x, y, z] = lattice.getPoint(q); lattice.setPoint(q, [x + 0.7e308, y, z]); }
    const d = doc([0, 0, 0, 1.2e308, 0.5, 0.5]);
    expectFfdError(() => deformMesh(lattice, d), /^vertex 2: its deformed position overflows float64/);
    expect(Array.from(d.positions)).toEqual([0, 0, 0, 1.2e308, 0.5, 0.5]);
  });

  it('indexed (OBJ) normals under a huge displacement are unit and finite too', () => {
    const lattice = new Lattice({ frame: unitFrame, counts: [2, 2, 2], basis: 'bernstein' });
    lattice.setPoint(1, [0, 0, 1.7e308]);
    const d = doc([0.2, 0.3, 0.4, 0.6, 0.6, 0.6], [0, 1, 0], { normal: Int32Array.of(0, 0), vertex: Int32Array.of(0, 1) });
    deformMesh(lattice, d);
    expect(allFinite(d.normals!)).toBe(true);
    expect(Math.hypot(...d.normals!)).toBeCloseTo(1, 12);
  });
});
