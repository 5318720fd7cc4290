// Wrong-shape and out-of-range arguments to the public Lattice API throw FfdError naming the
// argument; a target shared by two bindings never gets silently wrong results.
import { describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, fitLattice, Lattice, parseLattice, type Vec3 } from '../../src/core/index.js';

const FRAME = { origin: [0, 0, 0] as Vec3, axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };

function lattice(): Lattice {
  return new Lattice({ frame: FRAME, counts: [4, 4, 4] });
}

function throwsNaming(work: () => unknown, argument: string | RegExp): void {
  let error: unknown;
  try { work(); } catch (e) { error = e; }
  expect(error).toBeInstanceOf(FfdError);
  expect((error as Error).message).toMatch(argument);
}

describe('Lattice arguments', () => {
  it('index(i, j, k) refuses coordinates outside the lattice or not integers, naming the coordinate', () => {
    const l = lattice();
    throwsNaming(() => l.index(9, 9, 9), /index: i = 9 is out of range 0\.\.3/);
    throwsNaming(() => l.index(0, 4, 0), /index: j = 4/);
    throwsNaming(() => l.index(0, 0, -1), /index: k = -1/);
    throwsNaming(() => l.index(0.5, 0, 0), /index: i = 0\.5/);
    throwsNaming(() => l.index(NaN, 0, 0), /index: i = NaN/);
    throwsNaming(() => l.index(0, 3, 4), /k = 4/); // would alias point (0, 4, 0) without the check
    expect(l.index(3, 3, 3)).toBe(63);
    expect(l.ijk(l.index(1, 2, 3))).toEqual([1, 2, 3]);
    throwsNaming(() => l.ijk(64), /index: control point index 64/);
  });

  it('setPoint refuses a point that is not [x, y, z] of finite numbers', () => {
    const l = lattice();
    const version = l.version;
    throwsNaming(() => l.setPoint(0, [1, 2] as unknown as Vec3), /setPoint: p: expected \[x, y, z\], got 2 numbers/);
    throwsNaming(() => l.setPoint(0, [1, 2, 3, 4] as unknown as Vec3), /got 4 numbers/);
    throwsNaming(() => l.setPoint(0, null as unknown as Vec3), /setPoint: p: expected \[x, y, z\], got null/);
    throwsNaming(() => l.setPoint(0, [1, '2', 3] as unknown as Vec3), /setPoint: p: y must be a finite number/);
    throwsNaming(() => l.setPoint(0, [1, 2, Infinity]), /z must be a finite number/);
    throwsNaming(() => l.setPoint(64, [1, 2, 3]), /index: control point index 64 is out of range 0\.\.63/);
    expect(l.version).toBe(version);
    l.setPoint(0, Float64Array.of(1, 2, 3) as unknown as Vec3);
    expect(l.getPoint(0)).toEqual([1, 2, 3]);
  });

  it('evaluate, evaluateLocal, jacobian, setPoints, displacements, isRest and the constructor check their arguments', () => {
    const l = lattice();
    throwsNaming(() => l.evaluate([1, 2] as unknown as Vec3), /evaluate: p/);
    throwsNaming(() => l.evaluateLocal([0, NaN, 0]), /evaluateLocal: stu: y/);
    throwsNaming(() => l.jacobian(undefined as unknown as Vec3), /jacobian: p/);
    throwsNaming(() => l.setPoints(5 as unknown as number[]), /points: expected an array/);
    throwsNaming(() => l.setPoints([1, 2, 3]), /points: expected 64 control points/);
    throwsNaming(() => l.displacements(new Float64Array(3)), /displacements: out/);
    throwsNaming(() => l.isRest(-1), /isRest: tolerance/);
    throwsNaming(() => new Lattice(undefined as never), /options/);
    throwsNaming(() => new Lattice({ frame: FRAME, counts: [4, 4, 4], points: 7 as unknown as number[] }), /points: expected an array/);
    throwsNaming(() => new Lattice({ frame: FRAME, counts: [4, 4] as unknown as Vec3 }), /counts/);
    throwsNaming(() => fitLattice([0, 0, 0, 1, 1]), /positions: length 5/);
    throwsNaming(() => fitLattice(null as unknown as number[]), /positions: expected an array/);
    throwsNaming(() => fitLattice([0, 0, 0, 1, 1, '1'] as unknown as number[]), /positions: vertex 1 has a non-finite/);
    throwsNaming(() => fitLattice([0, 0, 0, 1, 1, 1], null as never), /options/);
    throwsNaming(() => parseLattice({} as unknown as string), /text: expected the lattice file's text/);
  });
});

describe('one target shared by two bindings', () => {
  it('sync and update after another binding wrote the target give the same result as a full evaluation', () => {
    const points = Float64Array.from({ length: 300 }, (_, i) => ((i * 0.61803) % 1));
    const a = fitLattice(points, { counts: [4, 4, 4] }), b = a.clone();
    const bindA = FfdBinding.bind(a, points), bindB = FfdBinding.bind(b, points);
    const shared = { positions: new Float64Array(points.length) };
    a.setPoint(a.index(1, 1, 1), [0.5, 0.5, 0.9]);
    bindA.evaluate(a, shared);
    b.setPoint(b.index(2, 2, 2), [0.1, 0.1, 0.1]);
    bindB.evaluate(b, shared); // the target now holds b's deformation
    a.setPoint(a.index(0, 0, 0), [-0.3, 0, 0]);
    bindA.sync(a, shared);
    const expected = { positions: new Float64Array(points.length) };
    FfdBinding.bind(a, points).evaluate(a, expected);
    for (let i = 0; i < points.length; i++) expect(shared.positions[i]).toBeCloseTo(expected.positions[i], 12);

    bindB.update(b, [b.index(2, 2, 2)], shared); // and back: b's incremental path must not patch a's result
    const expectedB = { positions: new Float64Array(points.length) };
    FfdBinding.bind(b, points).evaluate(b, expectedB);
    for (let i = 0; i < points.length; i++) expect(shared.positions[i]).toBeCloseTo(expectedB.positions[i], 12);
  });
});
