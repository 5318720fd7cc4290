import { describe, expect, it } from 'vitest';
import { Lattice, latticeFileFormat, parseLatticeFile, stringifyLattice, stringifyLatticeFile } from '../../src/core/index.js';

const lattice = new Lattice({ frame: { origin: [1, 2, 3], axes: [[2, 0, 0], [0, 1, 0], [0, 0, 0.5]] }, counts: [2, 3, 2] });
lattice.setPoint(5, [9, 9, 9]);

describe('parseLatticeFile / stringifyLatticeFile', () => {
  it('choose the format by the name: .prm (any case) is PyGeM\'s, anything else latticework JSON', () => {
    expect(['a.prm', 'dir/B.PRM', 'c.Prm'].map(latticeFileFormat)).toEqual(['prm', 'prm', 'prm']);
    expect(['a.json', 'lattice', 'x.prm.json', 'prm'].map(latticeFileFormat)).toEqual(['json', 'json', 'json', 'json']);
    expect(stringifyLatticeFile('L.json', lattice)).toBe(stringifyLattice(lattice));
    expect(stringifyLatticeFile('L.PRM', lattice)).toMatch(/^\[Box info\]$/m);
  });

  it('read back what they write, in both formats', () => {
    for (const name of ['L.json', 'L.prm']) {
      const back = parseLatticeFile(name, stringifyLatticeFile(name, lattice));
      expect(back.counts).toEqual(lattice.counts);
      for (let i = 0; i < lattice.points.length; i++) expect(Math.abs(back.points[i] - lattice.points[i])).toBeLessThan(1e-14);
    }
  });

  it('start their errors with the name', () => {
    expect(() => parseLatticeFile('L.json', '[Box info]')).toThrow(/^L\.json: not valid JSON/);
    expect(() => parseLatticeFile('L.prm', '{}')).toThrow('L.prm: line 1: "{}" comes before any [section] header');
  });
});
