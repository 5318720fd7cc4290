import { FfdError } from './errors.js';
import { Lattice } from './lattice.js';
import { validateOutsideFalloff, type OutsideFalloff } from './outsideFalloff.js';
import { normalizeShape, shapeRecord, type LatticeShape, type LatticeShapeInput } from './shape/latticeShape.js';
import { BASIS_KINDS, MAX_COUNT, MIN_COUNT, OUTSIDE_MODES, type BasisKind, type OutsideMode, type Vec3 } from './types.js';

export const LATTICE_FORMAT = 'latticework/lattice';
export const LATTICE_VERSION = 1;

/** The stable, versioned lattice file (JSON). `points` are the deformed control points, flat index order. */
export interface LatticeJson {
  format: typeof LATTICE_FORMAT;
  version: 1;
  origin: Vec3;
  axes: [Vec3, Vec3, Vec3];
  counts: Vec3;
  basis: BasisKind | [BasisKind, BasisKind, BasisKind];
  outside: OutsideMode;
  /** Only with outside "falloff" (an optional field of version 1: files without it read as before). */
  falloff?: OutsideFalloff;
  /** A cylinder or sphere (optional: files without it, and boxes, are boxes). Span in radians, omitted for a full turn. */
  shape?: { kind: 'cylinder' | 'sphere'; inner: number; span?: number };
  points: Vec3[];
}

export function latticeToJson(lattice: Lattice): LatticeJson {
  const points: Vec3[] = [];
  for (let q = 0; q < lattice.count; q++) points.push(lattice.getPoint(q));
  const [a, b, c] = lattice.basis;
  return {
    format: LATTICE_FORMAT,
    version: LATTICE_VERSION,
    origin: [...lattice.frame.origin],
    axes: lattice.frame.axes.map((v) => [...v]) as [Vec3, Vec3, Vec3],
    counts: [...lattice.counts],
    basis: a === b && b === c ? a : [a, b, c],
    outside: lattice.outside,
    ...(lattice.falloff ? { falloff: { distance: lattice.falloff.distance, curve: lattice.falloff.curve } } : {}),
    ...(lattice.shape.kind !== 'box' ? { shape: shapeRecord(lattice.shape) } : {}),
    points,
  };
}

/** Pretty JSON with one control point per line, so diffs of edited lattices stay readable. */
export function stringifyLattice(lattice: Lattice): string {
  const json = latticeToJson(lattice);
  const { points, ...head } = json;
  const headText = JSON.stringify(head, null, 2).replace(/\n}$/, '');
  const pointLines = points.map((p) => `    ${JSON.stringify(p)}`).join(',\n');
  return `${headText},\n  "points": [\n${pointLines}\n  ]\n}\n`;
}

function fail(source: string | undefined, message: string): never {
  throw new FfdError(source ? `${source}: ${message}` : message);
}

/**
 * A value for a message. JSON.parse reads a number beyond float64 (1e400) as ±Infinity, which
 * JSON.stringify would show as null: say what it was instead.
 */
export function shown(x: unknown): string {
  if (typeof x === 'number' && Number.isNaN(x)) return 'NaN';
  if (typeof x === 'number' && !Number.isFinite(x)) return `a ${x < 0 ? 'negative ' : ''}number out of float64 range (beyond ±1.7976931348623157e308)`;
  return JSON.stringify(x) ?? String(x);
}

function vec3(value: unknown, field: string, source?: string): Vec3 {
  if (!Array.isArray(value) || value.length !== 3) fail(source, `${field}: expected an array of 3 numbers`);
  value.forEach((x, i) => {
    if (typeof x === 'number' && !Number.isFinite(x)) fail(source, `${field}[${i}]: ${shown(x)}; expected a finite number`);
    if (typeof x !== 'number') fail(source, `${field}[${i}]: expected a finite number, got ${shown(x)}`);
  });
  return [value[0], value[1], value[2]];
}

/** Validates a parsed lattice file and builds the lattice; the error names the first field that is wrong. */
export function latticeFromJson(value: unknown, source?: string): Lattice {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) fail(source, 'expected a JSON object');
  const v = value as Record<string, unknown>;
  if (v.format !== LATTICE_FORMAT) fail(source, `format: expected "${LATTICE_FORMAT}", got ${JSON.stringify(v.format)}`);
  if (v.version !== LATTICE_VERSION) fail(source, `version: this reader knows version ${LATTICE_VERSION}, got ${shown(v.version)}`);
  const origin = vec3(v.origin, 'origin', source);
  if (!Array.isArray(v.axes) || v.axes.length !== 3) fail(source, 'axes: expected three vectors [S, T, U]');
  const axes = v.axes.map((a, i) => vec3(a, `axes[${i}]`, source)) as [Vec3, Vec3, Vec3];
  if (!Array.isArray(v.counts) || v.counts.length !== 3) fail(source, 'counts: expected [nx, ny, nz]');
  v.counts.forEach((n, i) => {
    if (typeof n !== 'number' || !Number.isInteger(n) || n < MIN_COUNT || n > MAX_COUNT) {
      fail(source, `counts[${i}]: expected an integer from ${MIN_COUNT} to ${MAX_COUNT}, got ${shown(n)}`);
    }
  });
  const counts = v.counts as Vec3;
  const basisList = typeof v.basis === 'string' ? [v.basis] : v.basis;
  if (!Array.isArray(basisList) || (basisList.length !== 1 && basisList.length !== 3)) fail(source, 'basis: expected a basis name or an array of three');
  basisList.forEach((b, i) => {
    if (!BASIS_KINDS.includes(b as BasisKind)) fail(source, `basis${typeof v.basis === 'string' ? '' : `[${i}]`}: unknown basis ${JSON.stringify(b)} (expected ${BASIS_KINDS.join(', ')})`);
  });
  const basis = (basisList.length === 1 ? basisList[0] : basisList) as BasisKind | [BasisKind, BasisKind, BasisKind];
  if (!OUTSIDE_MODES.includes(v.outside as OutsideMode)) fail(source, `outside: unknown outside mode ${shown(v.outside)} (this reader knows ${OUTSIDE_MODES.map((m) => `"${m}"`).join(', ')})`);
  let falloff: OutsideFalloff | undefined;
  if (v.outside === 'falloff') {
    try { falloff = validateOutsideFalloff(v.falloff); } catch (e) { if (e instanceof FfdError) fail(source, e.message); throw e; }
  } else if (v.falloff !== undefined) fail(source, `falloff: only for outside "falloff", not ${shown(v.outside)}`);
  let shape: LatticeShape | undefined;
  if (v.shape !== undefined) {
    try { shape = normalizeShape(v.shape as LatticeShapeInput); } catch (e) { if (e instanceof FfdError) fail(source, e.message); throw e; }
  }
  const n = counts[0] * counts[1] * counts[2];
  if (!Array.isArray(v.points)) fail(source, 'points: expected an array of [x, y, z]');
  if (v.points.length !== n) fail(source, `points: counts ${counts.join('×')} need ${n} control points, got ${v.points.length}`);
  const flat = new Float64Array(3 * n);
  v.points.forEach((p, q) => flat.set(vec3(p, `points[${q}]`, source), 3 * q));
  try {
    return new Lattice({ frame: { origin, axes }, counts, basis, outside: v.outside as OutsideMode, falloff, points: flat, shape });
  } catch (e) {
    if (e instanceof FfdError) fail(source, e.message);
    throw e;
  }
}

export function parseLattice(text: string, source?: string): Lattice {
  if (typeof text !== 'string') fail(source, `text: expected the lattice file's text (a string), got ${typeof text}`);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    fail(source, `not valid JSON (${(e as Error).message})`);
  }
  return latticeFromJson(value, source);
}
