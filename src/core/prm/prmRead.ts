// Reads PyGeM's FFD parameter file (.prm) with the meaning PyGeM's FFD.read_parameters gives it
// (pygem/ffd.py; pre-2.0 pygem/params.py): a box of n control points per axis, its edge lengths,
// origin (control point [0][0][0] and the centre of rotation) and rotation R = Rx·Ry·Rz in degrees;
// `parameter x|y|z` rows "i j k mu", mu the displacement along that box axis over the box length on
// it, missing rows 0. As a latticework lattice: a Bernstein lattice, outside 'keep', frame origin =
// box origin, edges S, T, U = R·(Lx,0,0), R·(0,Ly,0), R·(0,0,Lz), P − P⁰ = mu_x·S + mu_y·T + mu_z·U.
// Where PyGeM would fail (or write a default file for a missing one), this names the line and key.
import { FfdError } from '../errors.js';
import type { Lattice } from '../lattice.js';
import { MAX_COUNT, MIN_COUNT, type Vec3 } from '../types.js';
import { entryLines, entryValue, lookup, parseIni, type IniEntry, type IniFile, type IniSection } from './iniFile.js';
import { latticeFromPrm, type PrmParams } from './prmParams.js';
import { pythonFloat, pythonInt } from './pythonNumbers.js';

export const PRM_BOX_SECTION = 'Box info';
export const PRM_WEIGHTS_SECTION = 'Parameters weights';
const AXES = ['x', 'y', 'z'] as const;

type Where = (line?: number) => string;

export function parsePrm(text: string, source?: string): Lattice {
  const where: Where = (line) => `${source ? `${source}: ` : ''}${line === undefined ? '' : `line ${line}: `}`;
  const fail = (line: number | undefined, message: string): never => { throw new FfdError(`${where(line)}${message}`); };
  if (typeof text !== 'string') fail(undefined, `text: expected the .prm file's text (a string), got ${typeof text}`);
  const ini = parseIni(text, where);
  const box = section(ini, PRM_BOX_SECTION, fail);
  const counts = AXES.map((a) => count(ini, box, `n control points ${a}`, fail)) as Vec3;
  const lengths = AXES.map((a) => length(ini, box, a, fail)) as Vec3;
  const origin = AXES.map((a) => finite(ini, box, `box origin ${a}`, fail)) as Vec3;
  const angles = AXES.map((a) => finite(ini, box, `rotation angle ${a}`, fail)) as Vec3;
  const weights = section(ini, PRM_WEIGHTS_SECTION, fail);
  const mu = AXES.map((a) => rows(ini, weights, a, counts, fail));

  try {
    return latticeFromPrm({ counts, lengths, origin, angles, mu: mu as PrmParams['mu'] });
  } catch (error) {
    if (error instanceof FfdError) fail(weights.line, error.message);
    throw error;
  }
}

type Fail = (line: number | undefined, message: string) => never;

function section(ini: IniFile, name: string, fail: Fail): IniSection {
  const found = ini.sections.get(name);
  if (found) return found;
  const other = [...ini.sections.keys()].find((s) => s.toLowerCase() === name.toLowerCase());
  return fail(undefined, `[${name}]: missing section${other ? ` (found [${other}]; section names are case-sensitive)` : ''}`);
}

function entry(ini: IniFile, box: IniSection, key: string, fail: Fail): IniEntry {
  return lookup(ini, box, key) ?? fail(box.line, `[${box.name}] "${key}": missing`);
}

function count(ini: IniFile, box: IniSection, key: string, fail: Fail): number {
  const e = entry(ini, box, key, fail);
  const value = entryValue(e);
  const n = pythonInt(value);
  if (n === null) fail(e.line, `[${box.name}] "${key}": not a whole number (${JSON.stringify(value)})`);
  if (n! < MIN_COUNT || n! > MAX_COUNT) fail(e.line, `[${box.name}] "${key}": ${n} is out of range ${MIN_COUNT}..${MAX_COUNT}`);
  return n!;
}

function finiteValue(e: IniEntry, label: string, fail: Fail): number {
  const value = entryValue(e);
  const x = pythonFloat(value);
  if (x === null) fail(e.line, `${label}: not a number (${JSON.stringify(value)})`);
  if (!Number.isFinite(x)) fail(e.line, `${label}: not a finite number (${JSON.stringify(value)})`);
  return x!;
}

function finite(ini: IniFile, box: IniSection, key: string, fail: Fail): number {
  return finiteValue(entry(ini, box, key, fail), `[${box.name}] "${key}"`, fail);
}

/** `box length x`, or the pre-2.0 spelling `box lenght x` that older PyGeM reads and writes. */
function length(ini: IniFile, box: IniSection, axis: string, fail: Fail): number {
  const key = `box length ${axis}`, old = `box lenght ${axis}`;
  const current = lookup(ini, box, key), previous = lookup(ini, box, old);
  if (current && previous) {
    fail(Math.max(current.line, previous.line), `[${box.name}] "${key}" and "${old}" (its pre-2.0 spelling) are both given (lines ${Math.min(current.line, previous.line)} and ${Math.max(current.line, previous.line)}); keep one`);
  }
  const e = current ?? previous;
  if (!e) return fail(box.line, `[${box.name}] "${key}": missing (nor is the pre-2.0 spelling "${old}" given)`);
  const label = `[${box.name}] "${current ? key : old}"`;
  const value = finiteValue(e, label, fail);
  if (value === 0) fail(e.line, `${label}: 0; a box edge needs a non-zero length`);
  return value;
}

/** mu for one axis, flat index (i·ny + j)·nz + k; rows PyGeM would not read are errors. */
function rows(ini: IniFile, weights: IniSection, axis: string, counts: Vec3, fail: Fail): Float64Array {
  const key = `parameter ${axis}`;
  const e = entry(ini, weights, key, fail);
  const label = `[${weights.name}] "${key}"`;
  const mu = new Float64Array(counts[0] * counts[1] * counts[2]);
  const lines = entryLines(e);
  if (lines.every((l) => l.text === '')) fail(e.line, `${label}: no rows; PyGeM needs at least one "i j k value" row ("0 0 0 0.0" moves nothing)`);
  for (const { text, line } of lines) {
    const fields = text.trim().split(/\s+/).filter((f) => f !== '');
    if (fields.length === 0) {
      fail(line, `${label}: an empty row; PyGeM reads every line of the value as "i j k value" (start the rows on the key's line, no blank lines between them)`);
    }
    if (fields.length < 4) fail(line, `${label}: row "${text}": expected "i j k value"`);
    const ijk = [0, 1, 2].map((c) => {
      const n = pythonInt(fields[c]);
      if (n === null) fail(line, `${label}: row "${text}": index ${'ijk'[c]} "${fields[c]}" is not a whole number`);
      if (n! < 0 || n! >= counts[c]) fail(line, `${label}: row "${text}": index ${'ijk'[c]} = ${n} is out of range 0..${counts[c] - 1} (n control points ${AXES[c]}: ${counts[c]})`);
      return n!;
    });
    const x = pythonFloat(fields[3]);
    if (x === null) fail(line, `${label}: row "${text}": value "${fields[3]}" is not a number`);
    if (!Number.isFinite(x)) fail(line, `${label}: row "${text}": value "${fields[3]}" is not a finite number`);
    // a repeated row overrides the earlier one, as PyGeM's assignment does
    mu[(ijk[0] * counts[1] + ijk[1]) * counts[2] + ijk[2]] = x!;
  }
  return mu;
}
