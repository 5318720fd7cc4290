// The cage file: versioned JSON `latticework/cage` with the rest and posed vertices, the faces
// (polygons are fanned into triangles on reading) and the coordinate kind. Errors name the key.
import { FfdError } from '../errors.js';
import { shown } from '../latticeJson.js';
import { checkPosed, triangulateFaces, validateCage, type Cage } from './cage.js';
import { CAGE_COORDINATES, type CageCoordinates } from './cageCoordinates.js';

export const CAGE_FORMAT = 'latticework/cage';
export const CAGE_VERSION = 1;
/** Most vertices a cage file may hold (a cage is coarse; this bounds what a file can make us allocate). */
export const MAX_CAGE_VERTICES = 1 << 20;

export interface CageDocument {
  readonly cage: Cage;
  /** xyz per vertex of the posed (deformed) cage, same topology as the rest cage. */
  readonly posed: Float64Array;
  readonly coordinates: CageCoordinates;
}

export interface CageJson {
  format: typeof CAGE_FORMAT;
  version: 1;
  coordinates: CageCoordinates;
  rest: [number, number, number][];
  posed: [number, number, number][];
  faces: number[][];
}

export function cageToJson(document: CageDocument): CageJson {
  const triples = (xyz: Float64Array) => Array.from({ length: xyz.length / 3 }, (_, i) => [xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]] as [number, number, number]);
  const t = document.cage.triangles;
  return {
    format: CAGE_FORMAT, version: CAGE_VERSION, coordinates: document.coordinates,
    rest: triples(document.cage.vertices), posed: triples(document.posed),
    faces: Array.from({ length: t.length / 3 }, (_, f) => [t[3 * f], t[3 * f + 1], t[3 * f + 2]]),
  };
}

/** Pretty JSON, one vertex or face per line. */
export function stringifyCage(document: CageDocument): string {
  const { rest, posed, faces, ...head } = cageToJson(document);
  const list = (rows: unknown[]) => rows.map((r) => `    ${JSON.stringify(r)}`).join(',\n');
  return `${JSON.stringify(head, null, 2).replace(/\n}$/, '')},\n  "rest": [\n${list(rest)}\n  ],\n  "posed": [\n${list(posed)}\n  ],\n  "faces": [\n${list(faces)}\n  ]\n}\n`;
}

function fail(source: string | undefined, message: string): never {
  throw new FfdError(source ? `${source}: ${message}` : message);
}

function points(value: unknown, key: string, source?: string): Float64Array {
  if (!Array.isArray(value)) fail(source, `${key}: expected an array of [x, y, z]`);
  if (value.length > MAX_CAGE_VERTICES) fail(source, `${key}: ${value.length} vertices, at most ${MAX_CAGE_VERTICES}`);
  const out = new Float64Array(3 * value.length);
  value.forEach((p, i) => {
    if (!Array.isArray(p) || p.length !== 3) fail(source, `${key}[${i}]: expected an array of 3 numbers`);
    p.forEach((x, a) => {
      if (typeof x !== 'number' || !Number.isFinite(x)) fail(source, `${key}[${i}][${a}]: expected a finite number, got ${shown(x)}`);
      out[3 * i + a] = x;
    });
  });
  return out;
}

/** Validates a parsed cage file (the cage itself too); the error names the first key that is wrong. */
export function cageFromJson(value: unknown, source?: string): CageDocument {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) fail(source, 'expected a JSON object');
  const v = value as Record<string, unknown>;
  if (v.format !== CAGE_FORMAT) fail(source, `format: expected "${CAGE_FORMAT}", got ${shown(v.format)}`);
  if (v.version !== CAGE_VERSION) fail(source, `version: this reader knows version ${CAGE_VERSION}, got ${shown(v.version)}`);
  const coordinates = v.coordinates ?? 'mvc';
  if (!(CAGE_COORDINATES as readonly unknown[]).includes(coordinates)) fail(source, `coordinates: expected ${CAGE_COORDINATES.map((c) => `"${c}"`).join(' or ')}, got ${shown(coordinates)}`);
  const rest = points(v.rest, 'rest', source);
  const posed = v.posed === undefined ? rest.slice() : points(v.posed, 'posed', source);
  if (!Array.isArray(v.faces)) fail(source, 'faces: expected an array of vertex-index arrays');
  const n = rest.length / 3;
  v.faces.forEach((face, f) => {
    if (!Array.isArray(face) || face.length < 3) fail(source, `faces[${f}]: expected an array of 3 or more vertex indices`);
    face.forEach((j, c) => {
      if (typeof j !== 'number' || !Number.isInteger(j) || j < 0 || j >= n) fail(source, `faces[${f}][${c}]: expected a vertex index from 0 to ${n - 1}, got ${shown(j)}`);
    });
  });
  try {
    const cage = { vertices: rest, triangles: triangulateFaces(v.faces as number[][]) };
    validateCage(cage);
    checkPosed(cage, posed, 'posed');
    return { cage, posed, coordinates: coordinates as CageCoordinates };
  } catch (e) {
    if (e instanceof FfdError) fail(source, e.message);
    throw e;
  }
}

export function parseCage(text: string, source?: string): CageDocument {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    fail(source, `not valid JSON (${(e as Error).message})`);
  }
  return cageFromJson(value, source);
}

/** A cage document from a rest and a posed vertex list with their faces (e.g. two OBJ files): the topologies must match. */
export function cageFromPair(rest: { vertices: Float64Array; triangles: Uint32Array }, posed: { vertices: Float64Array; triangles: Uint32Array }, coordinates: CageCoordinates, names = { rest: 'rest cage', posed: 'posed cage' }): CageDocument {
  const cage = { vertices: rest.vertices, triangles: rest.triangles };
  validateCage(cage);
  if (posed.vertices.length !== rest.vertices.length) throw new FfdError(`${names.posed}: ${posed.vertices.length / 3} vertices, ${names.rest} has ${rest.vertices.length / 3}: the two cages must have the same topology`);
  if (posed.triangles.length !== rest.triangles.length) throw new FfdError(`${names.posed}: ${posed.triangles.length / 3} triangles, ${names.rest} has ${rest.triangles.length / 3}: the two cages must have the same topology`);
  for (let k = 0; k < rest.triangles.length; k++) {
    if (posed.triangles[k] !== rest.triangles[k]) {
      throw new FfdError(`${names.posed}: face ${Math.floor(k / 3)} differs: ${names.rest} has vertices ${Array.from(rest.triangles.subarray(k - (k % 3), k - (k % 3) + 3)).join(' ')}, this one ${Array.from(posed.triangles.subarray(k - (k % 3), k - (k % 3) + 3)).join(' ')}: the two cages must have the same topology`);
    }
  }
  checkPosed(cage, posed.vertices, names.posed);
  return { cage, posed: posed.vertices, coordinates };
}
