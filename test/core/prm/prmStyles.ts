// .prm texts in the styles PyGeM users have, from PyGeM parameters: PyGeM 2's write_parameters layout,
// the pre-2.0 one (`box lenght`, tab-indented rows, as PyGeM's own test datasets), and hand-written
// files (`=` separators, mixed-case keys, sparse rows, `;` comments, CRLF, [DEFAULT]).
import type { PrmRow, PygemParams } from './pygemReference.js';

export type PrmStyle = 'pygem2' | 'pygem1-tabs' | 'hand-equals' | 'sparse-tight' | 'defaults';
export const PRM_STYLES: readonly PrmStyle[] = ['pygem2', 'pygem1-tabs', 'hand-equals', 'sparse-tight', 'defaults'];

const AXES = ['x', 'y', 'z'];

/** Python's str(float): 2.0, 0.1, 1e-05 (any exact decimal reads back the same in Python and here). */
function py(x: number): string {
  const s = String(x);
  return /[.eEn]/.test(s) ? s : `${s}.0`;
}

/** Every row of a grid, zeros included, in PyGeM's i, j, k loop order. */
function allRows(params: PygemParams, axis: number): PrmRow[] {
  const [nx, ny, nz] = params.n;
  const value = new Map(params.mu[axis].map(([i, j, k, v]) => [`${i} ${j} ${k}`, v]));
  const rows: PrmRow[] = [];
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) rows.push([i, j, k, value.get(`${i} ${j} ${k}`) ?? 0]);
  return rows;
}

function sparseRows(params: PygemParams, axis: number): PrmRow[] {
  return params.mu[axis].length > 0 ? params.mu[axis] : [[0, 0, 0, 0]];
}

export function renderPrm(params: PygemParams, style: PrmStyle): string {
  const box = (key: string, values: number[], sep: string, name = (a: string) => `${key} ${a}`) => AXES.map((a, i) => `${name(a)}${sep}${py(values[i])}`);
  const rowsOf = (key: string, rows: PrmRow[], sep: string, indent: string, gap: string) =>
    rows.map(([i, j, k, v], r) => `${r === 0 ? `${key}${sep}` : indent}${[i, j, k, py(v)].join(gap)}`);
  switch (style) {
    case 'pygem2':
      return ['', '[Box info]', '# This section collects all the properties of the FFD bounding box.', '',
        ...box('n control points', params.n, ': ').map((l) => l.replace(/\.0$/, '')), '',
        '# box length indicates the length of the FFD bounding box along the three canonical directions (x, y, z).',
        ...box('box length', params.length, ': '), '',
        ...box('box origin', params.origin, ': '), '',
        ...box('rotation angle', params.angles, ': '), '', '',
        '[Parameters weights]', '# | x index | y index | z index | weight |',
        ...AXES.flatMap((a, axis) => ['', `# parameter ${a} collects the displacements along ${a}, normalized with the box length ${a}.`,
          ...rowsOf(`parameter ${a}:`, allRows(params, axis), ' ', ' '.repeat(13), '   ')]),
        ''].join('\n');
    case 'pygem1-tabs':
      return ['', '[Box info]', '# n control points indicates the number of control points in each direction (x, y, z).',
        ...box('n control points', params.n, ': ').map((l) => l.replace(/\.0$/, '')), '',
        '# box lenght indicates the length of the FFD bounding box along the three canonical directions (x, y, z).',
        ...box('box lenght', params.length, ': '), '',
        ...box('box origin', params.origin, ': '), '',
        ...box('rotation angle', params.angles, ': '), '', '',
        '[Parameters weights]',
        ...AXES.flatMap((a, axis) => ['', `# parameter ${a} collects the displacements along ${a}, normalized with the box lenght ${a}.`,
          ...rowsOf(`parameter ${a}:`, allRows(params, axis), ' ', '\t\t\t ', '   ')]),
        ''].join('\n');
    case 'hand-equals':
      return ['; written by hand', '[Box info]',
        ...box('N Control Points', params.n, ' = ', (a) => `N Control Points ${a.toUpperCase()}`).map((l) => l.replace(/\.0$/, '')),
        ...box('Box Length', params.length, ' = ', (a) => `Box Length ${a.toUpperCase()}`),
        ...box('box origin', params.origin, '=\t'),
        ...box('rotation angle', params.angles, ' =  '),
        'comment = not read by PyGeM', '',
        '[Parameters weights]',
        ...AXES.flatMap((a, axis) => [`; only the rows that move`,
          ...rowsOf(`Parameter ${a} =`, sparseRows(params, axis), ' ', '    ', '\t').flatMap((l, r) => (r === 1 ? ['    # an indented comment inside the rows', l] : [l]))]),
        ''].join('\r\n');
    case 'sparse-tight':
      return ['[Box info]', ...box('n control points', params.n, ':').map((l) => l.replace(/\.0$/, '')),
        ...box('box length', params.length, ':'), ...box('box origin', params.origin, ':'), ...box('rotation angle', params.angles, ':'),
        '[Parameters weights]',
        ...AXES.flatMap((a, axis) => rowsOf(`parameter ${a}:`, sparseRows(params, axis), '', '\t', ' ').map((l) => `${l}   # PyGeM reads the first four fields`)),
        ''].join('\n');
    case 'defaults':
      return ['[DEFAULT]', ...box('rotation angle', params.angles, ': '), '',
        '[Box info]', ...box('n control points', params.n, ': ').map((l) => l.replace(/\.0$/, '')),
        ...box('box lenght', params.length, ': '), ...box('box origin', params.origin, ': '), '',
        '[Parameters weights]',
        ...AXES.flatMap((a, axis) => rowsOf(`parameter ${a}:`, sparseRows(params, axis), ' ', '  ', '  ')),
        '', '', ''].join('\n');
  }
}
