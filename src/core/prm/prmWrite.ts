// Writes a lattice as PyGeM's FFD parameter file (.prm), in the layout and key spellings of PyGeM's
// FFD.write_parameters (current `box length`), so PyGeM's read_parameters and parsePrm read it back.
// A .prm holds a Bernstein lattice on a rotated box whose outside stays still; anything else is
// refused, naming what would be lost.
import { FfdError } from '../errors.js';
import type { Lattice } from '../lattice.js';
import { prmFromLattice, tidyPrm } from './prmParams.js';
import { PRM_BOX_SECTION, PRM_WEIGHTS_SECTION } from './prmRead.js';

/** Edges within this cosine of a right angle count as a box (fitted boxes are within 4e-16). */
export const PRM_RIGHT_ANGLE_TOLERANCE = 1e-14;

const AXES = ['x', 'y', 'z'] as const;

/** What a .prm could not say about this lattice, or [] when it can hold it. */
export function prmLosses(lattice: Lattice): string[] {
  const losses: string[] = [];
  if (lattice.shape.kind !== 'box') losses.push(`its ${lattice.shape.kind} shape (its control points sit on rings; a PyGeM lattice is a box)`);
  const notBernstein = [0, 1, 2].filter((a) => lattice.basis[a] !== 'bernstein');
  if (notBernstein.length > 0) {
    const named = notBernstein.map((a) => `${lattice.basis[a]} on ${AXES[a]}`).join(', ');
    losses.push(`its basis (${named}; PyGeM's FFD is Bernstein)`);
  }
  if (lattice.outside !== 'keep') losses.push(`its outside mode "${lattice.outside}" (PyGeM leaves points outside the box where they are)`);
  const unit = lattice.frame.axes.map((v) => { const l = Math.hypot(v[0], v[1], v[2]); return v.map((x) => x / l); });
  for (const [a, b] of [[0, 1], [0, 2], [1, 2]]) {
    const cos = unit[a][0] * unit[b][0] + unit[a][1] * unit[b][1] + unit[a][2] * unit[b][2];
    if (Math.abs(cos) > PRM_RIGHT_ANGLE_TOLERANCE) {
      const degrees = (Math.acos(Math.max(-1, Math.min(1, cos))) * 180) / Math.PI;
      losses.push(`the shear of its frame (edges ${'STU'[a]} and ${'STU'[b]} meet at ${Number(degrees.toPrecision(12))}°; a PyGeM box has right angles)`);
    }
  }
  return losses;
}

/** The .prm text; throws FfdError naming what the file would lose. */
export function stringifyPrm(lattice: Lattice): string {
  const losses = prmLosses(lattice);
  if (losses.length > 0) throw new FfdError(`a PyGeM .prm cannot hold this lattice: it would lose ${losses.join(', ')}`);
  const { lengths, origin, angles, mu } = tidyPrm(lattice, prmFromLattice(lattice));
  const [nx, ny, nz] = lattice.counts;
  const out: string[] = [
    '# PyGeM FFD parameters (pygem.FFD.read_parameters reads this file), written by latticework.',
    '',
    `[${PRM_BOX_SECTION}]`,
    '# n control points: control points along each box axis.',
    ...AXES.map((a, i) => `n control points ${a}: ${lattice.counts[i]}`),
    '',
    '# box length: the edge lengths of the box along its own axes.',
    ...AXES.map((a, i) => `box length ${a}: ${py(lengths[i])}`),
    '',
    '# box origin: control point [0][0][0], also the centre of the rotation.',
    ...AXES.map((a, i) => `box origin ${a}: ${py(origin[i])}`),
    '',
    '# rotation angle (degrees): the box axes are the columns of Rx * Ry * Rz.',
    ...AXES.map((a, i) => `rotation angle ${a}: ${py(angles[i])}`),
    '',
    '',
    `[${PRM_WEIGHTS_SECTION}]`,
    '# Rows "i j k value": the displacement of control point [i][j][k] along a box axis, divided by',
    '# the box length on that axis. A missing row is 0.',
  ];
  AXES.forEach((a, axis) => {
    out.push('', `# parameter ${a}, displacements along the box's ${a} axis over box length ${a}.`);
    const key = `parameter ${a}:`;
    let q = 0;
    for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
      out.push(`${q === 0 ? key : ' '.repeat(key.length)} ${i}   ${j}   ${k}   ${py(mu[axis][q])}`);
      q++;
    }
  });
  return `${out.join('\n')}\n`;
}

/** A number as Python's str(float) would look (2.0, not 2), exact: the shortest text that reads back the same. */
function py(x: number): string {
  if (x === 0) return '0.0';
  const s = String(x);
  return /[.e]/.test(s) ? s : `${s}.0`;
}
