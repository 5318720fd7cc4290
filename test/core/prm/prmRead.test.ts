import { describe, expect, it } from 'vitest';
import { parsePrm, type Vec3 } from '../../../src/core/index.js';
import { casePoints, PYGEM_CASES } from './prmCases.js';
import { PRM_STYLES, renderPrm } from './prmStyles.js';
import { pygemDeform, pygemRotation } from './pygemReference.js';
import { ffdErrorMessage as messageOf } from '../ffdErrorMessage.js';

const maxDiff = (a: Vec3, b: Vec3) => Math.max(...a.map((x, c) => Math.abs(x - b[c])));

describe('parsePrm: PyGeM cases deform as PyGeM deforms them', () => {
  for (const { name, params } of PYGEM_CASES) {
    for (const style of PRM_STYLES) {
      it(`${name}, written ${style}`, () => {
        const lattice = parsePrm(renderPrm(params, style), `${name}.prm`);
        expect(lattice.counts).toEqual(params.n);
        expect(lattice.basis).toEqual(['bernstein', 'bernstein', 'bernstein']);
        expect(lattice.outside).toBe('keep');
        const { inside, outside } = casePoints(params, 7);
        let moved = 0;
        for (const p of inside) {
          const expected = pygemDeform(params, p);
          expect(maxDiff(lattice.evaluate(p), expected)).toBeLessThan(1e-9);
          moved = Math.max(moved, maxDiff(expected, p));
        }
        expect(moved).toBeGreaterThan(1e-3 * Math.max(...params.length.map(Math.abs)));
        for (const p of outside) {
          expect(pygemDeform(params, p)).toEqual(p);
          expect(lattice.evaluate(p)).toEqual(p);
        }
      });
    }
  }

  it('puts control point [0][0][0] at the box origin and the edges along R = Rx·Ry·Rz times the lengths', () => {
    const params = PYGEM_CASES.find((c) => c.name === 'rotated-xyz')!.params;
    const lattice = parsePrm(renderPrm({ ...params, mu: [[], [], []] }, 'pygem2'));
    expect(lattice.isRest()).toBe(true);
    expect(lattice.getPoint(0)).toEqual(params.origin);
    const r = pygemRotation(params.angles);
    lattice.frame.axes.forEach((edge, a) => {
      for (let c = 0; c < 3; c++) expect(Math.abs(edge[c] - r[c][a] * params.length[a])).toBeLessThan(1e-15);
    });
  });
});

const BASE: [string, string][] = [
  ['section', '[Box info]'], // 1
  ['n control points x', 'n control points x: 2'], // 2
  ['n control points y', 'n control points y: 2'], // 3
  ['n control points z', 'n control points z: 2'], // 4
  ['box length x', 'box length x: 1.0'], // 5
  ['box length y', 'box length y: 1.0'], // 6
  ['box length z', 'box length z: 1.0'], // 7
  ['box origin x', 'box origin x: 0.0'], // 8
  ['box origin y', 'box origin y: 0.0'], // 9
  ['box origin z', 'box origin z: 0.0'], // 10
  ['rotation angle x', 'rotation angle x: 0.0'], // 11
  ['rotation angle y', 'rotation angle y: 0.0'], // 12
  ['rotation angle z', 'rotation angle z: 0.0'], // 13
  ['blank', ''], // 14
  ['weights', '[Parameters weights]'], // 15
  ['parameter x', 'parameter x: 0   0   0   0.0\n             1   1   1   0.25'], // 16, 17
  ['parameter y', 'parameter y: 0   0   0   0.0'], // 18
  ['parameter z', 'parameter z: 0   0   0   0.0'], // 19
];

/** A one-cell box 2×2×2 in PyGeM 2's layout, some lines (by key) replaced. */
function prm(changes: Record<string, string> = {}): string {
  for (const key of Object.keys(changes)) if (!BASE.some(([k]) => k === key)) throw new Error(`no line ${key}`);
  return `${BASE.map(([key, line]) => changes[key] ?? line).join('\n')}\n`;
}

function errorOf(text: string, source: string | undefined = 'box.prm'): string {
  return messageOf(() => parsePrm(text, source));
}


describe('parsePrm: RawConfigParser semantics', () => {
  const mux = (text: string) => {
    const l = parsePrm(text);
    return l.displacements()[3 * l.index(1, 1, 1)];
  };

  it('reads the one-cell file: parameter x of [1][1][1] moves it by 0.25 box lengths along x', () => {
    expect(mux(prm())).toBe(0.25);
  });

  it('lower-cases keys but not section names, and takes : or = with any blanks around it', () => {
    expect(mux(prm({ 'box length x': 'Box Length X =\t2', 'parameter x': 'PARAMETER X=1 1 1 0.0' }))).toBe(0);
    expect(mux(prm({ 'box length x': 'Box Length X =\t2' }))).toBe(0.5);
    expect(errorOf(prm().replace('[Box info]', '[box info]'))).toBe('box.prm: [Box info]: missing section (found [box info]; section names are case-sensitive)');
  });

  it('skips full-line # and ; comments anywhere, even indented among the rows, but has no inline comments', () => {
    const text = prm().replace('             1   1   1   0.25', '  # a comment\n\t; another\n             1   1   1   0.25');
    expect(mux(text)).toBe(0.25);
    expect(errorOf(prm({ 'box length y': 'box length y: 1.0 # metres' }))).toBe('box.prm: line 6: [Box info] "box length y": not a number ("1.0 # metres")');
  });

  it('reads the pre-2.0 spelling "box lenght", and refuses both spellings at once', () => {
    expect(mux(prm({ 'box length x': 'box lenght x: 0.5' }))).toBe(0.125);
    expect(errorOf(prm().replace('box length z: 1.0', 'box length z: 1.0\nbox lenght z: 1.0'))).toBe(
      'box.prm: line 8: [Box info] "box length z" and "box lenght z" (its pre-2.0 spelling) are both given (lines 7 and 8); keep one');
  });

  it('takes a key missing from its section from [DEFAULT], and ignores keys and sections PyGeM does not read', () => {
    const text = `[DEFAULT]\nrotation angle z: 90\n\n[Other]\nx: 1\n${prm().replace('rotation angle z: 0.0\n', 'colour: red\n')}`;
    const l = parsePrm(text);
    expect(l.frame.axes[0][1]).toBe(1);
    expect(Math.abs(l.frame.axes[0][0])).toBeLessThan(1e-15);
  });

  it('reads rows as PyGeM does: extra fields ignored, a repeated row replaces the earlier, Python number forms', () => {
    expect(mux(prm({ 'parameter x': 'parameter x: 1 1 1 0.5 # half\n             1 1 1 2.5e-1 trailing words' }))).toBe(0.25);
    expect(mux(prm({ 'parameter x': 'parameter x: +1 0_1 1 .25' }))).toBe(0.25);
    expect(mux(prm({ 'parameter x': 'parameter x: 1 1 1 1_0.5' }))).toBe(10.5);
  });

  it('reads CRLF and CR line ends, tabs and trailing blank lines', () => {
    expect(mux(prm().replace(/\n/g, '\r\n').replace('             1', '\t\t\t 1'))).toBe(0.25);
    expect(mux(prm().replace(/\n/g, '\r'))).toBe(0.25);
    expect(mux(`${prm()}\n\n   \n`)).toBe(0.25);
  });
});

describe('parsePrm: errors name the file, the line and the key', () => {
  const cases: [string, string][] = [
    [prm({ 'box length y': 'box length y: abc' }), 'box.prm: line 6: [Box info] "box length y": not a number ("abc")'],
    [prm({ 'box origin x': 'box origin x: inf' }), 'box.prm: line 8: [Box info] "box origin x": not a finite number ("inf")'],
    [prm({ 'n control points y': 'n control points y: 2.0' }), 'box.prm: line 3: [Box info] "n control points y": not a whole number ("2.0")'],
    [prm({ 'n control points z': 'n control points z: 1' }), 'box.prm: line 4: [Box info] "n control points z": 1 is out of range 2..64'],
    [prm({ 'n control points x': 'n control points x: 65' }), 'box.prm: line 2: [Box info] "n control points x": 65 is out of range 2..64'],
    [prm({ 'box length x': 'box length x: 0' }), 'box.prm: line 5: [Box info] "box length x": 0; a box edge needs a non-zero length'],
    [prm().replace('box origin z: 0.0\n', ''), 'box.prm: line 1: [Box info] "box origin z": missing'],
    [prm().replace('box length y: 1.0\n', ''), 'box.prm: line 1: [Box info] "box length y": missing (nor is the pre-2.0 spelling "box lenght y" given)'],
    [prm().replace('parameter y: 0   0   0   0.0\n', ''), 'box.prm: line 15: [Parameters weights] "parameter y": missing'],
    [prm().split('[Parameters weights]')[0], 'box.prm: [Parameters weights]: missing section'],
    [prm({ 'parameter x': 'parameter x: 0 0 2 0.5' }), 'box.prm: line 16: [Parameters weights] "parameter x": row "0 0 2 0.5": index k = 2 is out of range 0..1 (n control points z: 2)'],
    [prm({ 'parameter z': 'parameter z: -1 0 0 0.5' }), 'box.prm: line 19: [Parameters weights] "parameter z": row "-1 0 0 0.5": index i = -1 is out of range 0..1 (n control points x: 2)'],
    [prm({ 'parameter y': 'parameter y: 0 x 0 0.5' }), 'box.prm: line 18: [Parameters weights] "parameter y": row "0 x 0 0.5": index j "x" is not a whole number'],
    [prm({ 'parameter y': 'parameter y: 0 0 0 half' }), 'box.prm: line 18: [Parameters weights] "parameter y": row "0 0 0 half": value "half" is not a number'],
    [prm({ 'parameter y': 'parameter y: 0 0 0 nan' }), 'box.prm: line 18: [Parameters weights] "parameter y": row "0 0 0 nan": value "nan" is not a finite number'],
    [prm({ 'parameter y': 'parameter y: 0 0 0' }), 'box.prm: line 18: [Parameters weights] "parameter y": row "0 0 0": expected "i j k value"'],
    [prm({ 'parameter y': 'parameter y:' }), 'box.prm: line 18: [Parameters weights] "parameter y": no rows; PyGeM needs at least one "i j k value" row ("0 0 0 0.0" moves nothing)'],
    [prm({ 'parameter y': 'parameter y:\n    0 0 0 0.0' }), 'box.prm: line 18: [Parameters weights] "parameter y": an empty row; PyGeM reads every line of the value as "i j k value" (start the rows on the key\'s line, no blank lines between them)'],
    [prm().replace('             1   1   1   0.25', '\n             1   1   1   0.25'), 'box.prm: line 17: [Parameters weights] "parameter x": an empty row; PyGeM reads every line of the value as "i j k value" (start the rows on the key\'s line, no blank lines between them)'],
    [prm().replace('             1   1   1   0.25', '1   1   1   0.25'), 'box.prm: line 17: expected "key: value" or "key = value", got "1   1   1   0.25"'],
    [`n control points x: 2\n${prm()}`, 'box.prm: line 1: "n control points x: 2" comes before any [section] header'],
    [prm().replace('box origin y: 0.0', 'box origin y: 0.0\nBox Origin Y = 1'), 'box.prm: line 10: [Box info] "box origin y" is given twice (first at line 9)'],
    [`${prm()}[Box info]\n`, 'box.prm: line 20: [Box info] appears twice (first at line 1)'],
    [prm({ 'box length x': 'box length x: 1e308', 'parameter x': 'parameter x: 1 1 1 1e308' }), 'box.prm: line 15: control point 1 1 1 moves beyond float64\'s range'],
  ];
  for (const [text, message] of cases) {
    it(message, () => expect(errorOf(text)).toBe(message));
  }

  it('leaves the file name out when it is not given', () => {
    expect(messageOf(() => parsePrm(prm({ 'box length y': 'box length y: abc' })))).toBe('line 6: [Box info] "box length y": not a number ("abc")');
  });

  it('refuses what is not text', () => {
    expect(() => parsePrm(42 as unknown as string, 'box.prm')).toThrow('box.prm: text: expected the .prm file\'s text (a string), got number');
  });
});

