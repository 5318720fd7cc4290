import { describe, expect, it } from 'vitest';
import { FfdBinding, FfdError, Lattice, parseLattice, stringifyLattice, latticeToJson, type Frame } from '../../src/core/index.js';
import { randomLattice, rng } from './helpers.js';

const unit: Frame = { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };

describe('lattice and its file format', () => {
  it('rest grid follows P_ijk = X0 + i/(nx−1) S + j/(ny−1) T + k/(nz−1) U in flat order (i·ny + j)·nz + k', () => {
    const l = new Lattice({ frame: { origin: [1, 2, 3], axes: [[2, 0, 0], [0, 3, 0], [0, 0, 4]] }, counts: [3, 4, 5] });
    expect(l.index(2, 1, 3)).toBe((2 * 4 + 1) * 5 + 3);
    expect(l.getPoint(l.index(2, 1, 3))).toEqual([1 + 2, 2 + 1, 3 + 3]);
    expect(l.ijk(l.index(2, 1, 3))).toEqual([2, 1, 3]);
  });

  it('round-trips through JSON text exactly, per-axis bases included', () => {
    const l = randomLattice(rng(3), [3, 4, 2], ['bernstein', 'bspline', 'catmull-rom'], 'extend');
    const back = parseLattice(stringifyLattice(l), 'x.json');
    expect(Array.from(back.points)).toEqual(Array.from(l.points));
    expect(back.basis).toEqual(l.basis);
    expect(back.outside).toBe('extend');
    expect(back.frame).toEqual(l.frame);
    expect(latticeToJson(new Lattice({ frame: unit, counts: [2, 2, 2] })).basis).toBe('bernstein');
  });

  it('names the first thing wrong in a bad file', () => {
    const good = JSON.parse(stringifyLattice(new Lattice({ frame: unit, counts: [2, 2, 2] })));
    const bad = (patch: Record<string, unknown>) => JSON.stringify({ ...good, ...patch });
    expect(() => parseLattice('{', 'a.json')).toThrow(/^a\.json: not valid JSON/);
    expect(() => parseLattice('[]', 'a.json')).toThrow(/expected a JSON object/);
    expect(() => parseLattice(bad({ format: 'other' }), 'a.json')).toThrow(/format/);
    expect(() => parseLattice(bad({ version: 2 }), 'a.json')).toThrow(/version/);
    expect(() => parseLattice(bad({ origin: [0, 0] }), 'a.json')).toThrow(/origin/);
    expect(() => parseLattice(bad({ axes: [[1, 0, 0], [0, 1, 0], [0, 0, 'x']] }), 'a.json')).toThrow(/axes\[2\]\[2\]/);
    expect(() => parseLattice(bad({ axes: [[1, 0, 0], [2, 0, 0], [0, 0, 1]] }), 'a.json')).toThrow(/degenerate/);
    expect(() => parseLattice(bad({ counts: [2, 2, 65] }), 'a.json')).toThrow(/counts\[2\]/);
    expect(() => parseLattice(bad({ counts: [2, 2, 1.5] }), 'a.json')).toThrow(/counts\[2\]/);
    expect(() => parseLattice(bad({ basis: 'nurbs' }), 'a.json')).toThrow(/basis.*nurbs/);
    expect(() => parseLattice(bad({ basis: ['bernstein', 'linear', 'x'] }), 'a.json')).toThrow(/basis\[2\]/);
    expect(() => parseLattice(bad({ outside: 'wrap' }), 'a.json')).toThrow(/outside/);
    expect(() => parseLattice(bad({ points: good.points.slice(1) }), 'a.json')).toThrow(/need 8 control points, got 7/);
    const nanPoints = good.points.map((p: number[]) => [...p]);
    nanPoints[3][1] = null;
    expect(() => parseLattice(bad({ points: nanPoints }), 'a.json')).toThrow(/points\[3\]\[1\]/);
  });

  it('refuses degenerate frames, bad counts, bad bases and non-finite points', () => {
    expect(() => new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [1, 1, 0]] }, counts: [2, 2, 2] })).toThrow(/degenerate/);
    expect(() => new Lattice({ frame: { origin: [NaN, 0, 0], axes: unit.axes }, counts: [2, 2, 2] })).toThrow(/origin/);
    expect(() => new Lattice({ frame: unit, counts: [1, 2, 2] })).toThrow(/2 to 64/);
    expect(() => new Lattice({ frame: unit, counts: [2, 2, 100000] })).toThrow(/2 to 64/);
    expect(() => new Lattice({ frame: unit, counts: [2, 2, 2], basis: 'x' as never })).toThrow(/unknown basis/);
    const l = new Lattice({ frame: unit, counts: [2, 2, 2] });
    expect(() => l.setPoint(0, [0, Infinity, 0])).toThrow(FfdError);
    expect(() => l.setPoint(8, [0, 0, 0])).toThrow(/out of range/);
  });

  it('a binding refuses a lattice of another shape and a target of the wrong size', () => {
    const l = new Lattice({ frame: unit, counts: [3, 3, 3] });
    const b = FfdBinding.bind(l, [0.5, 0.5, 0.5]);
    expect(() => b.evaluate(l.with({ counts: [4, 3, 3] }), { positions: new Float64Array(3) })).toThrow(/bind again/);
    expect(() => b.evaluate(l, { positions: new Float64Array(6) })).toThrow(/target.positions/);
    expect(() => b.evaluate(l, { positions: new Float64Array(3), normals: new Float64Array(3) })).toThrow(/rest normals/);
    expect(() => FfdBinding.bind(l, [0, NaN, 0])).toThrow(/non-finite/);
    expect(() => FfdBinding.bind(l, [0, 0])).toThrow(/multiple of 3/);
  });
});
