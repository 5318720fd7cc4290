import { describe, expect, it } from 'vitest';
import { FfdError, fitLattice, Lattice, parsePrm, stringifyPrm, type Vec3 } from '../../../src/core/index.js';
import { rng as random } from '../helpers.js';
import { casePoints, PYGEM_CASES } from './prmCases.js';
import { renderPrm } from './prmStyles.js';
import { pygemDeform, type PygemParams } from './pygemReference.js';

const rnd = random(7);

/** A right-handed orthonormal basis from a random unit quaternion (independent of the angle code). */
function randomRotation(): [Vec3, Vec3, Vec3] {
  let q = [0, 0, 0, 0].map(() => rnd() * 2 - 1);
  const n = Math.hypot(...q);
  q = q.map((x) => x / n);
  const [w, x, y, z] = q;
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)],
    [2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)],
    [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)],
  ];
}

function randomLattice(options: { mirrored?: boolean; scale?: number } = {}): Lattice {
  const scale = options.scale ?? 1;
  const axes = randomRotation().map((u) => { const l = scale * (0.1 + 3 * rnd()); return u.map((c) => c * l); }) as [Vec3, Vec3, Vec3];
  if (options.mirrored) axes[1] = axes[1].map((c) => -c) as Vec3;
  const counts: Vec3 = [2 + Math.floor(rnd() * 4), 2 + Math.floor(rnd() * 4), 2 + Math.floor(rnd() * 4)];
  const lattice = new Lattice({ frame: { origin: [0, 1, 2].map(() => scale * (rnd() * 20 - 10)) as Vec3, axes }, counts });
  const points = lattice.points.slice();
  for (let i = 0; i < points.length; i++) points[i] += scale * (rnd() - 0.5);
  lattice.setPoints(points);
  return lattice;
}

/** Largest difference of frame and control points over the lattice's size. */
function relativeDifference(a: Lattice, b: Lattice): number {
  const size = Math.max(...a.frame.origin.map(Math.abs), ...a.frame.axes.map((v) => Math.hypot(...v)), ...Array.from(a.points, Math.abs));
  let worst = 0;
  a.frame.origin.forEach((x, c) => { worst = Math.max(worst, Math.abs(x - b.frame.origin[c])); });
  a.frame.axes.forEach((v, e) => v.forEach((x, c) => { worst = Math.max(worst, Math.abs(x - b.frame.axes[e][c])); }));
  a.points.forEach((x, i) => { worst = Math.max(worst, Math.abs(x - b.points[i])); });
  return worst / size;
}

describe('stringifyPrm', () => {
  it('writes a lattice that parsePrm reads back the same, to 1e-15 relative', () => {
    for (let t = 0; t < 200; t++) {
      const lattice = randomLattice({ scale: [1, 1e-3, 1e3, 1e-100, 1e100][t % 5] });
      const back = parsePrm(stringifyPrm(lattice));
      expect(back.counts).toEqual(lattice.counts);
      expect(relativeDifference(lattice, back)).toBeLessThan(1e-15);
    }
  });

  it('writes a mirrored (left-handed) box with a negative z length and reads it back the same', () => {
    for (let t = 0; t < 50; t++) {
      const lattice = randomLattice({ mirrored: true });
      const text = stringifyPrm(lattice);
      expect(text).toMatch(/^box length z: -/m);
      expect(relativeDifference(lattice, parsePrm(text))).toBeLessThan(1e-15);
    }
  });

  it('writes the boxes fitLattice fits, oriented ones included', () => {
    const positions = Float64Array.from({ length: 300 }, (_, i) => (i % 3 === 0 ? 5 : 1) * (rnd() - 0.5) + (i % 3) * (rnd() - 0.5));
    for (const oriented of [false, true]) {
      const lattice = fitLattice(positions, { oriented });
      expect(relativeDifference(lattice, parsePrm(stringifyPrm(lattice)))).toBeLessThan(1e-15);
    }
  });

  it('round-trips the held-out PyGeM cases: the same lattice, the same deformation, and where the angles are in range the same numbers', () => {
    for (const { name, params } of PYGEM_CASES) {
      const lattice = parsePrm(renderPrm(params, 'pygem1-tabs'), `${name}.prm`);
      const text = stringifyPrm(lattice);
      const again = parsePrm(text);
      expect(relativeDifference(lattice, again)).toBeLessThan(1e-15);
      for (const p of casePoints(params, 3).inside) {
        const expected = pygemDeform(params, p);
        expect(Math.max(...again.evaluate(p).map((x, c) => Math.abs(x - expected[c])))).toBeLessThan(1e-9);
      }
      const written = readParams(text);
      const inRange = params.length.every((l) => l > 0) && Math.abs(params.angles[1]) < 90 && params.angles.every((a) => Math.abs(a) < 180);
      if (!inRange) continue;
      // the numbers as typed: the writer's decimals are the shortest within float64's rounding of the lattice
      expect(written.n).toEqual(params.n);
      expect(written.length).toEqual(params.length);
      expect(written.origin).toEqual(params.origin);
      expect(written.angles).toEqual(params.angles);
      for (let axis = 0; axis < 3; axis++) {
        const given = new Map(params.mu[axis].map(([i, j, k, v]) => [`${i} ${j} ${k}`, v]));
        for (const [i, j, k, v] of written.mu[axis]) expect(v).toBe(given.get(`${i} ${j} ${k}`) ?? 0);
      }
    }
  });

  it('lays the file out as PyGeM\'s write_parameters does: current key spelling, every row, rows aligned under the first', () => {
    const lattice = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 2, 0], [0, 0, 0.5]] }, counts: [2, 2, 3] });
    const lines = stringifyPrm(lattice).split('\n').filter((l) => l !== '' && !l.startsWith('#'));
    const rows = (axis: string) => [0, 1].flatMap((i) => [0, 1].flatMap((j) => [0, 1, 2].map((k) => `${i}   ${j}   ${k}   0.0`)))
      .map((row, r) => `${r === 0 ? `parameter ${axis}:` : ' '.repeat(12)} ${row}`);
    expect(lines).toEqual([
      '[Box info]',
      'n control points x: 2', 'n control points y: 2', 'n control points z: 3',
      'box length x: 1.0', 'box length y: 2.0', 'box length z: 0.5',
      'box origin x: 0.0', 'box origin y: 0.0', 'box origin z: 0.0',
      'rotation angle x: 0.0', 'rotation angle y: 0.0', 'rotation angle z: 0.0',
      '[Parameters weights]',
      ...rows('x'), ...rows('y'), ...rows('z'),
    ]);
  });

  it('refuses a lattice a .prm cannot hold, naming each thing that would be lost', () => {
    const box = { origin: [0, 0, 0] as Vec3, axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };
    const sheared = { origin: [0, 0, 0] as Vec3, axes: [[1, 0, 0], [0.1, 1, 0], [0, 0, 1]] as [Vec3, Vec3, Vec3] };
    const refusal = (lattice: Lattice) => {
      try { stringifyPrm(lattice); } catch (error) { expect(error).toBeInstanceOf(FfdError); return (error as Error).message; }
      return 'written';
    };
    expect(refusal(new Lattice({ frame: box, counts: [3, 3, 3], basis: 'bspline' }))).toBe(
      'a PyGeM .prm cannot hold this lattice: it would lose its basis (bspline on x, bspline on y, bspline on z; PyGeM\'s FFD is Bernstein)');
    expect(refusal(new Lattice({ frame: box, counts: [3, 3, 3], basis: ['bernstein', 'linear', 'bernstein'] }))).toBe(
      'a PyGeM .prm cannot hold this lattice: it would lose its basis (linear on y; PyGeM\'s FFD is Bernstein)');
    expect(refusal(new Lattice({ frame: box, counts: [3, 3, 3], outside: 'extend' }))).toBe(
      'a PyGeM .prm cannot hold this lattice: it would lose its outside mode "extend" (PyGeM leaves points outside the box where they are)');
    expect(refusal(new Lattice({ frame: sheared, counts: [3, 3, 3] }))).toBe(
      'a PyGeM .prm cannot hold this lattice: it would lose the shear of its frame (edges S and T meet at 84.2894068625°; a PyGeM box has right angles)');
    expect(refusal(new Lattice({ frame: sheared, counts: [3, 3, 3], basis: 'catmull-rom', outside: 'extend' }))).toBe(
      'a PyGeM .prm cannot hold this lattice: it would lose its basis (catmull-rom on x, catmull-rom on y, catmull-rom on z; PyGeM\'s FFD is Bernstein), ' +
      'its outside mode "extend" (PyGeM leaves points outside the box where they are), the shear of its frame (edges S and T meet at 84.2894068625°; a PyGeM box has right angles)');
    // a shear far below float64's reach of a fitted box is still a shear
    expect(refusal(new Lattice({ frame: { ...box, axes: [[1, 0, 0], [1e-13, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2] }))).toMatch(/the shear of its frame/);
  });
});

/** The parameters as written, read the plain way (the file is in PyGeM's own layout). */
function readParams(text: string): PygemParams {
  const value = (key: string) => Number(new RegExp(`^${key}: (.*)$`, 'm').exec(text)![1]);
  const three = (key: string) => ['x', 'y', 'z'].map((a) => value(`${key} ${a}`)) as Vec3;
  const rows = (axis: string) => {
    const block = text.split(`\nparameter ${axis}:`)[1].split('\n\n')[0];
    return block.trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number)) as PygemParams['mu'][0];
  };
  return { n: three('n control points'), length: three('box length'), origin: three('box origin'), angles: three('rotation angle'), mu: [rows('x'), rows('y'), rows('z')] };
}
